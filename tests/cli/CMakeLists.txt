# Unit tests of the CLI: the case parser and builder (case.h) and the checks
# (checks.h), linking tb_cli (everything of the CLI but main).
tb_unit_test(test_cli test_case.c test_checks.c)
target_link_libraries(test_cli PRIVATE tb_cli tb_analytic tb_compare m)
target_compile_definitions(test_cli PRIVATE TB_CLI_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The tetherbench command itself: exit status, and stderr/stdout text, run by
# RunCli.cmake (each in a fresh working directory under the build tree).
set(cli_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(cli_work ${CMAKE_CURRENT_BINARY_DIR}/work)
function(tb_cli_test name)
  cmake_parse_arguments(T "" "RC;STDERR;STDERR_REGEX;STDOUT_REGEX;ARGS;PRE;JSON_KEYS;DIR" "" ${ARGN})
  if(NOT T_DIR)
    set(T_DIR ${cli_work}/${name})
  endif()
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND}
      -DEXE=$<TARGET_FILE:tetherbench> -DWORKDIR=${T_DIR} -DFRESH=$<IF:$<BOOL:${T_DIR}>,1,0>
      "-DARGS=${T_ARGS}" "-DPRE=${T_PRE}" -DRC=${T_RC}
      "-DSTDERR=${T_STDERR}" "-DSTDERR_REGEX=${T_STDERR_REGEX}" "-DSTDOUT_REGEX=${T_STDOUT_REGEX}"
      "-DJSON_KEYS=${T_JSON_KEYS}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake)
  set_tests_properties(cli_${name} PROPERTIES LABELS unit TIMEOUT 30)
endfunction()
