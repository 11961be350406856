add_executable(image_tests test_channel_image.cpp test_magma.cpp)
target_link_libraries(image_tests PRIVATE shadowbench::image GTest::gtest_main OpenImageIO::OpenImageIO)
target_include_directories(image_tests PRIVATE ${SHADOWBENCH_SOURCE_DIR}/tests/support)
gtest_discover_tests(image_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
