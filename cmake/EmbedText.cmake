# Writes OUTPUT: a C file holding the file INPUT as the NUL-terminated
# string NAME (e.g. the suite's own simulator manifest,
# testcases/simulators/tetherbench.yaml, inside tetherbench::runner).
file(READ "${INPUT}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE "${OUTPUT}.new" "/* Generated from ${SOURCE_NAME} by cmake/EmbedText.cmake. */\nconst char ${NAME}[] = {${bytes}0x00};\n")
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
