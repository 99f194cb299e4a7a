cmake_minimum_required(VERSION 3.25)
project(tetherbench VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TB_WERROR "Treat compiler warnings as errors" OFF)
option(TB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(TB_WERROR)
  add_compile_options(-Werror)
endif()
if(TB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# POSIX/XSI for mkstemp, fsync and M_PI; the code stays C17 otherwise.
add_compile_definitions(_XOPEN_SOURCE=700)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TbDependencies)

enable_testing()

add_subdirectory(analytic)
add_subdirectory(compare)
add_subdirectory(simulator)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(tests)
