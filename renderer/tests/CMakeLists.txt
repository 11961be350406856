add_executable(renderer_tests
  test_device.cpp
  test_morton.cpp
  test_shadows.cpp
  test_depth_modes.cpp
  test_adaptive.cpp
  test_lights.cpp
  test_animation.cpp
  test_timing.cpp
  test_frame_graph.cpp
  test_far_from_origin.cpp
  test_ray_query.cpp
  test_minimal_raygen.cpp
  test_staging.cpp
  test_denoise.cpp
  test_settings.cpp
  test_shadow_map_views.cpp
  test_shadow_maps.cpp
  test_hybrid.cpp
)
target_link_libraries(renderer_tests PRIVATE shadowbench::renderer GTest::gtest_main)
target_include_directories(renderer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src ${SHADOWBENCH_SOURCE_DIR}/shaders)
target_compile_definitions(renderer_tests PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}"
  SB_TEST_SHADER_CACHE="${CMAKE_BINARY_DIR}/mesa_shader_cache")
# The renderer tests run on lavapipe (or whatever device is chosen) under the validation layer.
gtest_discover_tests(renderer_tests PROPERTIES LABELS lavapipe
  ENVIRONMENT "SHADOWBENCH_VALIDATION=1;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa_shader_cache"
  DISCOVERY_TIMEOUT 60)
