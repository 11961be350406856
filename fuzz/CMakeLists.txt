# Fuzzing (docs/reliability.md): the inputs a fuzz target feeds through the project's readers, in both
# trees. The fuzz tree (SHADOWBENCH_FUZZ) builds the libFuzzer targets and their seeds; the normal tree
# builds the test that replays every input a fuzzer found (tests/data/fuzz/<target>/).
add_library(fuzz_inputs STATIC scratch_dir.cpp suite_input.cpp gltf_input.cpp exr_input.cpp cache_input.cpp)
target_include_directories(fuzz_inputs PUBLIC . PRIVATE ${SHADOWBENCH_SOURCE_DIR}/reference/src)
target_link_libraries(fuzz_inputs PUBLIC shadowbench::scene shadowbench::image)
target_compile_definitions(fuzz_inputs PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}")

set(SB_FUZZ_TARGETS suite gltf exr cache)

if(NOT SHADOWBENCH_FUZZ)
  target_link_libraries(fuzz_inputs PUBLIC shadowbench::reference)
  add_executable(fuzz_inputs_tests test_fuzz_inputs.cpp)
  target_link_libraries(fuzz_inputs_tests PRIVATE fuzz_inputs GTest::gtest_main GTest::gmock)
  target_compile_definitions(fuzz_inputs_tests PRIVATE FUZZ_FOUND="${SHADOWBENCH_SOURCE_DIR}/tests/data/fuzz")
  gtest_discover_tests(fuzz_inputs_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  return()
endif()

# The cache reader alone, without the rest of the reference (Embree): the two files it is made of.
target_sources(fuzz_inputs PRIVATE ${SHADOWBENCH_SOURCE_DIR}/reference/src/cache_entry.cpp
               ${SHADOWBENCH_SOURCE_DIR}/reference/src/content_hash.cpp)
target_include_directories(fuzz_inputs PRIVATE ${SHADOWBENCH_SOURCE_DIR}/reference/include)
target_link_libraries(fuzz_inputs PRIVATE OpenImageIO::OpenImageIO)

set(SB_FUZZ_FUNCTION_suite fuzzSuite)
set(SB_FUZZ_FUNCTION_gltf fuzzGltf)
set(SB_FUZZ_FUNCTION_exr fuzzExr)
set(SB_FUZZ_FUNCTION_cache fuzzCache)
foreach(target ${SB_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_target.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE SB_FUZZ_INPUT=${SB_FUZZ_FUNCTION_${target}})
  target_link_libraries(fuzz_${target} PRIVATE fuzz_inputs)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Seeds, regenerated on every build into seeds/<target>/ (ci/fuzz passes them after the working
# corpus, corpus/<target>/, which keeps what the fuzzer found between runs).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE shadowbench::image OpenEXR::OpenEXR)
add_custom_target(fuzz_seeds ALL
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/collect_seeds.py ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_BINARY_DIR}/seeds
  COMMAND fuzz_make_seeds ${CMAKE_BINARY_DIR}/seeds
  COMMENT "Collecting the fuzz targets' seeds into ${CMAKE_BINARY_DIR}/seeds" VERBATIM)
