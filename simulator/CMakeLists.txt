tb_library(simulator
  SOURCES model.c dynamics.c equilibrium.c system.c output.c run.c crawl_pass.c fast_ops.c linear_modes.c status.c
  HEADER tb_simulator.h
  PUBLIC tb_physics tb_analytic
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse
          SUNDIALS::sunlinsolklu SUNDIALS::sunnonlinsolfixedpoint PkgConfig::tb_lapacke PkgConfig::tb_gsl)
# 1: append a zero stage to the Verner table (cmake/TbDependencies.cmake)
target_compile_definitions(tb_simulator PRIVATE TB_SUNDIALS_ERK_FSAL_BUG=${TB_SUNDIALS_ERK_FSAL_BUG})
