# The store's tests run against a SQLite file and a throwaway PostgreSQL server alike: one gtest
# executable per layer, its tests listed twice, once per backend (the test name ends in the backend).
# The PostgreSQL half needs the `postgres` fixture, which starts a server under the build folder
# (ci/postgres) and writes its URI to a file the tests read.
set(SB_POSTGRES_DIR ${CMAKE_BINARY_DIR}/postgres)
add_test(NAME store.postgres_start COMMAND ${SHADOWBENCH_SOURCE_DIR}/ci/postgres start ${SB_POSTGRES_DIR})
add_test(NAME store.postgres_stop COMMAND ${SHADOWBENCH_SOURCE_DIR}/ci/postgres stop ${SB_POSTGRES_DIR})
set_tests_properties(store.postgres_start PROPERTIES FIXTURES_SETUP postgres LABELS postgres)
set_tests_properties(store.postgres_stop PROPERTIES FIXTURES_CLEANUP postgres LABELS postgres)

# Lists an executable's tests for both backends: "<prefix>sqlite.*" and "<prefix>postgres.*".
function(sb_store_tests target prefix)
  # DISCOVERY_TIMEOUT is gtest_discover_tests's own keyword: inside PROPERTIES it would end the list.
  gtest_discover_tests(${target} TEST_PREFIX "${prefix}" TEST_FILTER "*sqlite*" DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS unit)
  gtest_discover_tests(${target} TEST_PREFIX "${prefix}" TEST_FILTER "*postgres*" DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS postgres FIXTURES_REQUIRED postgres
               ENVIRONMENT "SHADOWBENCH_TEST_POSTGRES_URI_FILE=${CMAKE_BINARY_DIR}/postgres/uri")
endfunction()

# The tests reach the SQL layer (src/database.h) too, to check what the store wrote.
# The two backends as a library, for the service's tests too (test_backends.h).
add_library(store_test_backends STATIC test_backends.cpp)
target_include_directories(store_test_backends PUBLIC .)
target_link_libraries(store_test_backends PUBLIC GTest::gtest PRIVATE PkgConfig::PQXX)

add_executable(store_tests test_database.cpp test_store.cpp test_store_history.cpp test_findings.cpp)
target_include_directories(store_tests PRIVATE ../src)
target_link_libraries(store_tests PRIVATE shadowbench::store store_test_backends PkgConfig::PQXX PkgConfig::SQLITE3 GTest::gtest_main)
sb_store_tests(store_tests "store.")

# The history analysis is pure computation: no backend, one listing.
add_executable(analysis_tests test_change_points.cpp test_drift.cpp test_series_analysis.cpp)
target_link_libraries(analysis_tests PRIVATE shadowbench::analysis GTest::gtest_main)
gtest_discover_tests(analysis_tests TEST_PREFIX "analysis." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
