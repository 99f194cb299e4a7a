# Unit tests of the runner's JUnit XML reports: the escaping, the document
# written, misuse, and the atomic file (the reports of real checks are
# tested through the command, tests/cli: cli_junit_*).
# (and its HTML, JSON and Markdown reports: misuse and one small report;
# their contents are tested through the command: cli_report_*)
tb_unit_test(test_runner test_junit.c test_report.c)
target_link_libraries(test_runner PRIVATE tb_runner)
# Parameter sweeps: the spec, the runs' cases, a small sweep journaled and resumed.
tb_unit_test(test_sweep test_sweep.c)
target_link_libraries(test_sweep PRIVATE tb_runner)
# Verdicts and study resolutions as bytes (how results travel between MPI
# processes): restored bit for bit; another case's or a cut message refused.
tb_unit_test(test_saved test_saved.c)
target_link_libraries(test_saved PRIVATE tb_runner)
# tb_runner_fix_integrator: auto resolved once, at the case's own rtol.
tb_unit_test(test_fix_integrator test_fix_integrator.c)
target_link_libraries(test_fix_integrator PRIVATE tb_runner)
# A simulator that ignores the tension-only law (the suite's own, its
# segments pushing: an internal switch of tb_simulator_internal.h) against
# wg3-impulse-slack's slack-intervals check.
tb_unit_test(test_slack test_slack.c)
target_link_libraries(test_slack PRIVATE tb_runner)
target_include_directories(test_slack PRIVATE ${PROJECT_SOURCE_DIR}/simulator)
