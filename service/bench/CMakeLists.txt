# Not in ctest: run by hand, `service_bench` (docs/service.md has the figures).
add_executable(service_bench service_bench.cpp)
target_include_directories(service_bench PRIVATE ${SHADOWBENCH_SOURCE_DIR}/store/bench)
target_link_libraries(service_bench PRIVATE shadowbench::service benchmark::benchmark PkgConfig::HTTPLIB Threads::Threads)
