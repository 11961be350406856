# Proofs: the Vulkan renderer against the Embree reference on small scenes (issue 4), one executable per
# file, each linking both engines directly. They run on lavapipe (or the device chosen) under the
# validation layer, like the renderer's own tests.
function(sb_proof name)
  add_executable(proof_${name} ${name}.cpp)
  target_link_libraries(proof_${name} PRIVATE shadowbench::renderer shadowbench::reference GTest::gtest_main)
  # The shared GLSL/C++ headers (sampling.h, ray_origin.h) are read by the proofs too, and the
  # renderer tests' scenario helpers (renderer/tests/test_scenes.h) serve them.
  target_include_directories(proof_${name} PRIVATE ${SHADOWBENCH_SOURCE_DIR}/shaders ${SHADOWBENCH_SOURCE_DIR}/renderer/tests)
  target_compile_definitions(proof_${name} PRIVATE SHADOWBENCH_SOURCE_DIR="${SHADOWBENCH_SOURCE_DIR}")
  gtest_discover_tests(proof_${name} PROPERTIES LABELS lavapipe
    ENVIRONMENT "SHADOWBENCH_VALIDATION=1;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa_shader_cache"
    DISCOVERY_TIMEOUT 60)
endfunction()

sb_proof(test_convergence)
sb_proof(test_translucent_layers)
sb_proof(test_alpha_test)
sb_proof(test_adaptive_unbiased)
sb_proof(test_matched_hard_shadows)
