tb_library(analytic SOURCES libration.c dumbbell.c modes.c crawl.c damper.c status.c HEADER tb_analytic.h
  PUBLIC tb_physics PRIVATE PkgConfig::tb_gsl)
