# Fuzz targets. A target is one LLVMFuzzerTestOneInput() (libFuzzer's
# interface) plus a seed corpus and a directory of regression inputs (inputs
# that once found a bug, each named for what it caught):
#   tb_fuzz_target(<name> SOURCES <files>... LIBS <targets>...
#                  CORPUS <dir> REGRESSIONS <dir> [DICT <file>])
# always builds <name>_regress (the target with standalone_main.c) and
# registers the ctest test <name>_regressions (label unit), which runs the
# corpus and the regressions under whatever compiler and sanitizers the build
# uses; with TB_FUZZ=ON (clang) it also builds the libFuzzer binary <name>
# and writes <name>.fuzz next to it (corpus, regressions, dictionary) for
# tests/fuzz/run-fuzzers. A target whose LIBS are not configured (TB_ONLY) is
# skipped.
function(tb_fuzz_target name)
  cmake_parse_arguments(F "" "CORPUS;REGRESSIONS;DICT" "SOURCES;LIBS" ${ARGN})
  if(NOT F_SOURCES OR NOT F_CORPUS OR NOT F_REGRESSIONS)
    message(FATAL_ERROR "tb_fuzz_target(${name}): SOURCES, CORPUS and REGRESSIONS are required")
  endif()
  foreach(lib IN LISTS F_LIBS)
    if(NOT TARGET ${lib})
      message(STATUS "Fuzz target ${name} skipped: ${lib} is not configured")
      return()
    endif()
  endforeach()
  foreach(dir IN ITEMS CORPUS REGRESSIONS)
    get_filename_component(F_${dir} "${F_${dir}}" ABSOLUTE)
  endforeach()

  add_executable(${name}_regress standalone_main.c ${F_SOURCES})
  target_link_libraries(${name}_regress PRIVATE ${F_LIBS})
  add_test(NAME ${name}_regressions COMMAND ${name}_regress ${F_CORPUS} ${F_REGRESSIONS})
  set_tests_properties(${name}_regressions PROPERTIES LABELS unit)

  if(TB_FUZZ)
    if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "TB_FUZZ needs clang (libFuzzer); this is ${CMAKE_C_COMPILER_ID}")
    endif()
    add_executable(${name} ${F_SOURCES})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${F_LIBS})
    set(manifest "corpus=${F_CORPUS}\nregressions=${F_REGRESSIONS}\n")
    if(F_DICT)
      get_filename_component(F_DICT "${F_DICT}" ABSOLUTE)
      string(APPEND manifest "dict=${F_DICT}\n")
    endif()
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.fuzz "${manifest}")
  endif()
endfunction()

# The uniform CSV reader (compare/table.c).
tb_fuzz_target(fuzz_csv SOURCES fuzz_csv.c LIBS tb_compare
  CORPUS corpus/csv REGRESSIONS regressions/csv DICT csv.dict)
# Case files (verify/case.c), guarded against libfyaml's own faults by the
# pre-scan (docs/cases.md, "File rules").
tb_fuzz_target(fuzz_case SOURCES fuzz_case.c LIBS tb_verify
  CORPUS corpus/case REGRESSIONS regressions/case)
