# Unit tests of the CLI: the case parser and builder (case.h) and the checks
# (checks.h), linking tb_cli (everything of the CLI but main).
tb_unit_test(test_cli test_case.c test_checks.c)
target_link_libraries(test_cli PRIVATE tb_cli tb_analytic tb_compare m)
target_compile_definitions(test_cli PRIVATE TB_CLI_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The tetherbench command itself: exit status and the exact text it prints,
# run by RunCli.cmake (see its header for the keywords). Tests that write
# files get a fresh directory under the build tree; the bad-input ones run in
# data/ so that messages name the files as given on the command line.
# Arguments are separated by "|". Each test takes well under a second.
set(cli_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(tb_cli_test name)
  cmake_parse_arguments(T "IN_DATA" "RC;STDERR;STDOUT;STDERR_REGEX;STDOUT_REGEX;ARGS;PRE;JSON_EQ;JSON_LENGTH;FILE;FILE_REGEX;NO_FILE" "" ${ARGN})
  if(T_IN_DATA)
    set(where -DCWD=${cli_data})
  else()
    set(where -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  endif()
  set(defs)
  foreach(key STDERR STDOUT STDERR_REGEX STDOUT_REGEX PRE JSON_EQ JSON_LENGTH FILE FILE_REGEX NO_FILE)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:tetherbench> ${where} "-DARGS=${T_ARGS}" -DRC=${T_RC} ${defs}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake)
  set_tests_properties(cli_${name} PROPERTIES LABELS unit TIMEOUT 20)
endfunction()

set(see_help "\\n(see 'tetherbench --help')")

# ---- usage: exit 0 for help and information, 2 for bad usage ----
tb_cli_test(help ARGS "--help" RC 0 STDERR EMPTY
  STDOUT_REGEX "^usage: tetherbench COMMAND \\[ARGS\\]\n.*exit status: 0 passed, 1 a check failed, 2 bad usage or bad input\\.\n")
tb_cli_test(no_arguments ARGS "" RC 2 STDOUT EMPTY STDERR_REGEX "^usage: tetherbench COMMAND")
tb_cli_test(version ARGS "--version" RC 0 STDOUT "tetherbench ${PROJECT_VERSION}" STDERR EMPTY)
tb_cli_test(unknown_command ARGS "bogus" RC 2 STDOUT EMPTY STDERR "tetherbench: unknown command 'bogus'${see_help}")
tb_cli_test(unknown_option ARGS "run|libration-in-1km|--bogus" RC 2 STDOUT EMPTY
  STDERR "tetherbench: unknown option or missing value: --bogus")
tb_cli_test(missing_option_value ARGS "run|libration-in-1km|--t-end" RC 2
  STDERR "tetherbench: unknown option or missing value: --t-end")
tb_cli_test(bad_option_value ARGS "check|libration-in-1km|--rtol|abc" RC 2
  STDERR "tetherbench: --rtol: 'abc' is not a positive number")
tb_cli_test(bad_integrator ARGS "run|libration-in-1km|--integrator|rk4" RC 2
  STDERR "tetherbench: --integrator: 'rk4' is not one of bdf, adams, erk")
tb_cli_test(run_without_case ARGS "run" RC 2
  STDERR "tetherbench: give a CASE (built-in id or YAML file$<SEMICOLON> see 'tetherbench list')")
tb_cli_test(run_json_refused ARGS "run|libration-in-1km|--json" RC 2
  STDERR "tetherbench: run: --json is not an option of run${see_help}")
tb_cli_test(list_bad_argument ARGS "list|--jsn" RC 2 STDOUT EMPTY
  STDERR "tetherbench: list: unexpected argument --jsn${see_help}")
tb_cli_test(validate_usage ARGS "validate|libration-in-1km" RC 2
  STDERR "tetherbench: validate: give CASE and FILE.csv${see_help}")
tb_cli_test(analytic_unknown ARGS "analytic|bogus" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic: unknown solution 'bogus' (see 'tetherbench list')")

# ---- information ----
file(GLOB builtin_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testcases/*.yaml)
list(LENGTH builtin_cases ncases)
tb_cli_test(list ARGS "list" RC 0 STDERR EMPTY
  STDOUT_REGEX "^built-in cases:\n.*\n  libration-in-1km +[a-z]+[^\n]*\n.*\n\nanalytic solutions [^\n]+\n  libration +[a-z]")
tb_cli_test(list_json ARGS "list|--json" RC 0 STDERR EMPTY
  JSON_LENGTH "cases=${ncases}" JSON_EQ "analytic.0.name=libration"
  STDOUT_REGEX "{\"id\":\"libration-in-1km\",\"description\":\"[^\"]+\"}")
tb_cli_test(analytic_libration_json ARGS "analytic|libration|--json" RC 0 STDERR EMPTY
  JSON_EQ "name=libration|params.altitude=300000|params.plane=in|results.ratio=1"
  STDOUT_REGEX "\"n\":0\\.001156873575980[0-9]*,\"omega\":0\\.00200376381153[0-9]*,")

# ---- bad case files: exit 2 and "file:line: field: problem" ----
tb_cli_test(case_unknown_key IN_DATA ARGS "run|bad-typo.yaml" RC 2 STDOUT EMPTY
  STDERR "bad-typo.yaml:4: orbit.altitudee: unknown key")
tb_cli_test(case_not_a_number IN_DATA ARGS "check|bad-mass.yaml" RC 2
  STDERR "bad-mass.yaml:7: bodies[1].mass: not a number: 'heavy'")
# The YAML error is on line 7 (libfyaml's error lines are 1-based).
tb_cli_test(case_yaml_syntax IN_DATA ARGS "validate|bad-syntax.yaml|none.csv" RC 2
  STDERR "bad-syntax.yaml:7: yaml: missing comma in flow mapping")
tb_cli_test(case_missing IN_DATA ARGS "run|no-such-case.yaml" RC 2
  STDERR "no-such-case.yaml: no built-in case of that id and no such file (see 'tetherbench list')")
tb_cli_test(case_without_checks IN_DATA ARGS "check|no-checks.yaml" RC 2
  STDERR "no-checks.yaml: checks: the case has no checks")

# ---- runs ----
tb_cli_test(run_short ARGS "run|libration-in-1km|--t-end|2000|-o|out.csv" RC 0 STDOUT EMPTY
  STDERR_REGEX "^libration-in-1km: wrote out\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, bdf, rtol 1e-12\\)\n$"
  FILE out.csv FILE_REGEX "^# tetherbench-csv: 1\n# case: libration-in-1km\n")
tb_cli_test(run_options ARGS "run|libration-in-1km|--t-end|100|--dt-out|5|--integrator|erk|--rtol|1e-9|-o|o.csv" RC 0
  STDERR_REGEX "^libration-in-1km: wrote o\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, erk, rtol 1e-09\\)\n$"
  FILE o.csv FILE_REGEX "\n100,[^\n]*\n$")
tb_cli_test(run_bad_run_options ARGS "run|libration-in-1km|--t-end|5|-o|x.csv" RC 2
  STDERR "testcases/libration-in-1km.yaml: dt_out must be positive and at most t_end" NO_FILE x.csv)
# An output file that cannot be created is bad input (2), not a failed check.
tb_cli_test(run_unwritable_output ARGS "run|libration-in-1km|--t-end|100|-o|no-dir/x.csv" RC 2
  STDERR "testcases/libration-in-1km.yaml: no-dir/x.csv: cannot create the output file")

# ---- validate: the same checks on a file ----
tb_cli_test(validate_pass PRE "run|libration-in-1km|--t-end|2000|-o|1km.csv" ARGS "validate|libration-in-1km|1km.csv"
  RC 0 STDERR EMPTY
  STDOUT_REGEX "\nlibration-in-1km +omega_libration +pass .*\nlibration-in-1km on 1km\\.csv: passed\n$")
# libration-in-tss (20 km) librates 3e-3 slower than the 1 km system
# (finite-length term delta L/R): checked against the 1 km case's frequency
# and 1e-7 tolerance it must fail.
tb_cli_test(validate_fail PRE "run|libration-in-tss|--t-end|2000|-o|tss.csv" ARGS "validate|libration-in-1km|tss.csv"
  RC 1 STDERR EMPTY
  STDOUT_REGEX "\nlibration-in-1km +omega_libration +FAIL .*\nlibration-in-1km on tss\\.csv: FAILED\n$")
tb_cli_test(validate_json PRE "run|libration-in-1km|--t-end|2000|-o|1km.csv" ARGS "validate|libration-in-1km|1km.csv|--json"
  RC 0 STDERR EMPTY JSON_EQ "case=libration-in-1km|passed=ON|checks.0.name=omega_libration|checks.0.passed=ON")
tb_cli_test(validate_bad_csv IN_DATA ARGS "validate|libration-in-1km|bad-number.csv" RC 2
  STDERR "bad-number.csv:5: cm.ry: not a number: 'abc'")
tb_cli_test(validate_missing_column IN_DATA ARGS "validate|libration-in-1km|no-theta.csv" RC 2
  STDERR "no-theta.csv: line.theta: column missing (needed by check 'omega_libration')")
tb_cli_test(validate_missing_file ARGS "validate|libration-in-1km|nofile.csv" RC 2
  STDERR "nofile.csv: cannot open: No such file or directory")
tb_cli_test(spectrum PRE "run|libration-in-1km|--t-end|2000|-o|1km.csv" ARGS "spectrum|1km.csv|--column|line.theta|--peaks|1|--json"
  RC 0 STDERR EMPTY JSON_EQ "column=line.theta" JSON_LENGTH "peaks=1")
