# Unit tests of the runner's JUnit XML reports: the escaping, the document
# written, misuse, and the atomic file (the reports of real checks are
# tested through the command, tests/cli: cli_junit_*).
tb_unit_test(test_runner test_junit.c)
target_link_libraries(test_runner PRIVATE tb_runner)
# Parameter sweeps: the spec, the runs' cases, a small sweep journaled and resumed.
tb_unit_test(test_sweep test_sweep.c)
target_link_libraries(test_sweep PRIVATE tb_runner)
