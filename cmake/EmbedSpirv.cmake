# cmake -DINPUT=x.spv -DOUTPUT=x.spv.inc -P EmbedSpirv.cmake
# Writes the SPIR-V words of INPUT as a comma-separated list of uint32_t literals, to be #included inside an
# array initialiser. SPIR-V is a stream of little-endian 32-bit words; the magic number is checked so a
# truncated or foreign file fails the build here instead of at pipeline creation.
if(NOT INPUT OR NOT OUTPUT)
    message(FATAL_ERROR "EmbedSpirv.cmake: pass -DINPUT=<file.spv> -DOUTPUT=<file.inc>")
endif()
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hexLength)
math(EXPR remainder "${hexLength} % 8")
if(hexLength EQUAL 0 OR NOT remainder EQUAL 0)
    message(FATAL_ERROR "EmbedSpirv.cmake: ${INPUT} is not a whole number of 32-bit words (${hexLength} hex digits)")
endif()
string(SUBSTRING "${hex}" 0 8 magic)
if(NOT magic STREQUAL "03022307")
    message(FATAL_ERROR "EmbedSpirv.cmake: ${INPUT} does not start with the SPIR-V magic number")
endif()
# Bytes b0 b1 b2 b3 of each little-endian word become 0xb3b2b1b0u.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
# Eight words a line keeps the file readable in a debugger.
# (CMake regexes have no {n} repetition, hence the spelled-out group.)
set(word "0x........u,")
string(REGEX REPLACE "(${word}${word}${word}${word}${word}${word}${word}${word})" "\\1\n" words "${words}")
file(WRITE "${OUTPUT}.tmp" "${words}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
