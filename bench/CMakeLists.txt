# Benchmarks print figures; they are run by hand (see docs/benchmarks.md),
# never as timed tests.
add_executable(bench_orbit bench_orbit.c)
target_link_libraries(bench_orbit PRIVATE tb_cli)
add_executable(bench_beads bench_beads.c)
target_link_libraries(bench_beads PRIVATE tb_cli tb::gslall)
