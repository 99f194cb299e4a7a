# The suite's own simulator manifest travels inside the library: a report
# describes the simulator it ran (testcases/simulators/ is not read as cases).
set(manifest_file ${PROJECT_SOURCE_DIR}/testcases/simulators/tetherbench.yaml)
set(manifest_c ${CMAKE_CURRENT_BINARY_DIR}/builtin_manifest.c)
add_custom_command(
  OUTPUT ${manifest_c}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${manifest_file} -DOUTPUT=${manifest_c} -DNAME=tb_builtin_manifest
          -DSOURCE_NAME=testcases/simulators/tetherbench.yaml -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${manifest_file} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the suite's simulator manifest"
  VERBATIM)
tb_library(runner SOURCES runner.c mpi.c atomic.c junit.c report.c sweep.c ${manifest_c} HEADER tb_runner.h
           PUBLIC tb_verify tb_simulator PRIVATE Threads::Threads PkgConfig::tb_fyaml)
# --mpi (suite, converge, sweep): runs spread over the processes of an MPI job
# (docs/sweeps.md, "Over MPI"); OpenMPI from Debian (libopenmpi-dev).
if(TB_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(tb_runner PRIVATE MPI::MPI_C)
  target_compile_definitions(tb_runner PRIVATE TB_MPI)
endif()
