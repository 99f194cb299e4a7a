# Unit tests of the comparator (spectrum, uniform CSV reader, convergence fit).
tb_unit_test(test_compare test_spectrum.c test_table.c test_convergence.c)
target_link_libraries(test_compare PRIVATE tb_compare PkgConfig::tb_gsl)
target_compile_definitions(test_compare PRIVATE TB_COMPARE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Show the achieved errors (cr_log_info) in `ctest -V` output: they are the
# figures quoted in docs/comparator.md and the release notes.
set_tests_properties(test_compare PROPERTIES ENVIRONMENT "CRITERION_VERBOSITY_LEVEL=1")
