add_library(tb_analytic STATIC
  libration.c
  dumbbell.c
  modes.c
  status.c)
target_include_directories(tb_analytic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tb_analytic PRIVATE tb::gslall PUBLIC m)
