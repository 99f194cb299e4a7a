# Writes OUTPUT: a C file holding each reference output in REFERENCES (a
# ;-list of reference/ID/reference.csv) as a string named by its case ID, so
# that the references travel inside the library with the built-in cases.
set(body "/* Generated from the reference folder by cmake/EmbedReferences.cmake. */\n#include \"verify_impl.h\"\n\n")
set(table "")
set(i 0)
foreach(file IN LISTS REFERENCES)
  get_filename_component(dir "${file}" DIRECTORY)
  get_filename_component(id "${dir}" NAME)
  file(READ "${file}" hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND body "static const char reference_${i}[] = {${bytes}0x00};\n")
  string(APPEND table "  {\"${id}\", reference_${i}},\n")
  math(EXPR i "${i} + 1")
endforeach()
if(i EQUAL 0)
  string(APPEND table "  {\"\", \"\"},\n") # C has no empty arrays
endif()
string(APPEND body "\nconst tb_builtin_case tb_builtin_references[] = {\n${table}};\n")
string(APPEND body "const int tb_builtin_reference_count = ${i};\n")
file(WRITE "${OUTPUT}.new" "${body}")
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
