# Not in ctest: `ci/bench` runs them (docs/performance.md has the figures).
add_executable(flip_bench flip_bench.cpp)
target_link_libraries(flip_bench PRIVATE shadowbench::harness benchmark::benchmark TBB::tbb)
add_executable(metrics_bench metrics_bench.cpp)
target_link_libraries(metrics_bench PRIVATE shadowbench::harness benchmark::benchmark)
target_compile_definitions(metrics_bench PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}")
