add_executable(scene_tests
  test_scene_core.cpp
  test_gltf.cpp
  test_procedural.cpp
  test_suite_parser.cpp
  test_schema_keys.cpp
  test_renderer_keys.cpp
  test_sampling.cpp
)
target_link_libraries(scene_tests PRIVATE shadowbench::scene GTest::gtest_main GTest::gmock)
target_compile_definitions(scene_tests PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}"
  SCENE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(scene_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The shared sampling header must stay valid GLSL as well as C++.
find_program(GLSLC glslc REQUIRED)
add_test(NAME shared_header_compiles_as_glsl
  COMMAND ${GLSLC} --target-env=vulkan1.3 -I ${SHADOWBENCH_SOURCE_DIR}/shaders/shared
          ${SHADOWBENCH_SOURCE_DIR}/shaders/shared/compile_check.comp -o ${CMAKE_CURRENT_BINARY_DIR}/compile_check.spv)
set_tests_properties(shared_header_compiles_as_glsl PROPERTIES LABELS unit)
