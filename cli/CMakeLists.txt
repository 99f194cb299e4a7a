# The built-in cases, in the order `suite` runs them.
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

# Everything but main(), so that tests can link the CLI's pieces.
add_library(tb_cli STATIC case.c checks.c json.c analytic_cmd.c ${builtin_c})
target_include_directories(tb_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tb_cli PUBLIC tb_simulator tb_compare tb_analytic PRIVATE tb::fyaml)

add_executable(tetherbench main.c)
target_compile_definitions(tetherbench PRIVATE TB_VERSION="${PROJECT_VERSION}")
target_link_libraries(tetherbench PRIVATE tb_cli)
