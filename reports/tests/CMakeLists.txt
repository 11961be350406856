add_executable(reports_tests test_reports.cpp test_report_html.cpp test_benchmark_json.cpp test_benchmark_read.cpp)
target_link_libraries(reports_tests PRIVATE shadowbench::reports GTest::gtest_main)
target_include_directories(reports_tests PRIVATE ${SHADOWBENCH_SOURCE_DIR}/tests/support)
target_compile_definitions(reports_tests PRIVATE REPORTS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(reports_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The report schema accepts the golden report and rejects broken ones.
add_test(NAME report_schema COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_schema.py)
set_tests_properties(report_schema PROPERTIES LABELS unit)

# junit.xml against the Jenkins/Ant JUnit schema, with xmllint.
add_executable(report_samples report_samples.cpp)
target_link_libraries(report_samples PRIVATE shadowbench::reports)
add_test(NAME junit_schema COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_junit_schema.sh $<TARGET_FILE:report_samples>)
add_test(NAME benchmark_compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_benchmark_compare.sh $<TARGET_FILE:report_samples>)
set_tests_properties(benchmark_compare PROPERTIES LABELS unit)
set_tests_properties(junit_schema PROPERTIES LABELS unit)

# report.html in headless Chromium, on a real run of small suites (lavapipe): renders without
# errors, every image loads, the flip control flips; the screenshot stays in the build tree.
add_test(NAME browser.report_html
         COMMAND ${SHADOWBENCH_SOURCE_DIR}/tests/validated.sh -- ${CMAKE_CURRENT_SOURCE_DIR}/browser_report_test.sh $<TARGET_FILE:shadowbench> ${SHADOWBENCH_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser.report_html PROPERTIES LABELS "browser;lavapipe" TIMEOUT 600)
