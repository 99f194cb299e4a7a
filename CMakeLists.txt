cmake_minimum_required(VERSION 3.25)
project(tetherbench VERSION 0.3.0 LANGUAGES C
        DESCRIPTION "Analytic benchmark solutions and checks for space-tether dynamics simulators")

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# Release (-O3) by default: gcc vectorises the vector operations and the
# state equations there, 16 % fewer instructions than RelWithDebInfo's -O2
# on the 10-bead chain of bench/work_precision.py, the records identical to
# the bit (no -ffast-math, no FMA contraction on the baseline x86-64).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the tetherbench libraries as shared libraries" ON)
option(TB_WERROR "Treat compiler warnings as errors" OFF)
option(TB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# BUILD_TESTING (from CTest, default ON): the unit tests need Criterion; a
# consumer that only wants the libraries and the command sets it OFF.
include(CTest)

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(TB_WERROR)
  add_compile_options(-Werror)
endif()
if(TB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
option(TB_TSAN "Build with ThreadSanitizer (the worker threads of --jobs; not with TB_SANITIZE or TB_FUZZ)" OFF)
if(TB_TSAN)
  if(TB_SANITIZE OR TB_FUZZ)
    message(FATAL_ERROR "TB_TSAN cannot be combined with TB_SANITIZE or TB_FUZZ (ThreadSanitizer excludes AddressSanitizer)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
option(TB_MPI "Build tetherbench sweep --mpi: runs spread over the processes of an MPI job (OpenMPI: libopenmpi-dev)" OFF)
option(TB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies ASan+UBSan)" OFF)
if(TB_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# POSIX/XSI for mkstemp, fsync, O_TMPFILE's linkat and M_PI; C17 otherwise.
add_compile_definitions(_XOPEN_SOURCE=700)

include(GNUInstallDirs)
# Installed programs find the installed libraries.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TbDependencies)
include(TbLibrary)

# The version header every library shares (tb_version.h, tb_version()).
configure_file(cmake/tb_version.h.in ${PROJECT_BINARY_DIR}/include/tb_version.h @ONLY)

# Development aid: -DTB_ONLY="physics;compare" configures just those
# components (and their tests), e.g. while another component is rewritten.
set(TB_ONLY "" CACHE STRING "Build only these components (a ;-list; empty: everything)")
set(TB_ALL_COMPONENTS physics analytic compare simulator verify runner)
foreach(component IN LISTS TB_ALL_COMPONENTS)
  if(NOT TB_ONLY OR component IN_LIST TB_ONLY)
    add_subdirectory(${component})
  endif()
endforeach()
if(NOT TB_ONLY)
  add_subdirectory(cli)
  add_subdirectory(bench)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
include(TbPackage)
