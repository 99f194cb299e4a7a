# Finds every external library through the configuration its Debian package
# ships (SUNDIALS' CMake package, pkg-config files for the rest) and fails
# with the name of the Debian package to install.
find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "tetherbench needs pkg-config (Debian package 'pkg-config'). Run scripts/install-deps.")
endif()

set(TB_SUNDIALS_COMPONENTS cvode arkode nvecserial sunmatrixsparse sunlinsolklu sunnonlinsolfixedpoint)
find_package(SUNDIALS 6.4 CONFIG QUIET COMPONENTS ${TB_SUNDIALS_COMPONENTS})
if(NOT SUNDIALS_FOUND)
  message(FATAL_ERROR
    "tetherbench needs SUNDIALS >= 6.4 with KLU (CVODE, ARKODE) from the Debian package 'libsundials-dev' "
    "(and 'libsuitesparse-dev'). Run scripts/install-deps (or: apt-get install libsundials-dev libsuitesparse-dev).")
endif()
# ERKStep before 6.7.0 takes any table whose last node is c = 1 for
# first-same-as-last without checking that its last row of A is b (upstream
# sundials issue 311), so the Verner 6(5) pair reuses a wrong derivative each
# step. The simulator then appends a zero stage that breaks the detection.
if(SUNDIALS_VERSION VERSION_LESS 6.7)
  set(TB_SUNDIALS_ERK_FSAL_BUG 1)
else()
  set(TB_SUNDIALS_ERK_FSAL_BUG 0)
endif()
message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: ERK first-same-as-last misdetection workaround "
               "${TB_SUNDIALS_ERK_FSAL_BUG}")

# tb_pkg(<name> <pkg-config module> <Debian package>): imported target PkgConfig::tb_<name>.
macro(tb_pkg name module package)
  pkg_check_modules(tb_${name} QUIET IMPORTED_TARGET ${module})
  if(NOT tb_${name}_FOUND)
    message(FATAL_ERROR
      "tetherbench needs ${module} from the Debian package '${package}'. "
      "Run scripts/install-deps (or: apt-get install ${package}).")
  endif()
endmacro()

tb_pkg(fftw fftw3 libfftw3-dev)
# FFTW's own planner lock (fftw_make_planner_thread_safe, FFTW >= 3.3.5) is
# in libfftw3_threads, which Debian's libfftw3-dev ships without a
# pkg-config file; the runner's pool of worker threads needs pthreads.
find_library(TB_FFTW_THREADS_LIBRARY fftw3_threads HINTS ${tb_fftw_LIBRARY_DIRS})
if(NOT TB_FFTW_THREADS_LIBRARY OR tb_fftw_VERSION VERSION_LESS 3.3.5)
  message(FATAL_ERROR "tetherbench needs libfftw3_threads from FFTW >= 3.3.5 (Debian package 'libfftw3-dev').")
endif()
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
tb_pkg(gsl gsl libgsl-dev)
tb_pkg(lapacke lapacke liblapacke-dev)
tb_pkg(fyaml libfyaml libfyaml-dev)
if(BUILD_TESTING)
  tb_pkg(criterion criterion libcriterion-dev)
endif()
