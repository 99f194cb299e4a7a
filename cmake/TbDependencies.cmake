# Finds every external library and fails with the Debian package to install.
# Each dependency becomes an imported target tb::<name>.
find_package(PkgConfig)

function(tb_require_library target header lib package)
  find_path(${target}_INCLUDE ${header} PATH_SUFFIXES suitesparse)
  find_library(${target}_LIBRARY ${lib})
  if(NOT ${target}_INCLUDE OR NOT ${target}_LIBRARY)
    message(FATAL_ERROR
      "tetherbench needs ${header} / lib${lib} from the Debian package '${package}'. "
      "Run scripts/install-deps (or: apt-get install ${package}).")
  endif()
  add_library(tb::${target} INTERFACE IMPORTED GLOBAL)
  target_include_directories(tb::${target} INTERFACE ${${target}_INCLUDE})
  target_link_libraries(tb::${target} INTERFACE ${${target}_LIBRARY})
endfunction()

tb_require_library(cvode        cvode/cvode.h             sundials_cvode          libsundials-dev)
tb_require_library(arkode       arkode/arkode_erkstep.h   sundials_arkode         libsundials-dev)
tb_require_library(nvecserial   nvector/nvector_serial.h  sundials_nvecserial     libsundials-dev)
tb_require_library(sunmatsparse sunmatrix/sunmatrix_sparse.h sundials_sunmatrixsparse libsundials-dev)
tb_require_library(sunlsklu     sunlinsol/sunlinsol_klu.h sundials_sunlinsolklu   libsundials-dev)
tb_require_library(klu          klu.h                     klu                     libsuitesparse-dev)
tb_require_library(fftw         fftw3.h                   fftw3                   libfftw3-dev)
tb_require_library(gsl          gsl/gsl_sf_ellint.h       gsl                     libgsl-dev)
tb_require_library(gslcblas     gsl/gsl_cblas.h           gslcblas                libgsl-dev)
tb_require_library(lapacke      lapacke.h                 lapacke                 liblapacke-dev)
tb_require_library(fyaml        libfyaml.h                fyaml                   libfyaml-dev)
tb_require_library(criterion    criterion/criterion.h     criterion               libcriterion-dev)

add_library(tb::sundials INTERFACE IMPORTED GLOBAL)
target_link_libraries(tb::sundials INTERFACE
  tb::cvode tb::arkode tb::sunlsklu tb::sunmatsparse tb::nvecserial tb::klu m)
add_library(tb::gslall INTERFACE IMPORTED GLOBAL)
target_link_libraries(tb::gslall INTERFACE tb::gsl tb::gslcblas m)
