# The built-in cases travel inside the library, in the order `suite` runs them.
file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testcases/*.yaml)
list(SORT case_files)
set(builtin_c ${CMAKE_CURRENT_BINARY_DIR}/builtin_cases.c)
add_custom_command(
  OUTPUT ${builtin_c}
  COMMAND ${CMAKE_COMMAND} "-DCASES=${case_files}" -DOUTPUT=${builtin_c}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedCases.cmake
  DEPENDS ${case_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedCases.cmake
  COMMENT "Embedding the built-in cases"
  VERBATIM)

tb_library(verify
  SOURCES case.c vocabulary.c state.c verification.c study.c status.c ${builtin_c}
  HEADER tb_verify.h
  PUBLIC tb_physics tb_compare
  PRIVATE tb_analytic PkgConfig::tb_fyaml PkgConfig::tb_gsl)
# builtin_cases.c includes the internal header
target_include_directories(tb_verify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
