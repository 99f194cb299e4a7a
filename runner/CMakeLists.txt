tb_library(runner SOURCES runner.c atomic.c junit.c sweep.c HEADER tb_runner.h PUBLIC tb_verify tb_simulator
           PRIVATE Threads::Threads PkgConfig::tb_fyaml)
