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
