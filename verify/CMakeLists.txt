# The built-in cases travel inside the library, in the order `suite` runs them,
# and so does the data base of standard orbits and systems they may refer to
# (testcases/database.yaml: not a case, so not in the case list).
set(database_file ${PROJECT_SOURCE_DIR}/testcases/database.yaml)
file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testcases/*.yaml)
list(REMOVE_ITEM case_files ${database_file})
# Sorted by id, the file name less ".yaml" (as paths "a-b.yaml" comes before
# "a.yaml"; as ids "a" comes before "a-b").
set(case_ids "")
foreach(f ${case_files})
  get_filename_component(id ${f} NAME_WLE)
  list(APPEND case_ids ${id})
endforeach()
list(SORT case_ids)
set(case_files "")
foreach(id ${case_ids})
  list(APPEND case_files ${PROJECT_SOURCE_DIR}/testcases/${id}.yaml)
endforeach()
set(builtin_c ${CMAKE_CURRENT_BINARY_DIR}/builtin_cases.c)
add_custom_command(
  OUTPUT ${builtin_c}
  COMMAND ${CMAKE_COMMAND} "-DCASES=${case_files}" -DDATABASE=${database_file} -DOUTPUT=${builtin_c}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedCases.cmake
  DEPENDS ${case_files} ${database_file} ${PROJECT_SOURCE_DIR}/cmake/EmbedCases.cmake
  COMMENT "Embedding the built-in cases"
  VERBATIM)

# The reference outputs of the cases with no closed form, by case id.
file(GLOB reference_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reference/*/reference.csv)
list(SORT reference_files)
set(references_c ${CMAKE_CURRENT_BINARY_DIR}/builtin_references.c)
add_custom_command(
  OUTPUT ${references_c}
  COMMAND ${CMAKE_COMMAND} "-DREFERENCES=${reference_files}" -DOUTPUT=${references_c}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedReferences.cmake
  DEPENDS ${reference_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedReferences.cmake
  COMMENT "Embedding the reference outputs"
  VERBATIM)

tb_library(verify
  SOURCES case.c database.c vocabulary.c state.c verification.c study.c status.c ${builtin_c} ${references_c}
  HEADER tb_verify.h
  PUBLIC tb_physics tb_analytic tb_compare
  PRIVATE PkgConfig::tb_fyaml PkgConfig::tb_gsl)
# builtin_cases.c includes the internal header
target_include_directories(tb_verify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
