# Unit tests (label "unit") use Criterion, one executable per component,
# each registered with ctest. Benchmark and convergence checks run the CLI.
function(tb_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tb::criterion)
  # --jobs 1: deterministic output; --full-stats prints "Synthesis" per assert.
  add_test(NAME ${name} COMMAND ${name} --jobs 1)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

add_subdirectory(analytic)
add_subdirectory(compare)
add_subdirectory(simulator)
add_subdirectory(cli)

# Each built-in case is a ctest test: simulate, compare, pass/fail (label
# "benchmark"). Issue-specific studies get their own labels.
file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testcases/*.yaml)
foreach(file IN LISTS case_files)
  get_filename_component(id ${file} NAME_WE)
  add_test(NAME check_${id} COMMAND tetherbench check ${id})
  set_tests_properties(check_${id} PROPERTIES LABELS benchmark)
endforeach()
