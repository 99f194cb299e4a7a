# Unit tests of the verification engine (case files, the check vocabulary,
# checks on records); parsing needs no simulator. One source per part:
tb_unit_test(test_verify
  test_case.c
  test_vocabulary.c
  test_database.c
  test_measures.c
  test_study.c
  test_manifest.c
)
target_link_libraries(test_verify PRIVATE tb_verify tb_analytic tb_compare PkgConfig::tb_gsl m)
# The tests may use the engine's internal header (verify_impl.h).
target_include_directories(test_verify PRIVATE ${PROJECT_SOURCE_DIR}/verify)
# The source tree: the shipped cases (testcases/) and the solutions' pages (docs/).
target_compile_definitions(test_verify PRIVATE TB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every shipped case reads as numbers in a YAML 1.1 reader too (PyYAML:
# python3-yaml), not only in libfyaml's YAML 1.2.
file(GLOB tb_case_yaml RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testcases/*.yaml)
list(SORT tb_case_yaml)
add_test(NAME cases_yaml11
         COMMAND /usr/bin/python3 tests/verify/yaml11_numbers.py ${tb_case_yaml}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cases_yaml11 PROPERTIES LABELS unit)
# ... and the checker finds what it is for (its own small cases).
add_test(NAME cases_yaml11_selftest COMMAND /usr/bin/python3 tests/verify/yaml11_numbers.py --self-test
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cases_yaml11_selftest PROPERTIES LABELS unit)

# Every built-in check passes on the suite's own record and fails its
# negative control (the case file's `control:`): bench/check_power --controls
# simulates each case once (about a minute).
add_test(NAME negative_controls COMMAND check_power --controls)
set_tests_properties(negative_controls PROPERTIES LABELS benchmark)
