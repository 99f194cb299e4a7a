tb_library(runner SOURCES runner.c atomic.c junit.c HEADER tb_runner.h PUBLIC tb_verify tb_simulator PRIVATE Threads::Threads)
