# The fuzz tree (SHADOWBENCH_FUZZ=ON, configured by ci/fuzz into build-fuzz/): vocabulary, scene and
# image built with libFuzzer's coverage, AddressSanitizer and UndefinedBehaviorSanitizer, tinygltf
# compiled from Debian's header so that it is instrumented too, and the targets of fuzz/. Included by
# the top-level CMakeLists.txt, which stops after it.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHADOWBENCH_FUZZ needs clang for libFuzzer: -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 (ci/fuzz passes them)")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# -O1 -g: fast enough to fuzz, and readable stacks. -UNDEBUG keeps the asserts of every build type
# (glm's, nlohmann's, tinygltf's): a failed assert is a finding. No recovery: UB stops the run, so
# libFuzzer saves the input.
add_compile_options(-O1 -g -UNDEBUG -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)

# Debian's libtinygltf.so is built without instrumentation: coverage and ASan would stop at its
# border. The same version's header holds the implementation; the macros match gltf_animation.h.
add_library(tinygltf_instrumented STATIC ${CMAKE_CURRENT_LIST_DIR}/tinygltf_implementation.cpp)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/tinygltf_implementation.cpp PROPERTIES COMPILE_OPTIONS -w)
target_link_libraries(tinygltf_instrumented PUBLIC nlohmann_json::nlohmann_json)
add_library(TinyGLTF::TinyGLTF ALIAS tinygltf_instrumented)

add_subdirectory(vocabulary)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(fuzz)
