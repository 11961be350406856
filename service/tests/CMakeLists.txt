# The service over a real store on both backends, through real HTTP on a loopback port (cpp-httplib's
# client), as CI runners and the dashboard reach it.
add_executable(service_tests test_ingest.cpp test_api.cpp service_fixture.cpp)
target_include_directories(service_tests PRIVATE ../src ${SHADOWBENCH_SOURCE_DIR}/reports/tests)
target_link_libraries(service_tests PRIVATE shadowbench::service shadowbench::reports store_test_backends PkgConfig::HTTPLIB Threads::Threads
  GTest::gtest_main)
sb_store_tests(service_tests "service.")
gtest_discover_tests(service_tests TEST_PREFIX "service." TEST_FILTER "ServiceOptions.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The dashboard in headless Chromium over twelve synthetic uploaded runs (no renderer): its
# self-test passes, and fails on an empty store and on a broken step marker or point click.
add_test(NAME browser.dashboard
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_dashboard_test.sh $<TARGET_FILE:shadowbench> ${SHADOWBENCH_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser.dashboard PROPERTIES LABELS "browser;unit" TIMEOUT 300)
