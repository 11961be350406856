# The command line: build/shadowbench. It wires the engines (renderer, reference) and the result
# sinks (reports) into the harness; nothing below depends on it.
add_executable(shadowbench
  main.cpp
  suite_input.cpp
  validate_command.cpp
  reference_command.cpp
  render_command.cpp
  debug_composite.cpp
  devices_command.cpp
  bless_command.cpp
  run_command.cpp
  run_supervisor.cpp
  run_worker.cpp
  worker_process.cpp
  calibrate_command.cpp
  engine_factory.cpp
  run_identity.cpp
  store_command.cpp
  store_options.cpp
  merge_command.cpp
  embree_workload.cpp
  history_command.cpp
  serve_command.cpp
  upload_command.cpp
)
target_include_directories(shadowbench PRIVATE .)
target_link_libraries(shadowbench PRIVATE shadowbench::reference shadowbench::renderer shadowbench::image shadowbench::harness
  shadowbench::reports shadowbench::store shadowbench::service shadowbench::scene shadowbench::vocabulary CLI11::CLI11 PkgConfig::HTTPLIB)
target_compile_definitions(shadowbench PRIVATE SHADOWBENCH_VERSION="${PROJECT_VERSION}")
# The binary sits at the top of the build folder: $BUILD_DIR/shadowbench.
set_target_properties(shadowbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The supervisor's process machinery, with /bin/sh as the worker (no device needed).
add_executable(cli_tests tests/test_worker_process.cpp worker_process.cpp)
target_include_directories(cli_tests PRIVATE .)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(cli_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
