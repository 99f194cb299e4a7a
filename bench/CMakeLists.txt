# Benchmarks print figures; they are run by hand (see docs/benchmarks.md),
# never as timed tests.
add_executable(bench_orbit bench_orbit.c)
target_link_libraries(bench_orbit PRIVATE tb_runner)
add_executable(bench_beads bench_beads.c)
target_link_libraries(bench_beads PRIVATE tb_runner PkgConfig::tb_gsl m)
add_executable(bench_wg bench_wg.c)
target_link_libraries(bench_wg PRIVATE tb_runner m)
# What each built-in check detects (docs/cases.md); --controls is the ctest
# test negative_controls.
add_executable(check_power check_power.c)
target_link_libraries(check_power PRIVATE tb_runner m)
# Each case as its file specifies (the elevator scenarios by default).
add_executable(bench_cases bench_cases.c)
target_link_libraries(bench_cases PRIVATE tb_runner)
# Each built-in case with every integrator, and how auto's pick compares.
add_executable(bench_integrators bench_integrators.c)
target_link_libraries(bench_integrators PRIVATE tb_runner)
