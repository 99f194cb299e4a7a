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
tb_library(runner SOURCES runner.c atomic.c junit.c report.c ${manifest_c} HEADER tb_runner.h
           PUBLIC tb_verify tb_simulator PRIVATE Threads::Threads)
