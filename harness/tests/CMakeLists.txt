add_executable(harness_tests test_statistics.cpp test_metrics.cpp test_runner.cpp test_baseline_store.cpp test_flip.cpp test_previews.cpp
  test_allocator.cpp test_calibrate.cpp test_frame_loop.cpp test_lag.cpp test_reprojection.cpp test_metric_coverage.cpp test_gate_coverage.cpp test_gates.cpp test_history_gate.cpp
  test_counter_accounting.cpp test_flip_golden.cpp test_hybrid_metrics.cpp)
target_link_libraries(harness_tests PRIVATE shadowbench::harness GTest::gtest_main OpenImageIO::OpenImageIO)
target_include_directories(harness_tests PRIVATE ${SHADOWBENCH_SOURCE_DIR}/tests/support)
gtest_discover_tests(harness_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# Suites parsed by the tests resolve their (procedural) assets inside a folder named `suites`.
target_compile_definitions(harness_tests PRIVATE SCENE_TEST_SUITES="${SHADOWBENCH_SOURCE_DIR}/scene/tests/data/suites"
  SHADOWBENCH_SUITES="${SHADOWBENCH_SOURCE_DIR}/suites" HARNESS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
