add_executable(vocabulary_tests
  test_metric_catalogue.cpp
  test_names.cpp
  test_files.cpp
)
target_link_libraries(vocabulary_tests PRIVATE shadowbench::vocabulary GTest::gtest_main)
target_include_directories(vocabulary_tests PRIVATE ${SHADOWBENCH_SOURCE_DIR}/tests/support)
target_compile_definitions(vocabulary_tests PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}")
gtest_discover_tests(vocabulary_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
