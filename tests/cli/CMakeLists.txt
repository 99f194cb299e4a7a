# The tetherbench command itself: exit status and the exact text it prints,
# run by RunCli.cmake (see its header for the keywords). Tests that write
# files get a fresh directory under the build tree; the bad-input ones run in
# data/ so that messages name the files as given on the command line.
# Arguments are separated by "|". Each test takes well under a second except
# the few that simulate a whole case (at most a few seconds).
#
# Records for validate are the suite's own (PRE: run the case) edited by
# data/csv-edit.awk (SETUP), so that each differs from a correct record in
# one way only.
#
# Values travel as CMake list elements: none may hold ';' (write
# $<SEMICOLON> in expected text) or an unbalanced '[' (CMake does not split a
# list inside square brackets; match it with '.' in a regex), and an empty
# argument is dropped (pass it through WRAP "sh|-c|...").
set(cli_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(cli_keys STDERR STDOUT STDERR_REGEX STDOUT_REGEX PRE JSON_EQ JSON_LENGTH FILE FILE_REGEX NO_FILE SETUP UNCHANGED
    POST_CHECK TIMEOUT STDOUT_FILE WRAP)
# A hang guard, not a measure: the tests that simulate a whole case take a
# few seconds, several times that under the sanitizers (measured 11 to 14 s
# for the planar-equatorial-j2j4 ones under ASan on a loaded machine).
if(TB_SANITIZE)
  set(cli_timeout 60)
else()
  set(cli_timeout 20)
endif()
function(tb_cli_test name)
  cmake_parse_arguments(T "IN_DATA;PTY;UNPRIVILEGED" "RC;ARGS;${cli_keys}" "" ${ARGN})
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tb_cli_test(${name}): unknown arguments ${T_UNPARSED_ARGUMENTS}")
  endif()
  if(T_IN_DATA)
    set(where -DCWD=${cli_data})
    if(T_SETUP OR T_PRE)
      message(FATAL_ERROR "tb_cli_test(${name}): IN_DATA runs in the source tree: no PRE or SETUP")
    endif()
  else()
    set(where -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  endif()
  set(defs -DDATA=${cli_data})
  foreach(key IN LISTS cli_keys)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  if(T_PTY)
    list(APPEND defs -DPTY=ON -DSCRIPT=${TB_SCRIPT})
  endif()
  if(T_UNPRIVILEGED)
    list(APPEND defs -DUNPRIVILEGED=ON)
  endif()
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:tetherbench> ${where} "-DARGS=${T_ARGS}" -DRC=${T_RC} ${defs}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake)
  set_tests_properties(cli_${name} PROPERTIES LABELS unit TIMEOUT ${cli_timeout} SKIP_REGULAR_EXPRESSION "SKIPPED: ")
endfunction()
find_program(TB_SCRIPT script DOC "script(1) from util-linux: a pseudo-terminal for the progress tests")
find_program(TB_PRLIMIT prlimit DOC "prlimit(1) from util-linux: memory limits for the large-input tests")
# A memory cap for inputs that must fail without reading themselves into
# memory (not under ASan, which reserves terabytes of address space).
if(TB_PRLIMIT AND NOT TB_SANITIZE)
  set(cli_small_memory WRAP "${TB_PRLIMIT}|--as=268435456|--")
else()
  set(cli_small_memory)
endif()
# A correct record of libration-in-1km (10 orbits, 0.3 s) to edit.
set(full_1km PRE "run|libration-in-1km|-o|full.csv")
set(edit "awk -f \"$DATA/csv-edit.awk\"")

set(see_help "\\n(see 'tetherbench --help')")

# ---- usage: exit 0 for help and information, 2 for bad usage ----
tb_cli_test(help ARGS "--help" RC 0 STDERR EMPTY
  STDOUT_REGEX "^usage: tetherbench COMMAND \\[ARGS\\]\n.*exit status: 0 passed, 1 a check failed \\(sweep: a run failed\\), 2 bad usage or\nbad input\\.\n")
tb_cli_test(no_arguments ARGS "" RC 2 STDOUT EMPTY STDERR_REGEX "^usage: tetherbench COMMAND")
tb_cli_test(command_help ARGS "check|--help" RC 0 STDERR EMPTY STDOUT_REGEX "^usage: tetherbench COMMAND")
tb_cli_test(version ARGS "--version" RC 0 STDOUT "tetherbench ${PROJECT_VERSION}" STDERR EMPTY)
tb_cli_test(unknown_command ARGS "bogus" RC 2 STDOUT EMPTY STDERR "tetherbench: unknown command 'bogus'${see_help}")
tb_cli_test(unknown_option ARGS "run|libration-in-1km|--bogus" RC 2 STDOUT EMPTY
  STDERR "tetherbench: unknown option or missing value: --bogus")
tb_cli_test(missing_option_value ARGS "run|libration-in-1km|--t-end" RC 2
  STDERR "tetherbench: unknown option or missing value: --t-end")
tb_cli_test(bad_option_value ARGS "check|libration-in-1km|--rtol|abc" RC 2
  STDERR "tetherbench: --rtol: 'abc' is not a positive number")
tb_cli_test(bad_integrator ARGS "run|libration-in-1km|--integrator|rk4" RC 2
  STDERR "tetherbench: --integrator: 'rk4' is not one of bdf, adams, erk, dirk, auto")
tb_cli_test(max_order_not_an_order ARGS "run|libration-in-1km|--max-order|2.5" RC 2
  STDERR "tetherbench: --max-order: '2.5' is not an order (1 to 5 for bdf, 1 to 12 for adams)")
tb_cli_test(max_order_too_high ARGS "run|libration-in-1km|--integrator|bdf|--max-order|6|-o|-" RC 2 STDOUT EMPTY
  STDERR "tetherbench: max order 6: bdf takes 1 to 5")
tb_cli_test(max_order_of_erk ARGS "check|libration-in-1km|--integrator|erk|--max-order|3" RC 2 STDOUT EMPTY
  STDERR "tetherbench: max order 3: only bdf and adams take a max order")
tb_cli_test(max_order_of_auto ARGS "check|libration-in-1km|--integrator|auto|--max-order|2" RC 2 STDOUT EMPTY
  STDERR "tetherbench: max order 2: auto chooses the method and its order (give bdf or adams)")
tb_cli_test(auto_says_what_ran ARGS "run|libration-out-tss|--integrator|auto|-o|out.csv|--t-end|200" RC 0
  STDERR_REGEX "^libration-out-tss: wrote out\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, bdf, rtol 1e-10\\)\n$")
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
list(REMOVE_ITEM builtin_cases ${PROJECT_SOURCE_DIR}/testcases/database.yaml) # the data base, not a case
list(LENGTH builtin_cases ncases)
# Every built-in case on a line of its own with its description: none
# "(invalid: ...)".
string(REPEAT "  [a-z0-9.-]+ +[^ (\n][^\n]*\n" ${ncases} case_lines)
tb_cli_test(list ARGS "list" RC 0 STDERR EMPTY
  STDOUT_REGEX "^built-in cases \\(tetherbench show ID prints one in full\\):\n${case_lines}\nanalytic solutions [^\n]+\n  libration +[a-z]")
tb_cli_test(list_has_1km ARGS "list" RC 0 STDERR EMPTY
  STDOUT_REGEX "\n  libration-in-1km +in-plane libration, 1 km elastic tether[^\n]*\n")
tb_cli_test(list_json ARGS "list|--json" RC 0 STDERR EMPTY
  JSON_LENGTH "cases=${ncases}" JSON_EQ "analytic.0.name=libration"
  STDOUT_REGEX "{\"id\":\"libration-in-1km\",\"description\":\"[^\"]+\"}")
tb_cli_test(analytic_libration_json ARGS "analytic|libration|--json" RC 0 STDERR EMPTY
  JSON_EQ "name=libration|params.altitude=300000|params.plane=in|results.ratio=1"
  STDOUT_REGEX "\"n\":0\\.001156873575980[0-9]*,\"omega\":0\\.00200376381153[0-9]*,")

# ---- the elevator crawl laws (docs/analytic/elevator-control-laws.md) ----
# The report's first RE run (t_c = 1329.3 s) in text, the default 400 s run
# in JSON, the MHT and MIMCL reconstructions at their scenario parameters.
tb_cli_test(analytic_re_law ARGS "analytic|re-law|alpha_inv=100|delay=500" RC 0 STDERR EMPTY
  STDOUT_REGEX "^re-law\n  duration +1329\\.34243664951[0-9]* s\n  peak_speed +0\\.03276[0-9]* m/s\n")
tb_cli_test(analytic_re_law_json ARGS "analytic|re-law|--json" RC 0 STDERR EMPTY
  JSON_EQ "name=re-law|params.distance=10|params.alpha_inv=400|params.gamma=4|params.delay=1000|params.tau=0.001"
  STDOUT_REGEX "\"duration\":4317\\.369746598[0-9]*,\"peak_speed\":0\\.0081919999[0-9]*,")
tb_cli_test(analytic_mht_law_json ARGS "analytic|mht-law|--json" RC 0 STDERR EMPTY
  JSON_EQ "name=mht-law|params.chi=0.20000000000000001|results.dl=0"
  STDOUT_REGEX "\"peak_speed\":0\\.00201016708824[0-9]*,\"peak_acceleration\":2\\.01965919275[0-9]*e-05,\"peak_deceleration\":1\\.00982959637[0-9]*e-05,")
tb_cli_test(analytic_mimcl_law_json ARGS "analytic|mimcl-law|distance=9.75|--json" RC 0 STDERR EMPTY
  JSON_EQ "name=mimcl-law|params.distance=9.75"
  STDOUT_REGEX "\"peak_acceleration\":2\\.9537515694[0-9]*e-05,\"peak_deceleration\":2\\.9537515694[0-9]*e-05,")
tb_cli_test(analytic_law_at_t ARGS "analytic|re-law|delay=0|t=0|--json" RC 0 STDERR EMPTY
  JSON_EQ "results.dl=0.625|results.dl_accel=1.171875e-05")
tb_cli_test(analytic_law_bad_key ARGS "analytic|mht-law|delay=1000" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic mht-law: 'delay=1000' is not key=value with a key of this solution:\n  distance         total controlled change of the tether's length dl_T, m\n  alpha_inv        time constant 1/alpha, s\n  gamma            steepness of the tanh ramp tanh(gamma alpha t), >= 0.5\n  chi              share of the distance in the ramps (1 - chi at constant speed)\n  tau              duration: until dl is within tau dl_T of the end\n  t                time since the start of the crawl, s (for dl, dl_rate, dl_accel)")
tb_cli_test(analytic_law_out_of_domain ARGS "analytic|re-law|tau=0" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic re-law: argument outside the analytic solution's domain of validity (distance > 0, alpha_inv > 0, gamma > 0, delay >= 0, 0 < tau < 1)")
# The history: uniform CSV, written atomically, every 100 s to the duration.
tb_cli_test(analytic_law_history ARGS "analytic|re-law|--history|h.csv|--dt-out|100" RC 0 STDOUT EMPTY
  STDERR "re-law: wrote h.csv (45 rows, t = 0 to 4400 s)" FILE h.csv
  FILE_REGEX "^# tetherbench-csv: 1\n# solution: re-law\n# generator: tetherbench [^\n]+\n# re-law.distance: 10\n# re-law.alpha_inv: 400\n# re-law.gamma: 4\n# re-law.delay: 1000\n# re-law.tau: 0.001\nt,dl,dl_rate,dl_accel\n0,0\\.00033113849898[0-9]*,[^\n]+\n.*\n1000,0\\.625,0\\.0031250000000000002,1\\.171875e-05\n.*\n4400,9\\.99[0-9]*,[^\n]+\n$")
tb_cli_test(analytic_law_history_stdout ARGS "analytic|mimcl-law|chi=1|--history|-|--dt-out|400" RC 0 STDERR EMPTY
  STDOUT_REGEX "\nt,dl,dl_rate,dl_accel\n0,0,0,[^\n]+\n400,[^\n]+\n800,4000,0,[^\n]+\n$")
tb_cli_test(analytic_law_history_refuses_a_directory SETUP "mkdir h.csv" ARGS "analytic|re-law|--history|h.csv" RC 2
  STDOUT EMPTY STDERR "tetherbench analytic re-law: h.csv: exists and is not a regular file: refusing to replace it"
  POST_CHECK "test -d h.csv")
# Any solution with a function of time has a history: --t-end where it has no duration.
tb_cli_test(analytic_coupling_history ARGS "analytic|libration-coupling|--history|-|--t-end|2|--dt-out|1" RC 0
  STDERR EMPTY STDOUT_REGEX "\n# libration-coupling.altitude: 300000\n# libration-coupling.phi0: 0.01\nt,theta\n0,0\n1,[^\n]+\n2,[^\n]+\n$")
tb_cli_test(analytic_history_needs_an_end ARGS "analytic|libration-coupling|--history|-" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic libration-coupling: --history: give --t-end SECONDS")
tb_cli_test(analytic_history_needs_time ARGS "analytic|libration|--history|-" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic libration: --history: this solution has no function of time (key t)")
tb_cli_test(analytic_history_options_alone ARGS "analytic|re-law|--dt-out|5" RC 2 STDOUT EMPTY
  STDERR "tetherbench: analytic: --dt-out and --t-end go with --history FILE.csv${see_help}")

# ---- bad case files: exit 2 and "file:line: field: problem" ----
tb_cli_test(case_unknown_key IN_DATA ARGS "run|bad-typo.yaml" RC 2 STDOUT EMPTY
  STDERR "bad-typo.yaml:5: orbit.altitudee: unknown key")
tb_cli_test(case_not_a_number IN_DATA ARGS "check|bad-mass.yaml" RC 2
  STDERR "bad-mass.yaml:8: bodies[1].mass: not a number: 'heavy'")
# The YAML error is on line 8 (libfyaml's error lines are 1-based).
tb_cli_test(case_yaml_syntax IN_DATA ARGS "validate|bad-syntax.yaml|none.csv" RC 2
  STDERR "bad-syntax.yaml:8: yaml: missing comma in flow mapping")
tb_cli_test(case_missing IN_DATA ARGS "run|no-such-case.yaml" RC 2
  STDERR "no-such-case.yaml: no built-in case of that id and no such file (see 'tetherbench list')")
tb_cli_test(case_without_checks IN_DATA ARGS "check|no-checks.yaml" RC 2
  STDERR "no-checks.yaml:1: checks: the case has no checks")

# ---- runs ----
tb_cli_test(run_short ARGS "run|libration-in-1km|--t-end|2000|-o|out.csv" RC 0 STDOUT EMPTY
  STDERR_REGEX "^libration-in-1km: wrote out\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, bdf, rtol 1e-12\\)\n$"
  FILE out.csv FILE_REGEX "^# tetherbench-csv: 1\n# case: libration-in-1km\n")
tb_cli_test(run_options ARGS "run|libration-in-1km|--t-end|100|--dt-out|5|--integrator|erk|--rtol|1e-9|-o|o.csv" RC 0
  STDERR_REGEX "^libration-in-1km: wrote o\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, erk, rtol 1e-09\\)\n$"
  FILE o.csv FILE_REGEX "\n100,[^\n]*\n$")
# dirk names its table; --dirk-stages 7 picks the other one, anything but 7 or 8 is refused.
tb_cli_test(run_dirk_default ARGS "run|libration-in-1km|--t-end|200|--integrator|dirk|--rtol|1e-8|-o|d.csv" RC 0
  STDERR_REGEX "^libration-in-1km: wrote d\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, dirk ARK5\\(4\\)8L\\[2\\]SA, rtol 1e-08\\)\n$")
tb_cli_test(run_dirk_seven_stages ARGS "run|libration-in-1km|--t-end|200|--integrator|dirk|--dirk-stages|7|--rtol|1e-8|-o|d.csv" RC 0
  STDERR_REGEX "^libration-in-1km: wrote d\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, dirk ESDIRK5\\(4\\)7L\\[2\\]SA, rtol 1e-08\\)\n$")
tb_cli_test(run_dirk_stages_refused ARGS "run|libration-in-1km|--integrator|dirk|--dirk-stages|6|-o|d.csv" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --dirk-stages: '6' is not 7 or 8" NO_FILE d.csv)
# --t-end 5 with the case's dt_out of 20 s: the option given is to blame.
tb_cli_test(run_bad_run_options ARGS "run|libration-in-1km|--t-end|5|-o|x.csv" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --t-end: the case's dt_out: 20 s is longer than the run (t_end 5 s)" NO_FILE x.csv)
# An output file that cannot be created is bad input (2), not a failed check,
# with the OS's reason; the case file is not at fault.
tb_cli_test(run_unwritable_output ARGS "run|libration-in-1km|--t-end|100|-o|no-dir/x.csv" RC 2 STDOUT EMPTY
  STDERR "tetherbench: -o: no-dir/x.csv: cannot create the output file in no-dir: No such file or directory")

# ---- validate: the same checks on a file ----
# validate needs the case's whole run (t_end 10 orbits): the full case.
tb_cli_test(validate_pass PRE "run|libration-in-1km|-o|1km.csv" ARGS "validate|libration-in-1km|1km.csv"
  RC 0 STDERR EMPTY
  STDOUT_REGEX "\nlibration-in-1km +omega_libration +pass .*\nlibration-in-1km on 1km\\.csv: passed\n$")
# A record of the right case and length that is simply inaccurate: erk at
# rtol 1e-4 is 6e-4 off the libration frequency, the tolerance 1e-7. (A
# record of another case, as this test once used, is now refused: see
# validate_wrong_case.) The failure says why the tolerance is what it is and
# what usually causes such a failure.
tb_cli_test(validate_fail PRE "run|libration-in-1km|--integrator|erk|--rtol|1e-4|-o|loose.csv"
  ARGS "validate|libration-in-1km|loose.csv" RC 1 STDERR EMPTY
  STDOUT_REGEX "\nlibration-in-1km +omega_libration +FAIL [^\n]*\n +omega_linearised +FAIL [^\n]*\n  omega_libration failed: [0-9.e-]+ against a tolerance of 1e-07\n    tolerance: the solution neglects [^\n]+\n    likely cause: [^\n]+\n  omega_linearised failed: [0-9.e-]+ against a tolerance of 1e-08\n    tolerance: the linearised model's mode [^\n]+\n    likely cause: [^\n]+\nlibration-in-1km on loose\\.csv: FAILED\n$")
# The energy with a series damper (docs/analytic/longitudinal-damper.md): the
# series run's record passes damper-series-ringdown's energy check, and fails
# it when the case calls the unit a parallel damper (its deformation then
# counts as the tether's stretch: 3.9e-4 of rise).
tb_cli_test(validate_series_damper PRE "run|damper-series-ringdown|-o|series.csv"
  ARGS "validate|damper-series-ringdown|series.csv" RC 0 STDERR EMPTY
  STDOUT_REGEX "\ndamper-series-ringdown +energy_never_increases +pass ")
tb_cli_test(validate_series_damper_as_parallel PRE "run|damper-series-ringdown|-o|series.csv"
  ARGS "validate|${cli_data}/damper-series-as-parallel.yaml|series.csv" RC 1 STDERR EMPTY
  STDOUT_REGEX "\ndamper-series-ringdown +energy_never_increases +FAIL +[0-9.e-]+ ")
tb_cli_test(validate_json PRE "run|libration-in-1km|-o|1km.csv" ARGS "validate|libration-in-1km|1km.csv|--json"
  RC 0 STDERR EMPTY JSON_EQ "case=libration-in-1km|passed=ON|checks.0.name=omega_libration|checks.0.passed=ON")
tb_cli_test(validate_bad_csv IN_DATA ARGS "validate|libration-in-1km|bad-number.csv" RC 2
  STDERR "bad-number.csv:5: cm.ry: not a number: 'abc'")
tb_cli_test(validate_missing_column ${full_1km} SETUP "${edit} -v op=drop-column -v name=line.theta full.csv > no-theta.csv"
  ARGS "validate|libration-in-1km|no-theta.csv" RC 2 STDOUT EMPTY
  STDERR_REGEX "^no-theta\\.csv:[0-9]+: line\\.theta: column missing from the header \\(needed by check 'omega_libration'\\)\n$")
tb_cli_test(validate_missing_file ARGS "validate|libration-in-1km|nofile.csv" RC 2
  STDERR "nofile.csv: cannot open: No such file or directory")
tb_cli_test(spectrum PRE "run|libration-in-1km|--t-end|2000|-o|1km.csv" ARGS "spectrum|1km.csv|--column|line.theta|--peaks|1|--json"
  RC 0 STDERR EMPTY JSON_EQ "column=line.theta" JSON_LENGTH "peaks=1")
# a plain CSV from another tool (header t,x, no metadata): read, and said so;
# the tone is 2 cos(0.3 t + 0.1) + 0.5, sampled every second
tb_cli_test(spectrum_plain_csv IN_DATA ARGS "spectrum|plain-tone.csv|--column|x|--peaks|1" RC 0
  STDERR "plain-tone.csv: a plain CSV (no '# tetherbench-csv: 1' line): read by its header row, no metadata"
  STDOUT_REGEX "0\\.2999999999999[0-9]* +2(\\.0*)? +0\\.10000000 ")
tb_cli_test(validate_plain_csv_refused IN_DATA ARGS "validate|libration-in-1km|plain-tone.csv" RC 2 STDOUT EMPTY
  STDERR "plain-tone.csv:1: tetherbench-csv: first line must be '# tetherbench-csv: 1'")

# ---- output paths: never replace anything but a regular file ----
# As root, rename() would replace /dev/null itself: refused, still a device.
tb_cli_test(run_output_dev_null ARGS "run|libration-in-1km|--t-end|100|-o|/dev/null" RC 2 STDOUT EMPTY
  STDERR "tetherbench: -o: /dev/null: exists and is a character device, not a regular file: refusing to replace it"
  POST_CHECK "test -c /dev/null")
tb_cli_test(run_output_fifo SETUP "mkfifo fifo" ARGS "run|libration-in-1km|--t-end|100|-o|fifo" RC 2 STDOUT EMPTY
  STDERR "tetherbench: -o: fifo: exists and is a FIFO, not a regular file: refusing to replace it"
  POST_CHECK "test -p fifo" TIMEOUT 10)
tb_cli_test(run_output_symlink SETUP "echo old > target.csv && ln -s target.csv link.csv"
  ARGS "run|libration-in-1km|--t-end|100|-o|link.csv" RC 2 STDOUT EMPTY
  STDERR "tetherbench: -o: link.csv: exists and is a symbolic link, not a regular file: refusing to replace it"
  UNCHANGED link.csv POST_CHECK "test -L link.csv && test \"$(readlink link.csv)\" = target.csv")
tb_cli_test(run_output_directory SETUP "mkdir out.csv" ARGS "run|libration-in-1km|--t-end|100|-o|out.csv" RC 2
  STDOUT EMPTY STDERR "tetherbench: -o: out.csv: exists and is a directory, not a regular file: refusing to replace it"
  POST_CHECK "test -d out.csv && test -z \"$(ls -A out.csv)\"")
# The default output ID.csv is no option: the message names the path alone.
tb_cli_test(run_default_output_directory SETUP "mkdir libration-in-1km.csv" ARGS "run|libration-in-1km|--t-end|100"
  RC 2 STDOUT EMPTY
  STDERR "tetherbench: libration-in-1km.csv: exists and is a directory, not a regular file: refusing to replace it")
# (An empty argument cannot travel in a CMake list: sh passes it.)
tb_cli_test(run_output_empty WRAP "sh|-c|exec \"$0\" run libration-in-1km --t-end 100 -o ''" ARGS "" RC 2 STDOUT EMPTY
  STDERR "tetherbench: -o: the path is empty")
tb_cli_test(run_output_under_file SETUP "echo x > file" ARGS "run|libration-in-1km|--t-end|100|-o|file/x.csv" RC 2
  STDOUT EMPTY STDERR "tetherbench: -o: file/x.csv: cannot check the output path: Not a directory" UNCHANGED file)
# A directory the user cannot write to (as root: run as nobody; skipped
# where that cannot be done): the OS's reason (O_TMPFILE or mkstemp).
tb_cli_test(run_output_unwritable_directory UNPRIVILEGED SETUP "mkdir ro && chmod 555 ro"
  ARGS "run|libration-in-1km|--t-end|100|-o|ro/x.csv" RC 2 STDOUT EMPTY
  STDERR_REGEX "^tetherbench: -o: ro/x\\.csv: cannot create [^\n]*: Permission denied\n$"
  POST_CHECK "test -z \"$(ls -A ro)\"")
# 361 characters (./ 177 times): longer than any fixed buffer of 256 or 360.
string(REPEAT "./" 177 dots)
tb_cli_test(run_output_long_path ARGS "run|libration-in-1km|--t-end|100|-o|${dots}out.csv" RC 0 STDOUT EMPTY
  STDERR_REGEX "^libration-in-1km: wrote (\\./)+out\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, bdf, rtol 1e-12\\)\n$"
  FILE out.csv FILE_REGEX "^# tetherbench-csv: 1\n# case: libration-in-1km\n.*\n100,[^\n]*\n$")
# Beyond PATH_MAX: the OS's reason survives the message's length.
string(REPEAT "./" 2100 dots)
tb_cli_test(run_output_path_too_long ARGS "run|libration-in-1km|--t-end|100|-o|${dots}out.csv" RC 2 STDOUT EMPTY
  STDERR_REGEX "^tetherbench: -o: (\\./)+out\\.csv: cannot check the output path: File name too long\n$")
tb_cli_test(run_output_stdout ARGS "run|libration-in-1km|--t-end|100|-o|-" RC 0
  STDERR_REGEX "^libration-in-1km: wrote - \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, bdf, rtol 1e-12\\)\n$"
  STDOUT_REGEX "^# tetherbench-csv: 1\n# case: libration-in-1km\n(# [^\n]+\n)+t,cm\\.rx,[^\n]*\n0,[^\n]*\n(.*\n)?100,[^\n]*\n$")
# Output that cannot be written is never exit 0.
tb_cli_test(run_output_stdout_full ARGS "run|libration-in-1km|--t-end|100|-o|-" STDOUT_FILE /dev/full RC 2
  STDERR "tetherbench: -o: -: cannot write to standard output: No space left on device")
tb_cli_test(list_stdout_full ARGS "list" STDOUT_FILE /dev/full RC 2
  STDERR "tetherbench: cannot write to standard output: No space left on device")
# A failed run leaves an existing output file exactly as it was.
tb_cli_test(run_failed_keeps_file PRE "run|libration-in-1km|--t-end|100|-o|out.csv"
  ARGS "run|libration-in-1km|--t-end|5|-o|out.csv" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --t-end: the case's dt_out: 20 s is longer than the run (t_end 5 s)"
  UNCHANGED out.csv FILE out.csv FILE_REGEX "\n100,[^\n]*\n$")
tb_cli_test(run_bad_case_keeps_file PRE "run|libration-in-1km|--t-end|100|-o|out.csv"
  SETUP "cp \"$DATA/compressed.yaml\" ."
  ARGS "run|compressed.yaml|-o|out.csv" RC 2 STDOUT EMPTY
  STDERR "compressed.yaml:14: tether[1]: equilibrium: at the initial attitude the gravity gradient pushes the line together (a line at rest more than 54.7 deg from the vertical, or rates too low to hold it): segment s2 would be compressed"
  UNCHANGED out.csv FILE out.csv FILE_REGEX "^# tetherbench-csv: 1\n# case: libration-in-1km\n.*\n100,[^\n]*\n$")
tb_cli_test(run_limit_keeps_file PRE "run|libration-in-1km|--t-end|100|-o|out.csv"
  ARGS "run|libration-in-1km|--max-output-mb|0.001|-o|out.csv" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --max-output-mb: the output would be 1.7 MB (2716 rows every 20 s over 54311.8 s): above the limit of 0.001 MB"
  UNCHANGED out.csv)

# ---- options: each once, in range, named in the message ----
foreach(opt IN ITEMS "--rtol|1e-8|--rtol|1e-9" "-o|a.csv|-o|b.csv" "--integrator|bdf|--integrator|erk"
                     "--t-end|100|--t-end|200" "--dt-out|5|--dt-out|10" "--max-output-mb|5|--max-output-mb|6")
  string(REGEX MATCH "^[^|]+" o "${opt}")
  string(REGEX REPLACE "^-+" "" n "${o}")
  string(REPLACE "-" "_" n "${n}")
  tb_cli_test(run_twice_${n} ARGS "run|libration-in-1km|${opt}" RC 2 STDOUT EMPTY
    STDERR "tetherbench: ${o}: given twice" NO_FILE a.csv)
endforeach()
tb_cli_test(check_twice_rtol ARGS "check|libration-in-1km|--rtol|1e-8|--rtol|1e-9" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --rtol: given twice")
tb_cli_test(run_rtol_too_large ARGS "run|libration-in-1km|--rtol|1" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --rtol: 1 is outside [1e-15, 0.01] (below: beyond double precision)"
  NO_FILE libration-in-1km.csv)
tb_cli_test(run_dt_out_too_many_rows ARGS "run|libration-in-1km|--dt-out|1e-6" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --dt-out: 1e-06 s gives 5.43e+10 output rows over 54311.8 s: at most 1e+07"
  NO_FILE libration-in-1km.csv)
# Only --t-end given: the case's dt_out of 0.01 s then gives too many rows.
tb_cli_test(run_t_end_too_many_rows ARGS "run|modes-longitudinal-fixed|--t-end|1e6" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --t-end: the case's dt_out: 0.01 s gives 1e+08 output rows over 1e+06 s: at most 1e+07")
tb_cli_test(run_t_end_too_many_orbits ARGS "run|libration-in-1km|--t-end|1e12" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --t-end: 1e+12 s is 1.84122e+08 orbits of 5431.18 s: at most 10000")
tb_cli_test(run_dt_out_longer_than_run ARGS "run|libration-in-1km|--t-end|10|--dt-out|20" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --dt-out: 20 s is longer than the run (t_end 10 s)")
tb_cli_test(run_max_output ARGS "run|libration-in-1km|--max-output-mb|0.001" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --max-output-mb: the output would be 1.7 MB (2716 rows every 20 s over 54311.8 s): above the limit of 0.001 MB"
  NO_FILE libration-in-1km.csv)
# The default limit is --help's 1024 MB.
tb_cli_test(run_default_output_limit ARGS "run|libration-in-1km|--t-end|1e6|--dt-out|0.1" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --max-output-mb: the output would be 6.25e+03 MB (10000001 rows every 0.1 s over 1e+06 s): above the limit of 1024 MB")
tb_cli_test(run_max_output_zero ARGS "run|libration-in-1km|--max-output-mb|0" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --max-output-mb: '0' is not a positive number")
tb_cli_test(check_max_output ARGS "check|libration-in-1km|--max-output-mb|0.001" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --max-output-mb: the output would be 1.7 MB (2716 rows every 20 s over 54311.8 s): above the limit of 0.001 MB")

# ---- converge: self-convergence of histories ----
set(rtols_bad "is not a decreasing list of three or more such as 1e-6,1e-8,1e-10${see_help}")
tb_cli_test(converge_rtols_two ARGS "converge|wg1-out-of-plane|--rtols|1e-6,1e-8" RC 2 STDOUT EMPTY
  STDERR "tetherbench: converge: --rtols: '1e-6,1e-8' ${rtols_bad}")
tb_cli_test(converge_rtols_increasing ARGS "converge|wg1-out-of-plane|--rtols|1e-8,1e-6,1e-10" RC 2 STDOUT EMPTY
  STDERR "tetherbench: converge: --rtols: '1e-8,1e-6,1e-10' ${rtols_bad}")
tb_cli_test(converge_beads_and_rtols ARGS "converge|wg2-bowed-tether|--rtols|1e-6,1e-8,1e-10|--beads|4,8" RC 2
  STDOUT EMPTY STDERR "tetherbench: converge: give --beads or --rtols, not both${see_help}")
tb_cli_test(converge_rtol_and_rtols ARGS "converge|wg1-out-of-plane|--rtols|1e-6,1e-8,1e-10|--rtol|1e-9" RC 2
  STDOUT EMPTY STDERR "tetherbench: converge: --rtol and --rtols: give one${see_help}")
tb_cli_test(converge_columns_empty ARGS "converge|wg1-out-of-plane|--rtols|1e-6,1e-8,1e-10|--columns|a,,b" RC 2
  STDOUT EMPTY
  STDERR "tetherbench: converge: --columns: 'a,,b' is not a list of 1 to 16 column names such as line.theta,line.phi${see_help}")
tb_cli_test(converge_no_reference_checks ARGS "converge|libration-in-1km|--rtols|1e-6,1e-8,1e-10" RC 2 STDOUT EMPTY
  STDERR "testcases/libration-in-1km.yaml:21: checks: no reference checks: name the columns to study")
tb_cli_test(converge_massless_in_beads ARGS "converge|wg1-out-of-plane|--beads|2,4,8|--quiet" RC 2 STDOUT EMPTY
  STDERR "testcases/wg1-out-of-plane.yaml:13: tether: a study in beads needs a segment with mass and beads")
tb_cli_test(converge_missing_column ARGS "converge|wg1-out-of-plane|--rtols|1e-6,1e-8,1e-10|--columns|line.psi|--quiet"
  RC 2 STDOUT EMPTY STDERR "rtol = 1e-06: the record has no column line.psi")
# A study that runs (0.1 s): the reference checks' six columns (the tension's
# peak and peak time read one), each with its
# order and error estimate; and the same study failing an order it does not
# have (over 1000 s the order in rtol of bdf is 0.66 and 0.70, not 2; auto
# would run adams here, 0.80).
tb_cli_test(converge_rtol_json ARGS "converge|wg1-out-of-plane|--rtols|1e-7,1e-9,1e-11|--t-end|1000|--quiet|--json"
  RC 0 STDERR EMPTY JSON_LENGTH "columns=6|rtol=3|columns.0.differences=2"
  JSON_EQ "study=self-convergence in rtol|columns.0.column=line.theta|columns.1.column=line.phi|columns.2.column=tether.tension|columns.5.column=subsatellite.z|passed=ON")
# A study in rtol of a case that names auto says which method runs every rtol
# (adams: wg1 is released at zero tension, docs/simulator.md).
tb_cli_test(converge_rtol_auto_says_its_method ARGS "converge|wg1-out-of-plane|--rtols|1e-7,1e-9,1e-11|--t-end|1000" RC 0
  STDERR_REGEX "^wg1-out-of-plane: auto picks adams at the case's rtol 1e-13, and every rtol of the study runs adams\n")
tb_cli_test(converge_rtol_wrong_order ARGS "converge|wg1-out-of-plane|--rtols|1e-7,1e-9,1e-11|--t-end|1000|--integrator|bdf|--quiet|--expect-order|2"
  RC 1 STDERR EMPTY
  STDOUT_REGEX "line.theta, self-convergence in rtol .*observed order 0.6[0-9]+ \\(two differences\\) \\(NOT as expected\\).*converge wg1-out-of-plane: FAILED\n$")

# ---- analytic: keys once, in the solution's domain ----
tb_cli_test(analytic_out_of_domain ARGS "analytic|j2-libration|J2=1e10" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic j2-libration: J2: eps = J2 (Re/R)^2 = 9.12e+09 is beyond the solution's first order (|eps| <= 0.02$<SEMICOLON> Earth: 1e-3)")
tb_cli_test(analytic_key_twice ARGS "analytic|libration|plane=out|plane=in" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic libration: plane: given twice")
tb_cli_test(analytic_altitude_and_radius ARGS "analytic|elastic-dumbbell|altitude=1|radius=7e6" RC 2 STDOUT EMPTY
  STDERR "tetherbench analytic elastic-dumbbell: give altitude or radius, not both")
tb_cli_test(analytic_bead_modes_without_case ARGS "analytic|bead-model-modes" RC 2 STDOUT EMPTY
  STDERR "tetherbench: analytic bead-model-modes: give case=CASE (built-in id or YAML file)${see_help}")
tb_cli_test(analytic_bead_modes_case_twice ARGS "analytic|bead-model-modes|case=libration-in-1km|case=x" RC 2
  STDOUT EMPTY
  STDERR "tetherbench: analytic bead-model-modes: 'case=x' is not case=CASE, beads=N (1..1024) or modes=K (1..4096), each once${see_help}")

# ---- case files: file:line: field: what is wrong, exit 2 ----
tb_cli_test(case_id_dotdot IN_DATA ARGS "run|id-dotdot.yaml" RC 2 STDOUT EMPTY
  STDERR "id-dotdot.yaml:2: id: '../x': use letters, digits, '_', '-' and '.' (not first), at most 127")
tb_cli_test(case_id_newline IN_DATA ARGS "run|id-newline.yaml" RC 2 STDOUT EMPTY
  STDERR "id-newline.yaml:2: id: 'a\\x0ab': use letters, digits, '_', '-' and '.' (not first), at most 127")
tb_cli_test(case_body_cm IN_DATA ARGS "show|body-cm.yaml" RC 2 STDOUT EMPTY
  STDERR "body-cm.yaml:7: bodies[0].name: 'cm' is reserved for the record's own columns")
tb_cli_test(case_two_infinite IN_DATA ARGS "run|two-infinite.yaml" RC 2 STDOUT EMPTY
  STDERR "two-infinite.yaml:8: bodies[1].mass: bodies[0] is infinite already: at most one infinite mass")
tb_cli_test(case_infinite_middle IN_DATA ARGS "run|infinite-middle.yaml" RC 2 STDOUT EMPTY
  STDERR "infinite-middle.yaml:8: bodies[1].mass: only an end body may have infinite mass")
# Refused by the simulator when it builds the system: the message names the
# segment's line in the case file, for every command that builds it.
foreach(a IN ITEMS "run|compressed.yaml" "show|compressed.yaml|--initial-state"
                   "analytic|bead-model-modes|case=compressed.yaml")
  string(REGEX MATCH "^[a-z]+" cmd "${a}")
  tb_cli_test(case_compressed_${cmd} IN_DATA ARGS "${a}" RC 2 STDOUT EMPTY
    STDERR "compressed.yaml:14: tether[1]: equilibrium: at the initial attitude the gravity gradient pushes the line together (a line at rest more than 54.7 deg from the vertical, or rates too low to hold it): segment s2 would be compressed")
endforeach()
tb_cli_test(case_dt_out_long IN_DATA ARGS "run|dt-out-long.yaml" RC 2 STDOUT EMPTY
  STDERR "dt-out-long.yaml:13: run.dt_out: 200 s is longer than the run (t_end 100 s)")
tb_cli_test(case_inside_planet IN_DATA ARGS "run|inside-planet.yaml" RC 2 STDOUT EMPTY
  STDERR "inside-planet.yaml:5: orbit: the tether's lower end would start 3.97512 m below the surface (the CM at 1 m above it, the lower end 4.97512 m below the CM)")
tb_cli_test(case_two_documents IN_DATA ARGS "run|two-documents.yaml" RC 2 STDOUT EMPTY
  STDERR "two-documents.yaml:14: yaml: a second YAML document: a case file holds one")
tb_cli_test(case_directive IN_DATA ARGS "run|directive.yaml" RC 2 STDOUT EMPTY
  STDERR "directive.yaml:1: yaml: directives ('%' lines) are not supported in case files")
tb_cli_test(case_non_utf8 IN_DATA ARGS "run|non-utf8.yaml" RC 2 STDOUT EMPTY
  STDERR "non-utf8.yaml:3: file: byte 0xe9 is not UTF-8 text")
tb_cli_test(case_yaml11_number IN_DATA ARGS "run|yaml11-number.yaml" RC 2 STDOUT EMPTY
  STDERR "yaml11-number.yaml:7: bodies[0].mass: '1e5': write it as 1.0e+5 (YAML 1.1 readers such as PyYAML read '1e5' as text)")
# measure: max-deviation on column: state used to crash check and validate.
foreach(cmd IN ITEMS check validate)
  set(a "${cmd}|state-column.yaml")
  if(cmd STREQUAL "validate")
    set(a "${a}|bad-number.csv")
  endif()
  tb_cli_test(case_state_column_${cmd} IN_DATA ARGS "${a}" RC 2 STDOUT EMPTY
    STDERR "state-column.yaml:18: checks[0].column: max-deviation reads one column of the record (e.g. line.theta), not the state")
  string(REPLACE "state-column" "unknown-column" a "${a}")
  tb_cli_test(case_unknown_column_${cmd} IN_DATA ARGS "${a}" RC 2 STDOUT EMPTY
    STDERR "unknown-column.yaml:17: checks[0].column: 'tether.theta' is not a column of this case's record (line.theta, line.phi, cm.rx.., BODY.x.., SEGMENT.length, SEGMENT.tension)")
endforeach()
tb_cli_test(case_dev_zero ARGS "show|/dev/zero" RC 2 STDOUT EMPTY TIMEOUT 5 ${cli_small_memory}
  STDERR "/dev/zero:1: file: larger than 1048576 bytes (a case file is a page of YAML)")
tb_cli_test(case_directory SETUP "mkdir case.yaml" ARGS "run|case.yaml" RC 2 STDOUT EMPTY TIMEOUT 5
  STDERR "case.yaml:1: file: cannot be read: Is a directory")
tb_cli_test(check_file_pass IN_DATA ARGS "check|valid-dumbbell.yaml" RC 0 STDERR EMPTY
  STDOUT_REGEX "\nunit-dumbbell +omega_libration +pass [^\n]*\nunit-dumbbell: passed \\([0-9.]+ CPU s\\)\n$")

# ---- records for validate: refused (2, no table) or a failed check (1) ----
tb_cli_test(validate_wrong_case ${full_1km} SETUP "${edit} -v op=set-meta -v name=case -v value=libration-in-tss full.csv > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:2: case: the file is for case 'libration-in-tss', not 'libration-in-1km'")
tb_cli_test(validate_no_case ${full_1km} SETUP "${edit} -v op=drop-meta -v name=case full.csv > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:1: case: the metadata line '# case: libration-in-1km' is missing (docs/output-format.md)")
tb_cli_test(validate_short PRE "run|libration-in-1km|--t-end|2000|-o|short.csv" ARGS "validate|libration-in-1km|short.csv"
  RC 2 STDOUT EMPTY
  STDERR "short.csv:113: t: the record ends at 2000 s$<SEMICOLON> the case runs to 54311.7713 s (10 orbits of 5431.177129 s): its last sample must be at or after t_end - dt_out = 54291.7713 s")
tb_cli_test(validate_short_json PRE "run|libration-in-1km|--t-end|2000|-o|short.csv"
  ARGS "validate|libration-in-1km|short.csv|--json" RC 2 STDOUT EMPTY
  STDERR_REGEX "^short\\.csv:113: t: the record ends at 2000 s")
tb_cli_test(validate_late_start ${full_1km} SETUP "${edit} -v op=shift-t -v value=5 full.csv > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:13: t: the record starts at 5 s$<SEMICOLON> the case starts at t = 0")
tb_cli_test(validate_non_uniform ${full_1km} SETUP "${edit} -v op=shift-row-t -v row=100 -v value=3 full.csv > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:112: t: not uniformly sampled near t = 1983 s (the spectral checks need a fixed interval)")
tb_cli_test(validate_dev_zero ARGS "validate|libration-in-1km|/dev/zero" RC 2 STDOUT EMPTY TIMEOUT 5 ${cli_small_memory}
  STDERR "/dev/zero:1: line: contains a NUL byte")
tb_cli_test(validate_directory SETUP "mkdir r.csv" ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY TIMEOUT 5
  STDERR "r.csv:1: read error: Is a directory")
tb_cli_test(validate_million_columns SETUP "${edit} -v op=wide -v name=libration-in-1km -v value=1000000 /dev/null > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY TIMEOUT 10 ${cli_small_memory}
  STDERR "r.csv:3: header: 1000001 columns, more than the limit of 100000")
# A column name with an escape sequence (ESC c resets a terminal): shown
# escaped, never the raw byte. (No '[' here: CMake does not split a list
# inside unbalanced square brackets.)
tb_cli_test(validate_escape_in_column ${full_1km}
  SETUP "${edit} -v op=rename-column -v name=cm.vx -v 'value=cm\\033cx' full.csv | ${edit} -v op=set-field -v 'name=cm\\033cx' -v row=4 -v value=abc > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:16: cm\\x1bcx: not a number: 'abc'")
tb_cli_test(validate_escape_in_case ${full_1km}
  SETUP "${edit} -v op=set-meta -v name=case -v 'value=x\\033c\\007y' full.csv > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:2: case: the file is for case 'x\\x1bc\\x07y', not 'libration-in-1km'")
# Metadata that contradicts the case: the physics of another situation, a
# failed check (1) naming the key, not bad input.
tb_cli_test(validate_metadata_mass ${full_1km}
  SETUP "${edit} -v op=set-meta -v name=body.subsatellite.mass -v value=501 full.csv > r.csv"
  ARGS "validate|libration-in-1km|r.csv" RC 1 STDERR EMPTY
  STDOUT_REGEX "\n +metadata +FAIL +501 +500 [^\n]*\n(.*\n)?  metadata failed: 0.002 against a tolerance of 1e-12\n    tolerance: the file's metadata must describe the case's physical situation \\(docs/output-format\\.md\\)\n    likely cause: line 11: body\\.subsatellite\\.mass is 501 in the file, 500 in the case\nlibration-in-1km on r\\.csv: FAILED\n$")
tb_cli_test(validate_metadata_j2 PRE "run|planar-equatorial-j2j4|-o|full.csv"
  SETUP "${edit} -v op=set-meta -v name=J2 -v value=0.0010826 full.csv > r.csv"
  ARGS "validate|planar-equatorial-j2j4|r.csv|--json" RC 1 STDERR EMPTY
  JSON_EQ "passed=OFF|checks.0.passed=ON|checks.1.name=metadata|checks.1.passed=OFF|checks.1.hint=line 6: J2 is 0.0010826 in the file, 0.00108262668 in the case")
# CM velocity zero with every body 1 km out of plane: the orbital frame is
# undefined, so no plane can be measured; it must not pass.
tb_cli_test(validate_cm_velocity_zero PRE "run|planar-equatorial-j2j4|-o|full.csv"
  SETUP "${edit} -v op=set-column -v 'name=^cm[.]v' -v value=0 full.csv | ${edit} -v op=set-column -v 'name=[.]z$' -v value=1000 > r.csv"
  ARGS "validate|planar-equatorial-j2j4|r.csv" RC 2 STDOUT EMPTY
  STDERR "r.csv:16: cm.vx: the CM's velocity is zero or along its position: the orbital frame is undefined")
# The same bodies out of plane with the true CM velocity: measured, failed.
tb_cli_test(validate_out_of_plane PRE "run|planar-equatorial-j2j4|-o|full.csv"
  SETUP "${edit} -v op=set-column -v 'name=[.]z$' -v value=1000 full.csv > r.csv"
  ARGS "validate|planar-equatorial-j2j4|r.csv" RC 1 STDERR EMPTY
  STDOUT_REGEX "\nplanar-equatorial-j2j4 +max_out_of_plane +FAIL [^\n]*\n  max_out_of_plane failed: [^\n]+\n    tolerance: [^\n]+\n    likely cause: [^\n]+\nplanar-equatorial-j2j4 on r\\.csv: FAILED\n$")

# ---- JUnit XML reports (--junit FILE): written whether the checks pass or
# fail, checked against junit.xsd by xmllint; time attributes are the only
# part that varies between runs ----
find_program(TB_XMLLINT xmllint DOC "xmllint(1) from libxml2-utils: JUnit reports against tests/cli/junit.xsd")
set(junit_xsd ${CMAKE_CURRENT_SOURCE_DIR}/junit.xsd)
if(TB_XMLLINT AND EXISTS "${TB_XMLLINT}")
  # r.xml is valid against the schema, and its tests count is its testcases'
  set(junit_valid POST_CHECK
    "\"${TB_XMLLINT}\" --noout --schema \"${junit_xsd}\" r.xml && test \"$(\"${TB_XMLLINT}\" --xpath 'count(//testcase)' r.xml)\" = \"$(\"${TB_XMLLINT}\" --xpath 'string(/testsuites/@tests)' r.xml)\"")
else()
  message(STATUS "xmllint not found (libxml2-utils, see scripts/install-deps): the JUnit schema checks are skipped")
  set(junit_valid)
endif()
set(junit_head "^<\\?xml version=\"1\\.0\" encoding=\"UTF-8\"\\?>\n")
set(secs "[0-9]+\\.[0-9][0-9][0-9]")
set(junit_quick libration-in-1km|libration-out-1km|libration-coupling) # 0.7 CPU s together
tb_cli_test(junit_suite ARGS "suite|${junit_quick}|--quiet|--junit|r.xml" RC 0 STDERR EMPTY
  STDOUT_REGEX "\nsuite: 3 passed, 0 failed " ${junit_valid} FILE r.xml
  FILE_REGEX "${junit_head}<testsuites name=\"tetherbench suite\" tests=\"5\" failures=\"0\" errors=\"0\" skipped=\"0\" time=\"${secs}\">\n  <testsuite name=\"libration-in-1km\" tests=\"2\" failures=\"0\" errors=\"0\" skipped=\"0\" time=\"${secs}\">\n    <properties>\n      <property name=\"omega_libration\\.measured\" value=\"0\\.0020033333[0-9]*\"/>\n      <property name=\"omega_libration\\.expected\" value=\"0\\.0020033332831[0-9]*\"/>\n      <property name=\"omega_libration\\.error\" value=\"[0-9.e-]+\"/>\n      <property name=\"omega_libration\\.tolerance\" value=\"9\\.9999999999999995e-08\"/>\n      <property name=\"omega_libration\\.result\" value=\"pass\"/>\n.*    </properties>\n    <testcase classname=\"libration-in-1km\" name=\"omega_libration\" time=\"0\\.000\"/>\n    <testcase classname=\"libration-in-1km\" name=\"omega_linearised\" time=\"0\\.000\"/>\n  </testsuite>\n  <testsuite name=\"libration-out-1km\" tests=\"2\" .*<testsuite name=\"libration-coupling\" tests=\"1\" .*\n  </testsuite>\n</testsuites>\n$")
# Deterministic: two runs differ in their time attributes only.
tb_cli_test(junit_suite_deterministic PRE "suite|${junit_quick}|--quiet|--junit|a.xml"
  ARGS "suite|${junit_quick}|--quiet|--junit|b.xml" RC 0 STDERR EMPTY
  POST_CHECK "sed -E 's/ time=\"[0-9.]+\"//g' a.xml > a.txt && sed -E 's/ time=\"[0-9.]+\"//g' b.xml > b.txt && cmp a.txt b.txt && ! grep -q 'time=' a.txt && ! cmp -s a.xml a.txt")
# A failed check (validate_fail's inaccurate record): exit 1, and each
# failure says measured, expected, error, tolerance and its reason, also as
# properties.
tb_cli_test(junit_validate_fail PRE "run|libration-in-1km|--integrator|erk|--rtol|1e-4|-o|loose.csv"
  ARGS "validate|libration-in-1km|loose.csv|--junit|r.xml" RC 1 STDERR EMPTY
  STDOUT_REGEX "\nlibration-in-1km on loose\\.csv: FAILED\n$" ${junit_valid} FILE r.xml
  FILE_REGEX "${junit_head}<testsuites name=\"tetherbench validate\" tests=\"2\" failures=\"2\" errors=\"0\" skipped=\"0\" time=\"${secs}\">\n  <testsuite name=\"libration-in-1km\" tests=\"2\" failures=\"2\" errors=\"0\" skipped=\"0\" time=\"${secs}\">\n    <properties>\n      <property name=\"file\" value=\"loose\\.csv\"/>\n      <property name=\"omega_libration\\.measured\" value=\"0\\.00200333[0-9]*\"/>\n      <property name=\"omega_libration\\.expected\" value=\"0\\.0020033332831[0-9]*\"/>\n      <property name=\"omega_libration\\.error\" value=\"[0-9.]+e-07\"/>\n      <property name=\"omega_libration\\.tolerance\" value=\"9\\.9999999999999995e-08\"/>\n      <property name=\"omega_libration\\.result\" value=\"fail\"/>\n.*\n    <testcase classname=\"libration-in-1km\" name=\"omega_libration\" time=\"0\\.000\">\n      <failure message=\"measured 0\\.00200333[0-9]*, expected 0\\.0020033332831[0-9]*: error [0-9.]+e-07 against a tolerance of 1e-07 \\(tolerance: the solution neglects [^\"\n]+\\)\" type=\"tolerance\">measured  0\\.00200333[0-9]*\nexpected  0\\.0020033332831[0-9]*\nerror     [0-9.]+e-07\ntolerance 9\\.9999999999999995e-08\ntolerance: the solution neglects [^\n]+\nlikely cause: the simulated restoring forces differ from the case&apos$<SEMICOLON>s physics [^\n]+\n</failure>\n    </testcase>\n    <testcase classname=\"libration-in-1km\" name=\"omega_linearised\" time=\"0\\.000\">\n      <failure message=\"[^\"\n]+ against a tolerance of 1e-08 [^\"\n]+\" type=\"tolerance\">")
# A record that cannot be checked: exit 2, the message as the case's <error>.
tb_cli_test(junit_validate_bad_record SETUP "cp \"$DATA/bad-number.csv\" ."
  ARGS "validate|libration-in-1km|bad-number.csv|--junit|r.xml" RC 2 STDOUT EMPTY
  STDERR "bad-number.csv:5: cm.ry: not a number: 'abc'" ${junit_valid} FILE r.xml
  FILE_REGEX "<testsuites name=\"tetherbench validate\" tests=\"1\" failures=\"0\" errors=\"1\" skipped=\"0\" [^\n]*\n.*      <property name=\"file\" value=\"bad-number\\.csv\"/>\n    </properties>\n    <testcase classname=\"libration-in-1km\" name=\"checks\" time=\"0\\.000\">\n      <error message=\"bad-number\\.csv:5: cm\\.ry: not a number: &apos$<SEMICOLON>abc&apos$<SEMICOLON>\" type=\"bad-input\">bad-number\\.csv:5: cm\\.ry: not a number: &apos$<SEMICOLON>abc&apos$<SEMICOLON></error>\n    </testcase>\n")
# Markup and a control character (ESC) in a path: escaped, never raw.
string(ASCII 27 esc)
tb_cli_test(junit_escaped_path SETUP "cp \"$DATA/bad-number.csv\" 'a&b<c>\"d${esc}e.csv'"
  ARGS "validate|libration-in-1km|a&b<c>\"d${esc}e.csv|--junit|r.xml" RC 2 STDOUT EMPTY ${junit_valid} FILE r.xml
  FILE_REGEX "\n      <property name=\"file\" value=\"a&amp$<SEMICOLON>b&lt$<SEMICOLON>c&gt$<SEMICOLON>&quot$<SEMICOLON>d\\\\x1be\\.csv\"/>\n")
# A convergence study: a testcase per frequency check, a failed order
# (3 expected, 1.7 observed) a failure with the fit; the bead-model checks
# (every_n) pass at every N.
tb_cli_test(junit_converge ARGS "converge|modes-longitudinal-fixed|--beads|4,8|--expect-order|3:0.1|--quiet|--junit|r.xml"
  RC 1 STDERR EMPTY STDOUT_REGEX "\nconverge modes-longitudinal-fixed: FAILED\n$" ${junit_valid} FILE r.xml
  FILE_REGEX "${junit_head}<testsuites name=\"tetherbench converge\" tests=\"4\" failures=\"2\" errors=\"0\" skipped=\"0\" time=\"${secs}\">\n  <testsuite name=\"modes-longitudinal-fixed\" [^\n]*>\n    <properties>\n      <property name=\"beads\" value=\"4,8\"/>\n      <property name=\"omega1\\.expected_from\" value=\"longitudinal-modes\\.omega.1.\"/>\n      <property name=\"omega1\\.order\" value=\"1\\.69[0-9]*\"/>\n.*      <property name=\"omega1\\.expected_order\" value=\"3\"/>\n      <property name=\"omega1\\.order_tolerance\" value=\"0\\.10000000000000001\"/>\n      <property name=\"omega1\\.N4\\.measured\" value=\"5\\.01398597[0-9]*\"/>\n.*    <testcase classname=\"modes-longitudinal-fixed\" name=\"omega1\" time=\"0\\.000\">\n      <failure message=\"observed order 1\\.69[0-9], expected 3 within 0\\.1 \\(Richardson: [^\"]+\\)\" type=\"order\">observed order 1\\.69[0-9]* \\(two points\\)\n.*    <testcase classname=\"modes-longitudinal-fixed\" name=\"omega1_bead_model\" time=\"0\\.000\"/>\n")
# The report's path is checked before any work: exit 2 and the OS's reason.
foreach(cmd IN ITEMS "suite|libration-in-1km" "validate|libration-in-1km|none.csv" "converge|modes-longitudinal-fixed|--beads|4,8")
  string(REGEX MATCH "^[a-z]+" c "${cmd}")
  tb_cli_test(junit_unwritable_${c} ARGS "${cmd}|--junit|no-dir/r.xml" RC 2 STDOUT EMPTY
    STDERR "tetherbench: --junit: no-dir/r.xml: cannot create the output file in no-dir: No such file or directory")
endforeach()
tb_cli_test(junit_directory SETUP "mkdir r.xml" ARGS "suite|libration-in-1km|--junit|r.xml" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --junit: r.xml: exists and is a directory, not a regular file: refusing to replace it"
  POST_CHECK "test -d r.xml")
tb_cli_test(junit_unwritable_directory UNPRIVILEGED SETUP "mkdir ro && chmod 555 ro"
  ARGS "suite|libration-in-1km|--junit|ro/r.xml" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --junit: ro/r.xml: cannot create the output file in ro: Permission denied"
  POST_CHECK "test -z \"$(ls -A ro)\"")
tb_cli_test(junit_twice ARGS "validate|libration-in-1km|x.csv|--junit|a.xml|--junit|b.xml" RC 2 STDOUT EMPTY
  STDERR "tetherbench: --junit: given twice" NO_FILE a.xml)
tb_cli_test(junit_in_help ARGS "converge|--help" RC 0 STDERR EMPTY
  STDOUT_REGEX "\n  validate CASE FILE.csv .--json. .--junit FILE.xml.\n.*\n  suite .CASE ....? .--jobs N. .--json. .--quiet. .--junit FILE.xml. .--mpi.\n.*\n +.--json. .--junit FILE.xml. .--mpi.\n +bead-count convergence[^\n]*\n.*\n--junit FILE.xml .suite, validate, converge.: also write the checks as a JUnit\n")
tb_cli_test(junit_missing_value ARGS "suite|--junit" RC 2 STDOUT EMPTY
  STDERR "tetherbench: unknown option or missing value: --junit")
# The schema check can fail: well-formed JUnit documents that break it (a
# testcase outside any testsuite, a failure without its message) are
# rejected by the same xmllint and junit.xsd.
foreach(bad IN ITEMS testcase-outside failure-no-message)
  if(TB_XMLLINT AND EXISTS "${TB_XMLLINT}")
    add_test(NAME cli_junit_schema_rejects_${bad}
      COMMAND sh -c "\"$1\" --noout \"$3\" || exit 1; out=$(\"$1\" --noout --schema \"$2\" \"$3\" 2>&1); rc=$?; echo \"$out\"; test $rc -eq 3 && echo \"$out\" | grep -q 'fails to validate'"
              sh ${TB_XMLLINT} ${junit_xsd} ${cli_data}/junit-${bad}.xml)
  else()
    add_test(NAME cli_junit_schema_rejects_${bad}
      COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: xmllint not found (libxml2-utils, scripts/install-deps): no JUnit schema check")
  endif()
  set_tests_properties(cli_junit_schema_rejects_${bad} PROPERTIES LABELS unit TIMEOUT 20 SKIP_REGULAR_EXPRESSION "SKIPPED: ")
endforeach()

# ---- show ----
tb_cli_test(show ARGS "show|libration-in-1km" RC 0 STDERR EMPTY
  STDOUT_REGEX "^case libration-in-1km \\(testcases/libration-in-1km\\.yaml\\)\n.*\n  mu 398600441800000 m\\^3/s\\^2\n.*\nrun\n  t_end 54311\\.771291472069 s \\(10 orbits of the Kepler period [^\n]*\n  output every 20 s: rows at k dt_out, k = 0 \\.\\. 2715\n")
tb_cli_test(show_json ARGS "show|libration-in-1km|--json" RC 0 STDERR EMPTY
  JSON_EQ "id=libration-in-1km|gravity.mu=398600441800000|gravity.Re=6378137|run.t_end=54311.771291472069|run.dt_out=20|run.orbits=10|bodies.1.mass=500|checks.0.name=omega_libration"
  JSON_LENGTH "bodies=2|tether=1|checks=2")
tb_cli_test(show_options_json ARGS "show|libration-in-1km|--t-end|2000|--json" RC 0 STDERR EMPTY
  JSON_EQ "run.t_end=2000|run.dt_out=20")
tb_cli_test(show_initial_state ARGS "show|libration-in-1km|--initial-state" RC 0 STDERR EMPTY
  STDOUT_REGEX "\ninitial state of the suite's simulator [^\n]*\n  orbit rate of the relative equilibrium n = 0\\.00115687357[0-9]* rad/s\n  body +x \\[m\\] [^\n]*\n  0 +-4\\.97562118[0-9]* [^\n]*\n  1 +995\\.124236[0-9]* [^\n]*\n$")
tb_cli_test(show_initial_state_json ARGS "show|libration-in-1km|--initial-state|--json" RC 0 STDERR EMPTY
  JSON_LENGTH "initial_state=2|initial_state.0=6")
# The data base (docs/cases.md, "The data base"): each entry with its
# derived quantities; a case that refers to it says what it took.
tb_cli_test(database_tss1 ARGS "database|tss1" RC 0 STDERR EMPTY
  STDOUT_REGEX "^system tss1 \\(testcases/database\\.yaml:[0-9]+\\)\n.*\n  tether tether: length 20000 m, diameter 0\\.00254[0-9]* m, EA 60000 N, mass 146 kg, damping 0 N s\n  derived, on orbit tss1-orbit [^\n]*\n    orbit rate n = sqrt\\(mu/R\\^3\\) +0\\.0011568735759804173 rad/s\n    Kepler period [^\n]* 5431\\.1771291472069 s\n.*\n    linear density m_t/L +0\\.0073000000000000001 kg/m\n    material density [^\n]* 1440\\.67342621[0-9]* kg/m\\^3\n.*\n    tension, massless dumbbell 3 n\\^2 L m_r +39\\.950939426[0-9]* N\n.*\n    elastic-dumbbell K = EA/\\(L m_r n\\^2\\) +4505\\.526092[0-9]*\n.*\n    libration, rigid: in plane sqrt\\(3\\) n +0\\.00200376381153[0-9]* rad/s\n    libration, rigid: out of plane 2 n +0\\.00231374715196[0-9]* rad/s\n.*\n    bobbing sqrt\\(EA/\\(L m_r\\)\\) +0\\.07765307463[0-9]* rad/s \\(period 80\\.913541889[0-9]* s\\)\n.*\n    longitudinal-modes omega.1. \\(tether's mass\\) +0\\.0741062504[0-9]* rad/s\n$")
tb_cli_test(database_all ARGS "database" RC 0 STDERR EMPTY
  STDOUT_REGEX "^orbit tss1-orbit \\(testcases/database\\.yaml:[0-9]+\\)\n.*\n  radius 6678137 m \\(altitude 300000 m\\), eccentricity 0, inclination 0\\.49741883681838389 rad \\(28\\.5 deg\\)\n.*\n\nsystem tss1 ")
tb_cli_test(database_json ARGS "database|tss1|--json" RC 0 STDERR EMPTY
  JSON_EQ "systems.0.name=tss1|systems.0.tether.mass=146|systems.0.derived.n=0.0011568735759804173|systems.0.derived.linear_density=0.0073000000000000001"
  JSON_LENGTH "orbits=0|systems=1")
# a chain system: its segments and the rigid chain's tensions
tb_cli_test(database_elevator1 ARGS "database|elevator1" RC 0 STDERR EMPTY
  STDOUT_REGEX "\n  tether: 3 massless segments, lower end first\n    s1 +length 10000 m, diameter 0\\.001 m, EA 54977\\.87143782137[0-9]* N, damping 0 N s\n.*\n    s1 +modulus 7e\\+10 Pa, tension [^\n]* 403\\.072 N, strain 0\\.007332\n    s2 [^\n]* 403\\.19 N, strain 0\\.007334\n    s3 [^\n]* 383\\.992 N, strain 0\\.006984\n$")
tb_cli_test(database_elevator1_json ARGS "database|elevator1|--json" RC 0 STDERR EMPTY
  JSON_EQ "systems.0.name=elevator1|systems.0.tether.2.name=s3|systems.0.tether.2.length=9000|systems.0.bodies.1.mass=240000"
  JSON_LENGTH "systems.0.tether=3|systems.0.derived.segments=3|systems.0.bodies=4")
tb_cli_test(database_unknown ARGS "database|tss2" RC 2 STDOUT EMPTY
  STDERR "tetherbench database: 'tss2' is not in the data base (known: tss1-orbit, elevator-orbit, tss1, elevator1)")
tb_cli_test(database_unknown_in_case IN_DATA ARGS "show|db-unknown-system.yaml" RC 2 STDOUT EMPTY
  STDERR "db-unknown-system.yaml:2: system: 'tss2' is not a system of the data base (known: tss1, elevator1$<SEMICOLON> see 'tetherbench database')")
tb_cli_test(show_from_database ARGS "show|wg1-out-of-plane" RC 0 STDERR EMPTY
  STDOUT_REGEX "\ndata base \\(tetherbench database NAME\\): orbit tss1-orbit \\(gravity and orbit\\), system tss1 \\(bodies and tether\\)[^\n]*\ngravity\n  mu 398600441800000 m\\^3/s\\^2  \\(data base tss1-orbit\\)\n.*\n  orbiter              100000 kg  \\(data base tss1\\)\n.*\n  tether               length 20000 m, EA 60000 N, damping 0 N s  \\(data base tss1: name, length, EA, damping\\)\n")
tb_cli_test(show_from_database_json ARGS "show|wg1-out-of-plane|--json" RC 0 STDERR EMPTY
  JSON_EQ "database.system=tss1|database.orbit=tss1-orbit|database.fields.0=gravity.mu|gravity.J2=0.00108262668"
  JSON_LENGTH "database.fields=12")

# ---- progress: on a terminal only, and not with --quiet ----
# planar-equatorial-j2j4 takes 1.5 CPU s; the line is redrawn every 0.2 s.
if(TB_SCRIPT)
  string(ASCII 27 esc)
  tb_cli_test(progress_on_terminal PTY ARGS "run|planar-equatorial-j2j4|-o|p.csv" RC 0
    STDOUT_REGEX "\r${esc}.Kplanar-equatorial-j2j4: +[0-9.]+%  t = [0-9.]+ of [0-9.]+ s, [0-9]+ steps, [0-9.]+ CPU s, ~[0-9]+ s left.*\r${esc}.Kplanar-equatorial-j2j4: wrote p\\.csv \\([0-9]+ steps"
    FILE p.csv)
  tb_cli_test(progress_quiet PTY ARGS "run|planar-equatorial-j2j4|--quiet|-o|p.csv" RC 0
    STDOUT_REGEX "^planar-equatorial-j2j4: wrote p\\.csv \\([0-9]+ steps, [0-9.]+ CPU s, [0-9.]+ s of it writing, bdf, rtol 1e-10\\)\r?\n$"
    FILE p.csv)
endif()

# ---- --jobs: worker threads for suite and converge ----
set(jobs_bad "is not a number of worker threads: give a whole number from 1 to 4096 \\(default: the [0-9]+ processors online\\)\n$")
tb_cli_test(suite_jobs_zero ARGS "suite|--jobs|0" RC 2 STDOUT EMPTY STDERR_REGEX "^tetherbench: suite: --jobs: '0' ${jobs_bad}")
tb_cli_test(suite_jobs_negative ARGS "suite|--jobs|-2" RC 2 STDOUT EMPTY STDERR_REGEX "^tetherbench: suite: --jobs: '-2' ${jobs_bad}")
tb_cli_test(suite_jobs_not_a_number ARGS "suite|--jobs|two" RC 2 STDOUT EMPTY STDERR_REGEX "^tetherbench: suite: --jobs: 'two' ${jobs_bad}")
tb_cli_test(suite_jobs_fraction ARGS "suite|--jobs|1.5" RC 2 STDOUT EMPTY STDERR_REGEX "^tetherbench: suite: --jobs: '1.5' ${jobs_bad}")
tb_cli_test(suite_jobs_too_many ARGS "suite|--jobs|100000" RC 2 STDOUT EMPTY STDERR_REGEX "^tetherbench: suite: --jobs: '100000' ${jobs_bad}")
tb_cli_test(suite_jobs_twice ARGS "suite|--jobs|1|--jobs|2" RC 2 STDOUT EMPTY STDERR "tetherbench: suite: --jobs: given twice")
tb_cli_test(suite_jobs_missing ARGS "suite|--jobs" RC 2 STDOUT EMPTY STDERR "tetherbench: suite: unexpected argument --jobs${see_help}")
tb_cli_test(converge_jobs_zero ARGS "converge|modes-lateral-free|--beads|4,8|--jobs|0" RC 2 STDOUT EMPTY
  STDERR_REGEX "^tetherbench: converge: --jobs: '0' ${jobs_bad}")
tb_cli_test(converge_jobs_not_a_number ARGS "converge|modes-lateral-free|--beads|4,8|--jobs|x" RC 2 STDOUT EMPTY
  STDERR_REGEX "^tetherbench: converge: --jobs: 'x' ${jobs_bad}")
tb_cli_test(suite_unknown_option ARGS "suite|--bogus" RC 2 STDOUT EMPTY STDERR "tetherbench: suite: unexpected argument --bogus${see_help}")
# suite CASE ...: the cases given, in order; a bad one is said in its place
tb_cli_test(suite_cases IN_DATA ARGS "suite|no-checks.yaml|libration-out-1km|--jobs|2" RC 2
  STDERR "no-checks.yaml:1: checks: the case has no checks"
  STDOUT_REGEX "^case +check +result[^\n]*\nlibration-out-1km +omega_out +pass [^\n]*\n +omega_linearised +pass [^\n]*\n\nsuite: 1 passed, 1 failed \\([0-9.]+ CPU s, [0-9.]+ s wall\\)\n$")
tb_cli_test(suite_cases_json ARGS "suite|libration-out-1km|wg3-massless|--json|--jobs|2" RC 0 STDERR EMPTY
  JSON_EQ "cases.0.case=libration-out-1km|cases.1.case=wg3-massless|passed=ON" JSON_LENGTH "cases=2")

# The same output (timing fields aside) for --jobs 1, 2 and 3 (jobs_identical.py),
# quick cases and a quick study; bad cases for the order of the messages.
set(jobs_cases libration-in-1km no-checks.yaml libration-out-1km bad-syntax.yaml wg3-massless conservation-jacobi)
foreach(form text json)
  set(flag)
  if(form STREQUAL json)
    set(flag --json)
  endif()
  add_test(NAME cli_jobs_identical_suite_${form}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.py $<TARGET_FILE:tetherbench> ${cli_data}
            suite ${jobs_cases} ${flag})
  add_test(NAME cli_jobs_identical_converge_${form}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.py $<TARGET_FILE:tetherbench> ${cli_data}
            converge modes-longitudinal-fixed --beads 2,4,8 ${flag})
  # a study of histories, its levels on several threads
  add_test(NAME cli_jobs_identical_converge_histories_${form}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.py $<TARGET_FILE:tetherbench> ${cli_data}
            converge wg3-massless --rtols 1e-6,1e-7,1e-8,1e-9 ${flag})
  set_tests_properties(cli_jobs_identical_suite_${form} cli_jobs_identical_converge_${form}
    cli_jobs_identical_converge_histories_${form}
    PROPERTIES LABELS unit TIMEOUT 120 PASS_REGULAR_EXPRESSION "\nidentical\n")
endforeach()
if(TB_SCRIPT)
  tb_cli_test(suite_progress_on_terminal PTY ARGS "suite|planar-equatorial-j2j4|libration-in-1km|--jobs|2" RC 0
    STDOUT_REGEX "\r${esc}.Ksuite: [0-9] of 2 done, [0-9] running, 0 failed, [0-9]+ s.*suite: 2 passed, 0 failed")
endif()

# ---- report (docs/reports.md) ----
# Usage and bad input: exit 2 with the file:line: field: message.
tb_cli_test(report_no_output ARGS "report|libration-in-1km" RC 2 STDOUT EMPTY
  STDERR "tetherbench: report: give -o REPORT.html${see_help}")
tb_cli_test(report_bad_option ARGS "report|-o|r.html|--bogus" RC 2 STDOUT EMPTY
  STDERR "tetherbench: report: unexpected argument --bogus${see_help}")
tb_cli_test(report_bad_manifest SETUP "mkdir bad && cp \"$DATA/report/bad-manifest.yaml\" bad/manifest.yaml"
  ARGS "report|libration-in-1km|-o|r.html|--simulator|bad" RC 2 STDOUT EMPTY NO_FILE r.html
  STDERR "tetherbench: report: bad/manifest.yaml:2: languge: unknown key")
tb_cli_test(report_no_manifest SETUP "mkdir empty"
  ARGS "report|libration-in-1km|-o|r.html|--simulator|empty" RC 2 STDOUT EMPTY NO_FILE r.html
  STDERR "tetherbench: report: empty: no manifest.yaml (the simulator's manifest, docs/reports.md)")
tb_cli_test(report_not_a_directory ARGS "report|libration-in-1km|-o|r.html|--simulator|missing" RC 2 STDOUT EMPTY
  STDERR "tetherbench: report: missing: not a directory (a result set is a directory of CASE-ID.csv and manifest.yaml)")
tb_cli_test(report_unknown_case ARGS "report|no-such-case|-o|r.html" RC 2 STDOUT EMPTY NO_FILE r.html
  STDERR "tetherbench: report: no-such-case: no built-in case of that id and no such file (see 'tetherbench list')")
# --results keeps the suite's own records, a result set of CASE-ID.csv.
tb_cli_test(report_results SETUP "mkdir rec" ARGS "report|libration-in-1km|-o|r.html|--results|rec|--no-studies" RC 0
  STDERR EMPTY STDOUT "tetherbench: 1 passed, 0 failed, 0 could not be checked, 0 not run\nwrote r.html, r.json, r.md"
  FILE rec/libration-in-1km.csv FILE_REGEX "^# tetherbench-csv: 1\n# case: libration-in-1km\n")
# The report on three quick cases, the suite's simulator alone and with two
# synthetic third-party result sets (one fails), without gnuplot, twice for
# identical bytes outside the timing section, and rendered by headless
# Chromium (skipped without it): report_test.py says what each asserts.
find_program(TB_CHROMIUM chromium DOC "Chromium: the report test renders the page headless")
foreach(t basic third-party no-gnuplot deterministic sections reuse chromium)
  add_test(NAME cli_report_${t}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py ${t} $<TARGET_FILE:tetherbench>
            ${CMAKE_CURRENT_BINARY_DIR}/work/report_${t} ${cli_data}/report ${cli_data}/csv-edit.awk "${TB_CHROMIUM}")
  set_tests_properties(cli_report_${t} PROPERTIES LABELS unit TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED: ")
endforeach()
# The suite's own manifest (testcases/simulators/tetherbench.yaml) is not
# read as a case: testcases/*.yaml are, a subfolder's files are not.
tb_cli_test(report_manifest_not_a_case ARGS "show|tetherbench" RC 2 STDOUT EMPTY
  STDERR "tetherbench: no built-in case of that id and no such file (see 'tetherbench list')")
# ---- sweep (docs/sweeps.md) ----
tb_cli_test(sweep_bad_spec IN_DATA ARGS "sweep|sweep-bad.yaml" RC 2 STDOUT EMPTY
  STDERR "sweep-bad.yaml:5: parameters.integrator[1]: 'rk4' is not one of bdf, adams, erk, dirk, auto")
tb_cli_test(sweep_no_spec ARGS "sweep" RC 2 STDOUT EMPTY
  STDERR "tetherbench: sweep: give a SPEC.yaml (docs/sweeps.md)${see_help}")
tb_cli_test(sweep_missing_spec ARGS "sweep|nothing.yaml" RC 2 STDOUT EMPTY
  STDERR "nothing.yaml: cannot open: No such file or directory")
tb_cli_test(sweep_unknown_option ARGS "sweep|x.yaml|--bogus" RC 2 STDOUT EMPTY
  STDERR "tetherbench: sweep: unknown option or missing value: --bogus${see_help}")
# Failed runs are said in run order, recorded, and give exit status 1; the sweep goes on.
tb_cli_test(sweep_failed_runs ARGS "sweep|${cli_data}/sweep-failing.yaml|--jobs|2" RC 1
  STDERR "tetherbench: sweep: run 0 (t_end=600) failed: record.columns: 'nope' is not a column of the record\ntetherbench: sweep: run 1 (t_end=700) failed: record.columns: 'nope' is not a column of the record"
  STDOUT_REGEX "^sweep failing: 2 runs, 2 failed: failing.csv, failing.json \\([0-9.]+ CPU s, [0-9.]+ s wall\\)\n$"
  FILE failing.csv FILE_REGEX "# failed: 2\n# run.0.error: record.columns: 'nope' is not a column of the record\n")
# The built-in example sweeps run without a failed run (testcases/sweeps/).
tb_cli_test(sweep_example_mass_ratio ARGS "sweep|${PROJECT_SOURCE_DIR}/testcases/sweeps/mass-ratio.yaml|--jobs|2" RC 0
  STDERR EMPTY STDOUT_REGEX "^sweep mass-ratio: 7 runs, 0 failed: mass-ratio.csv, mass-ratio.json "
  FILE mass-ratio.csv FILE_REGEX "\nindex,bodies.subsatellite.mass,status,omega_libration.measured,[^\n]*\n0,50,ok,[^\n]*\n1,[^\n]*\n2,500,ok,.*\n6,50000,ok,")
tb_cli_test(sweep_example_work_precision ARGS "sweep|${PROJECT_SOURCE_DIR}/testcases/sweeps/work-precision.yaml|--jobs|2" RC 0
  STDERR EMPTY STDOUT_REGEX "^sweep work-precision: 20 runs, 0 failed: work-precision.csv, work-precision.json "
  FILE work-precision.csv FILE_REGEX "\n19,dirk,1e-10,ok,")
# The seed report's parametric study of the RE law (1/alpha = 100, 200, 400 s)
# as one command: every run's controlled rate follows its own law exactly.
tb_cli_test(sweep_example_re_law ARGS "sweep|${PROJECT_SOURCE_DIR}/testcases/sweeps/re-law-study.yaml|--jobs|2" RC 0
  STDERR EMPTY STDOUT_REGEX "^sweep re-law-study: 3 runs, 0 failed: re-law-study.csv, re-law-study.json "
  FILE re-law-study.csv
  FILE_REGEX "\nindex,crawl.alpha_inv,crawl.delay,t_end,status,l0_rate_law.measured,l0_rate_law.rel_error,l0_rate_law.pass,[^\n]*\n0,100,500,10000,ok,0,0,1,[^\n]*\n1,200,500,10000,ok,0,0,1,[^\n]*\n2,400,1000,12000,ok,0,0,1,")
set_tests_properties(cli_sweep_example_mass_ratio cli_sweep_example_work_precision cli_sweep_example_re_law
                     PROPERTIES TIMEOUT 240)
if(TB_SCRIPT)
  tb_cli_test(sweep_progress_on_terminal PTY ARGS "sweep|${PROJECT_SOURCE_DIR}/testcases/sweeps/mass-ratio.yaml|--jobs|2" RC 0
    STDOUT_REGEX "\r${esc}.Ksweep: [0-9] of 7 done, [0-9] running, 0 failed, [0-9]+ s.*sweep mass-ratio: 7 runs, 0 failed")
  set_tests_properties(cli_sweep_progress_on_terminal PROPERTIES TIMEOUT 240)
endif()
# Interrupted (SIGINT) and resumed, on 1 and 2 threads: the same outputs, cpu_seconds aside.
add_test(NAME cli_sweep_resume
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume.py $<TARGET_FILE:tetherbench>
          ${cli_data}/sweep-resume.yaml ${CMAKE_CURRENT_BINARY_DIR}/work/sweep_resume)
set_tests_properties(cli_sweep_resume PROPERTIES LABELS unit TIMEOUT 300 PASS_REGULAR_EXPRESSION "\nidentical\n")
if(TB_MPI)
  # Over 3 MPI processes (rank 0 hands out the runs): the same outputs as --jobs 1, also resumed.
  find_package(MPI REQUIRED COMPONENTS C)
  add_test(NAME cli_sweep_mpi
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi.py $<TARGET_FILE:tetherbench> ${MPIEXEC_EXECUTABLE}
            ${cli_data}/sweep-resume.yaml ${CMAKE_CURRENT_BINARY_DIR}/work/sweep_mpi)
  set_tests_properties(cli_sweep_mpi PROPERTIES LABELS unit TIMEOUT 300 PASS_REGULAR_EXPRESSION "\nidentical\n")
  # suite and converge over 2 and 3 processes: the same output as --jobs 1 (the cases of
  # cli_jobs_identical_*, bad ones included, whose messages travel from the process that read them).
  foreach(form text json)
    set(flag)
    if(form STREQUAL json)
      set(flag --json)
    endif()
    add_test(NAME cli_mpi_identical_suite_${form}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.py --mpiexec ${MPIEXEC_EXECUTABLE}
              $<TARGET_FILE:tetherbench> ${cli_data} suite ${jobs_cases} ${flag})
    add_test(NAME cli_mpi_identical_converge_${form}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.py --mpiexec ${MPIEXEC_EXECUTABLE}
              $<TARGET_FILE:tetherbench> ${cli_data} converge modes-longitudinal-fixed --beads 2,4,8 ${flag})
    add_test(NAME cli_mpi_identical_converge_histories_${form}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.py --mpiexec ${MPIEXEC_EXECUTABLE}
              $<TARGET_FILE:tetherbench> ${cli_data} converge wg3-massless --rtols 1e-6,1e-7,1e-8,1e-9 ${flag})
    set_tests_properties(cli_mpi_identical_suite_${form} cli_mpi_identical_converge_${form}
      cli_mpi_identical_converge_histories_${form}
      PROPERTIES LABELS unit TIMEOUT 300 PASS_REGULAR_EXPRESSION "\nidentical\n")
  endforeach()
  # A process killed mid-sweep: mpirun reports it and exits within 60 s, the journal resumes.
  add_test(NAME cli_mpi_rank_failure
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_rank_failure.py $<TARGET_FILE:tetherbench>
            ${MPIEXEC_EXECUTABLE} ${cli_data}/sweep-resume.yaml ${CMAKE_CURRENT_BINARY_DIR}/work/mpi_rank_failure)
  set_tests_properties(cli_mpi_rank_failure PROPERTIES LABELS unit TIMEOUT 300 PASS_REGULAR_EXPRESSION "\nidentical\n")
  # scripts/cluster/sweep.sbatch as Slurm runs it (srun standing for mpirun -n 3): outputs, then a resume.
  add_test(NAME cli_mpi_sbatch_script
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sbatch_script.py $<TARGET_FILE:tetherbench>
            ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cluster/sweep.sbatch ${cli_data}/sweep-resume.yaml
            ${CMAKE_CURRENT_BINARY_DIR}/work/mpi_sbatch)
  set_tests_properties(cli_mpi_sbatch_script PROPERTIES LABELS unit TIMEOUT 300 PASS_REGULAR_EXPRESSION "\nidentical\n")
else()
  tb_cli_test(sweep_mpi_not_built ARGS "sweep|${cli_data}/sweep-failing.yaml|--mpi" RC 2 STDOUT EMPTY
    STDERR "tetherbench: sweep: --mpi: this tetherbench was built without MPI (configure with -DTB_MPI=ON)")
  tb_cli_test(suite_mpi_not_built ARGS "suite|libration-in-1km|--mpi" RC 2 STDOUT EMPTY
    STDERR "tetherbench: suite: --mpi: this tetherbench was built without MPI (configure with -DTB_MPI=ON)")
  tb_cli_test(converge_mpi_not_built ARGS "converge|modes-longitudinal-fixed|--beads|2,4|--mpi" RC 2 STDOUT EMPTY
    STDERR "tetherbench: converge: --mpi: this tetherbench was built without MPI (configure with -DTB_MPI=ON)")
endif()

# reference --all: bad usage before any run (the runs: reference_all_regenerates in tests/)
tb_cli_test(reference_all_no_dir ARGS "reference|--all|-d|no-such-dir" RC 2 STDOUT EMPTY
  STDERR "tetherbench: reference: -d: no-such-dir: not a directory${see_help}")
tb_cli_test(reference_all_run_option ARGS "reference|--all|--rtol|1e-6" RC 2 STDOUT EMPTY
  STDERR "tetherbench: reference --all: unexpected argument --rtol (the cases' own run sections are used)${see_help}")
