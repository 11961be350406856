# shadowbench::harness: the runner, metrics, gates, baselines and store (growing with the harness issue).
add_library(shadowbench_harness
  src/statistics.cpp
  src/regions.cpp
  src/blend_seam.cpp
  src/image_metrics.cpp
  src/temporal_metrics.cpp
  src/lag.cpp
  src/reprojection.cpp
  src/flip.cpp
  src/flip_color.cpp
  src/flip_filters.cpp
  src/measure.cpp
  src/counter_accounting.cpp
  src/gates.cpp
  src/runner.cpp
  src/render_frames.cpp
  src/frame_loop.cpp
  src/allocator.cpp
  src/calibrate.cpp
  src/previews.cpp
  src/baseline_store.cpp
  src/history_gate.cpp
  src/machine_workload.cpp
)
add_library(shadowbench::harness ALIAS shadowbench_harness)
target_include_directories(shadowbench_harness PUBLIC include)
target_link_libraries(shadowbench_harness PUBLIC shadowbench::scene shadowbench::image PRIVATE TBB::tbb)

add_subdirectory(tests)
add_subdirectory(bench)
