add_library(tb_simulator STATIC
  gravity.c
  system.c
  dynamics.c
  run.c
  linear_modes.c)
target_include_directories(tb_simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tb_simulator PRIVATE TB_VERSION="${PROJECT_VERSION}")
target_link_libraries(tb_simulator PRIVATE tb::sundials tb::lapacke tb::gslall PUBLIC m)
