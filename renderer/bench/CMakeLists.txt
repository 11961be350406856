# renderer_bench: shadow-pass throughput (not in ctest). Run: $BUILD/renderer/bench/renderer_bench
add_executable(renderer_bench bench_shadows.cpp)
# Embree on the same rays goes through the reference's public OcclusionBench (its scene and filters).
target_link_libraries(renderer_bench PRIVATE shadowbench::renderer shadowbench::reference benchmark::benchmark)
target_compile_definitions(renderer_bench PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}")
