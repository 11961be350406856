# Not in ctest: run by hand, `store_bench` (docs/store.md has the figures). SHADOWBENCH_BENCH_STORE
# names a PostgreSQL database to measure instead of a SQLite file in a temporary folder.
add_executable(store_bench store_bench.cpp)
target_link_libraries(store_bench PRIVATE shadowbench::store benchmark::benchmark)
