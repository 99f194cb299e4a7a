tb_library(runner SOURCES runner.c atomic.c junit.c sweep.c HEADER tb_runner.h PUBLIC tb_verify tb_simulator
           PRIVATE Threads::Threads PkgConfig::tb_fyaml)
# tetherbench sweep --mpi: runs spread over the processes of an MPI job
# (docs/sweeps.md, "Over MPI"); OpenMPI from Debian (libopenmpi-dev).
if(TB_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(tb_runner PRIVATE MPI::MPI_C)
  target_compile_definitions(tb_runner PRIVATE TB_MPI)
endif()
