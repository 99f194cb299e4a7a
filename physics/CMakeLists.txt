tb_library(physics SOURCES gravity.c version.c HEADER tb_physics.h)
