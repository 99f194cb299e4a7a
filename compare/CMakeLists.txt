tb_library(compare SOURCES spectrum.c table.c convergence.c status.c HEADER tb_compare.h
  PRIVATE fftw3_threads PkgConfig::tb_fftw PkgConfig::tb_gsl Threads::Threads)
# tb_stream.h (internal, header-only): opening files without hanging on FIFOs
target_include_directories(tb_compare PRIVATE ${PROJECT_SOURCE_DIR}/physics)
