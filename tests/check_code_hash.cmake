# The reference code hash a binary reports must be the one the source tree gives now: a stale one
# would let the reference cache answer with references older code made. Recomputes it with
# reference/cmake/code_hash.cmake (the same file list) and compares with `BINARY --version`.
# Inputs: BINARY, SCRIPT, TMP and the code hash script's own (ROOT, LIST, EMBREE, COMPILER).
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${ROOT} -DLIST=${LIST} -DEMBREE=${EMBREE} "-DCOMPILER=${COMPILER}"
                        -DOUT=${TMP} -P ${SCRIPT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "code_hash.cmake failed: ${rc}")
endif()
file(READ ${TMP} generated)
string(REGEX MATCH "return \"([0-9a-f]+)\"" _ "${generated}")
set(expected ${CMAKE_MATCH_1})
execute_process(COMMAND ${BINARY} --version OUTPUT_VARIABLE version RESULT_VARIABLE rc)
string(REGEX MATCH "reference code ([0-9a-f]+)" _ "${version}")
if(NOT rc EQUAL 0 OR NOT CMAKE_MATCH_1 STREQUAL expected OR expected STREQUAL "")
  message(FATAL_ERROR "the binary's reference code hash is '${CMAKE_MATCH_1}', the sources give '${expected}'")
endif()
message(STATUS "reference code ${expected}")
