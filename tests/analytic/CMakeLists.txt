tb_unit_test(test_analytic test_libration.c test_dumbbell.c test_modes.c test_crawl.c test_damper.c)
target_link_libraries(test_analytic PRIVATE tb_analytic PkgConfig::tb_gsl)
