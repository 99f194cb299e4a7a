# Unit tests of the simulator: the analytic Jacobian against differences, the
# builder, its errors and the relative equilibrium, runs and their output
# (read back with the comparator), the linearised model's modes against the
# analytic library. (Gravity itself is tested with the physics library.)
if(NOT TARGET tb_compare OR NOT TARGET tb_analytic)
  message(WARNING "test_simulator is not built: it needs the compare and analytic components "
                  "(e.g. -DTB_ONLY=\"physics;analytic;compare;simulator\")")
  return()
endif()
tb_unit_test(test_simulator test_jacobian.c test_system.c test_run.c test_linear_modes.c test_fast_ops.c
  test_elevator.c test_damper.c test_environment.c test_feedback.c)
target_link_libraries(test_simulator PRIVATE tb_simulator tb_compare tb_analytic PkgConfig::tb_gsl m)
# test_fast_ops.c compares fast_ops.c with SUNDIALS' own serial vector and sparse matrix.
target_link_libraries(test_simulator PRIVATE SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse)
# tb_simulator_internal.h (the state equations, for the Jacobian tests) is not installed.
target_include_directories(test_simulator PRIVATE ${PROJECT_SOURCE_DIR}/simulator)
