# Every test here also carries the label `reference`, so ci/debug-reference can run them in its small
# Debug tree (where the other modules' tests are not built).
set_property(DIRECTORY PROPERTY LABELS reference)

add_executable(reference_tests
  test_penumbra.cpp
  test_culling_closed_forms.cpp
  test_layers_and_alpha.cpp
  test_determinism.cpp
  test_cache.cpp
  test_matched.cpp
  test_packet_sampling.cpp
  test_primary_rays.cpp
  test_culling_reasons.cpp
)
# The tests reach the private headers too.
target_include_directories(reference_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src ${SHADOWBENCH_SOURCE_DIR}/tests/support)
target_link_libraries(reference_tests PRIVATE shadowbench::reference GTest::gtest_main)
# The second process of the cache's two-runs-at-once tests.
add_executable(reference_cache_worker cache_worker.cpp)
target_link_libraries(reference_cache_worker PRIVATE shadowbench::reference)
add_dependencies(reference_tests reference_cache_worker)
target_compile_definitions(reference_tests PRIVATE SB_CACHE_WORKER="$<TARGET_FILE:reference_cache_worker>")
gtest_discover_tests(reference_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The baseline clones alone (reference_baseline), checked here too, where the CPU would
# otherwise pick the AVX2 ones: the sampler's bits, and the visibility pass against the closed forms,
# where the light cannot reach (test_culling_closed_forms.cpp), the layers and the alpha test.
add_executable(reference_baseline_tests test_packet_sampling.cpp test_penumbra.cpp test_culling_closed_forms.cpp
  test_layers_and_alpha.cpp)
target_include_directories(reference_baseline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(reference_baseline_tests PRIVATE reference_baseline GTest::gtest_main)
gtest_discover_tests(reference_baseline_tests TEST_PREFIX baseline. PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
