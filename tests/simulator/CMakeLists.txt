# Unit tests of the simulator: gravity (internal gravity.h), the analytic
# Jacobian against differences, the builder and the relative equilibrium,
# runs and their output.
tb_unit_test(test_simulator test_gravity.c test_jacobian.c test_system.c test_run.c test_linear_modes.c)
target_link_libraries(test_simulator PRIVATE tb_simulator tb_analytic tb_compare tb::gslall m)
# gravity.h is internal to the simulator.
target_include_directories(test_simulator PRIVATE ${PROJECT_SOURCE_DIR}/simulator)
# Show the measured errors (cr_log_info) in `ctest -V` output.
set_tests_properties(test_simulator PROPERTIES ENVIRONMENT "CRITERION_VERBOSITY_LEVEL=1")
