add_library(tb_compare STATIC
  spectrum.c
  table.c
  convergence.c)
target_include_directories(tb_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tb_compare PRIVATE tb::fftw tb::gslall PUBLIC m)
