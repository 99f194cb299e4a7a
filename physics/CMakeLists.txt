tb_library(physics SOURCES gravity.c environment.c version.c HEADER tb_physics.h)
