# End-to-end tests: the shadowbench binary on the repository's suites and on bad input.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(sb $<TARGET_FILE:shadowbench>)
# Every test that renders runs under the Vulkan validation layer and fails on any of its messages, in
# any process it starts (docs/reliability.md, "Vulkan validation").
set(validated ${CMAKE_CURRENT_SOURCE_DIR}/validated.sh --)

function(e2e name code pattern)
  add_test(NAME e2e.${name} COMMAND ${expect} ${code} ${pattern} -- ${ARGN})
  set_tests_properties(e2e.${name} PROPERTIES LABELS e2e WORKING_DIRECTORY ${SHADOWBENCH_SOURCE_DIR})
endfunction()

e2e(validate_repository_suites 0 "suites/nightly.json: ok, [0-9]+ scenarios"
    ${sb} validate suites/smoke.json suites/nightly.json)
e2e(validate_prints_resolved_settings 0 "\"depth_mode\": \"unjittered\""
    ${sb} validate suites/smoke.json)
e2e(validate_missing_file 2 "error: suites/none.json: no such file" ${sb} validate suites/none.json)
e2e(validate_not_json 2 "error: ${data}/not_json.json: line 1, column [0-9]+: not valid JSON"
    ${sb} validate ${data}/not_json.json)
e2e(validate_reports_every_error 2 "bad_suite.json: 3 errors" ${sb} validate ${data}/bad_suite.json)
e2e(validate_names_field 2 "bad_suite.json: scenarios\\[0\\]\\.lights\\[0\\]\\.type: expected one of"
    ${sb} validate ${data}/bad_suite.json)
e2e(validate_good_and_bad_exits_2 2 "suites/smoke.json: ok" ${sb} validate suites/smoke.json ${data}/bad_suite.json)
# validate loads the assets as run does: a glTF accessor past its buffer view's end is refused here, not in run.
e2e(validate_loads_gltf_accessors 2
    "error: .*accessor_past_view.json: scenarios\\[0\\]\\.geometry\\[0\\]\\.gltf: assets/accessor_past_view.gltf: accessors\\[0\\]: reads past the end of bufferView 0"
    ${sb} validate ${data}/suites/accessor_past_view.json)
e2e(usage_error_exits_2 2 "files is required" ${sb} validate)
e2e(unknown_command_exits_2 2 "A subcommand is required" ${sb} frobnicate)
e2e(version 0 "shadowbench [0-9]+\\.[0-9]+" ${sb} --version)
e2e(run_gates_only_is_not_stored 2 "--gates-only: a run without its controls and seed spread is not kept in a store"
    ${sb} run suites/smoke.json --gates-only --store ${CMAKE_CURRENT_BINARY_DIR}/gates-only.sqlite --out ${CMAKE_CURRENT_BINARY_DIR}/gates-only)
add_test(NAME ci.mutation_operators COMMAND ${Python3_EXECUTABLE} ${SHADOWBENCH_SOURCE_DIR}/ci/mutation/test_operators.py)
set_tests_properties(ci.mutation_operators PROPERTIES LABELS unit)
e2e(mutants_list 0 "[0-9]+  mutants in [0-9]+ files" ${Python3_EXECUTABLE} ci/mutants --list)
e2e(mutants_bad_suite 2 "--suite: suites/none.json: no such file" ${Python3_EXECUTABLE} ci/mutants --suite suites/none.json)
add_test(NAME e2e.reference_code_hash_is_current
         COMMAND ${CMAKE_COMMAND} ${SB_REFERENCE_CODE_ARGS} -DBINARY=${sb} -DSCRIPT=${SHADOWBENCH_SOURCE_DIR}/reference/cmake/code_hash.cmake
                 -DTMP=${CMAKE_CURRENT_BINARY_DIR}/code_hash_check.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/check_code_hash.cmake)
set_tests_properties(e2e.reference_code_hash_is_current PROPERTIES LABELS e2e)
add_test(NAME e2e.bless COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bless_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR}/reports/tests/data/golden_report.json)
set_tests_properties(e2e.bless PROPERTIES LABELS e2e)
add_test(NAME e2e.store_import COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/store_import_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR}/reports/tests/data/golden_report.json)
set_tests_properties(e2e.store_import PROPERTIES LABELS e2e)
add_test(NAME e2e.run_smoke COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/run_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run-e2e)
set_tests_properties(e2e.run_smoke PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 600)
add_test(NAME e2e.isolation COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/isolation_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/isolation)
set_tests_properties(e2e.isolation PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 600)
# No Vulkan driver at all, and a device whose ray tracing is hidden by the renderer's test hook: a
# clear message and exit 3 (docs/exit-codes.md); the Embree reference needs no device.
set(no_driver VK_DRIVER_FILES=${data}/no_such_vulkan_driver.json)
add_test(NAME e2e.run_without_vulkan_driver
         COMMAND ${CMAKE_COMMAND} -E env ${no_driver} ${expect} 3 "error: no Vulkan driver" -- ${sb} run ${data}/suites/faults.json
                 --scenario before --out ${CMAKE_CURRENT_BINARY_DIR}/no-driver)
add_test(NAME e2e.reference_without_vulkan_driver
         COMMAND ${CMAKE_COMMAND} -E env ${no_driver} ${expect} 0 "^before: (rendered|from cache), 1 frame" -- ${sb} reference ${data}/suites/faults.json
                 --scenario before --cache ${CMAKE_CURRENT_BINARY_DIR}/no-driver-cache --out ${CMAKE_CURRENT_BINARY_DIR}/no-driver-reference)
add_test(NAME e2e.run_without_ray_tracing
         COMMAND ${CMAKE_COMMAND} -E env SHADOWBENCH_HIDE_DEVICE_EXTENSIONS=VK_KHR_ray_tracing_pipeline
                 ${CMAKE_CURRENT_SOURCE_DIR}/validated.sh -- ${expect} 3 "^  .+: VK_KHR_ray_tracing_pipeline$" -- ${sb} run ${data}/suites/faults.json
                 --scenario before --out ${CMAKE_CURRENT_BINARY_DIR}/no-ray-tracing)
# The validation check fails a test whose run passed when one of its workers misused Vulkan; the
# same run without the misusing scenario passes it.
add_test(NAME e2e.validation_check_fails_on_a_message
         COMMAND ${expect} 1 "FAIL \\(validated.sh\\): 1 of 1 Vulkan instances had validation messages:" --
                 ${validated} ${sb} run ${data}/suites/invalid_vulkan_use.json --out ${CMAKE_CURRENT_BINARY_DIR}/invalid-vulkan-use
                 --cache ${CMAKE_CURRENT_BINARY_DIR}/invalid-vulkan-use-cache)
add_test(NAME e2e.validation_check_passes_without_one
         COMMAND ${expect} 0 "validated.sh: 1 Vulkan instances, 0 validation messages" --
                 ${validated} ${sb} run ${data}/suites/invalid_vulkan_use.json --scenario healthy --out ${CMAKE_CURRENT_BINARY_DIR}/valid-vulkan-use
                 --cache ${CMAKE_CURRENT_BINARY_DIR}/invalid-vulkan-use-cache)
set_tests_properties(e2e.validation_check_fails_on_a_message e2e.validation_check_passes_without_one PROPERTIES
                     LABELS "e2e;lavapipe" WORKING_DIRECTORY ${SHADOWBENCH_SOURCE_DIR} RESOURCE_LOCK invalid-vulkan-use-cache)
set_tests_properties(e2e.run_without_vulkan_driver e2e.reference_without_vulkan_driver PROPERTIES LABELS e2e WORKING_DIRECTORY ${SHADOWBENCH_SOURCE_DIR})
set_tests_properties(e2e.run_without_ray_tracing PROPERTIES LABELS "e2e;lavapipe" WORKING_DIRECTORY ${SHADOWBENCH_SOURCE_DIR})
add_test(NAME e2e.reference COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reference_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reference-e2e)
set_tests_properties(e2e.reference PROPERTIES LABELS e2e TIMEOUT 300)
# `reference` on a full disk (ulimit -f): the cache and the --out copies (docs/reliability.md).
add_test(NAME e2e.write_faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/write_faults_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/write-faults)
set_tests_properties(e2e.write_faults PROPERTIES LABELS e2e TIMEOUT 300)
add_test(NAME e2e.run_write_faults COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/run_write_faults_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run-write-faults)
set_tests_properties(e2e.run_write_faults PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 600 SKIP_RETURN_CODE 77)
add_test(NAME e2e.device_check COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/device_check_e2e.sh ${CMAKE_BINARY_DIR} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/device-check)
set_tests_properties(e2e.device_check PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 300)
add_test(NAME e2e.store_sqlite COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/store_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/store-sqlite sqlite)
set_tests_properties(e2e.store_sqlite PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 600)
add_test(NAME e2e.store_postgres COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/store_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/store-postgres postgres
         ${CMAKE_BINARY_DIR}/postgres/uri)
set_tests_properties(e2e.store_postgres PROPERTIES LABELS "e2e;lavapipe;postgres" TIMEOUT 600 FIXTURES_REQUIRED postgres)
# Benchmarks as cost series: `store bench` on a real benchmark binary's output and on a step.
foreach(backend sqlite postgres)
  add_test(NAME e2e.store_bench_${backend} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/store_bench_e2e.sh ${sb} $<TARGET_FILE:flip_bench>
           ${SHADOWBENCH_SOURCE_DIR}/reports/tests/data/golden_report.json ${CMAKE_CURRENT_BINARY_DIR}/store-bench-${backend} ${backend}
           ${CMAKE_BINARY_DIR}/postgres/uri)
endforeach()
set_tests_properties(e2e.store_bench_sqlite PROPERTIES LABELS e2e TIMEOUT 300)
set_tests_properties(e2e.store_bench_postgres PROPERTIES LABELS "e2e;postgres" TIMEOUT 300 FIXTURES_REQUIRED postgres)
add_test(NAME e2e.store_history_sqlite COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/store_history_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/store-history-sqlite sqlite)
# The cost proofs time the renderer: alone on the machine, not beside other tests.
set_tests_properties(e2e.store_history_sqlite PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 900 RUN_SERIAL ON)
add_test(NAME e2e.store_history_postgres COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/store_history_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/store-history-postgres postgres ${CMAKE_BINARY_DIR}/postgres/uri)
set_tests_properties(e2e.store_history_postgres PROPERTIES LABELS "e2e;lavapipe;postgres" TIMEOUT 900 FIXTURES_REQUIRED postgres RUN_SERIAL ON)
add_test(NAME e2e.merge COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/merge_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/merge)
# Equal statuses need the smoke suite's cost control to fail in each of the three runs: alone too.
set_tests_properties(e2e.merge PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 600 RUN_SERIAL ON)
add_test(NAME e2e.service COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/service_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/service)
set_tests_properties(e2e.service PROPERTIES LABELS "e2e;lavapipe;browser" TIMEOUT 300)
add_subdirectory(proofs)

# The repository stands alone: no citation of documents outside it, no dead link in its markdown, and
# the module graph in docs/architecture.md is the CMake targets' own.
add_test(NAME docs.standalone COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_standalone.py ${SHADOWBENCH_SOURCE_DIR})
add_test(NAME docs.module_graph COMMAND ${Python3_EXECUTABLE} ${SHADOWBENCH_SOURCE_DIR}/ci/module-graph --check
         --cmake ${CMAKE_COMMAND} --generator ${CMAKE_GENERATOR})
set_tests_properties(docs.standalone docs.module_graph PROPERTIES LABELS unit)
set_tests_properties(docs.module_graph PROPERTIES TIMEOUT 180)
# The examples' sharded pipeline on one machine (ci/examples/local-shards), with its own PostgreSQL server.
add_test(NAME e2e.local_shards COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/local_shards_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/local-shards)
set_tests_properties(e2e.local_shards PROPERTIES LABELS "e2e;lavapipe;postgres" TIMEOUT 600 RUN_SERIAL ON)
add_test(NAME e2e.render COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/render_e2e.sh ${sb} ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render)
set_tests_properties(e2e.render PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 300)
# ci/bench --quick: every benchmark binary still runs and writes its JSON (the renderer's on lavapipe).
add_test(NAME e2e.bench_quick COMMAND ${validated} ${CMAKE_CURRENT_SOURCE_DIR}/bench_e2e.sh ${SHADOWBENCH_SOURCE_DIR} ${CMAKE_BINARY_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/bench)
set_tests_properties(e2e.bench_quick PROPERTIES LABELS "e2e;lavapipe" TIMEOUT 600)
# The CI examples use only commands, subcommands and flags that exist, in the sharded nightly's shape.
add_test(NAME e2e.ci_examples COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_examples.py ${sb} ${SHADOWBENCH_SOURCE_DIR})
set_tests_properties(e2e.ci_examples PROPERTIES LABELS "e2e")
