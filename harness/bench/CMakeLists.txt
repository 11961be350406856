# Not in ctest: run by hand, `flip_bench` (docs/performance.md has the figures).
add_executable(flip_bench flip_bench.cpp)
target_link_libraries(flip_bench PRIVATE shadowbench::harness benchmark::benchmark TBB::tbb)
