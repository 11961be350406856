# shadowbench::store: the results store (docs/store.md), every run kept in SQLite or PostgreSQL; a
# result sink of the runner. src/database.h is the SQL layer both backends share.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)

# shadowbench::analysis: change points and drift in one series of per-run values (docs/history.md),
# pure computation the store runs over its history.
add_library(shadowbench_analysis
  src/change_points.cpp
  src/drift.cpp
  src/series_analysis.cpp
)
add_library(shadowbench::analysis ALIAS shadowbench_analysis)
target_include_directories(shadowbench_analysis PUBLIC include)
target_link_libraries(shadowbench_analysis PUBLIC shadowbench::harness)

add_library(shadowbench_store
  src/database.cpp
  src/sqlite_database.cpp
  src/postgres_database.cpp
  src/migrations.cpp
  src/store.cpp
  src/store_sink.cpp
  src/history_baseline.cpp
  src/series.cpp
  src/findings.cpp
)
add_library(shadowbench::store ALIAS shadowbench_store)
target_include_directories(shadowbench_store PUBLIC include PRIVATE src)
target_link_libraries(shadowbench_store PUBLIC shadowbench::harness shadowbench::analysis PRIVATE PkgConfig::SQLITE3 PkgConfig::PQXX)
target_compile_definitions(shadowbench_store PRIVATE SHADOWBENCH_VERSION="${PROJECT_VERSION}")

add_subdirectory(tests)
add_subdirectory(bench)
