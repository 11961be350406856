# shadowbench::store: the results store (docs/store.md), every run kept in SQLite or PostgreSQL; a
# result sink of the runner. src/database.h is the SQL layer both backends share.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)

add_library(shadowbench_store
  src/database.cpp
  src/sqlite_database.cpp
  src/postgres_database.cpp
  src/migrations.cpp
  src/store.cpp
  src/store_sink.cpp
  src/history_baseline.cpp
)
add_library(shadowbench::store ALIAS shadowbench_store)
target_include_directories(shadowbench_store PUBLIC include PRIVATE src)
target_link_libraries(shadowbench_store PUBLIC shadowbench::harness PRIVATE PkgConfig::SQLITE3 PkgConfig::PQXX)
target_compile_definitions(shadowbench_store PRIVATE SHADOWBENCH_VERSION="${PROJECT_VERSION}")

add_subdirectory(tests)
add_subdirectory(bench)
