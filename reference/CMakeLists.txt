# shadowbench::reference: the Embree ground truth (reference/README.md).
set(SB_REFERENCE_SOURCES
  src/embree_device.cpp
  src/embree_scene.cpp
  src/filters.cpp
  src/primary_rays.cpp
  src/shadow_pass.cpp
  src/packet_sampling.cpp
  src/reference_renderer.cpp
  src/frame_image.cpp
  src/content_hash.cpp
  src/cache_key.cpp
  src/reference_cache.cpp
  src/occlusion_bench.cpp
)
add_library(shadowbench_reference ${SB_REFERENCE_SOURCES})
add_library(shadowbench::reference ALIAS shadowbench_reference)
target_include_directories(shadowbench_reference PUBLIC include PRIVATE src)
target_link_libraries(shadowbench_reference
  PUBLIC shadowbench::scene shadowbench::image
  PRIVATE embree TBB::tbb OpenImageIO::OpenImageIO)

# The same library with only the x86-64 baseline of the packet code (packet_sampling.h:
# SHADOWBENCH_BASELINE_ONLY), for tests: the CPU picks the AVX2 clones wherever it has AVX2, so without
# this the baseline clones, what a CPU without AVX2 runs, would never be tested. Not part of the product
# (so not named shadowbench_*, and not in the module graph).
add_library(reference_baseline STATIC EXCLUDE_FROM_ALL ${SB_REFERENCE_SOURCES})
target_compile_definitions(reference_baseline PUBLIC SHADOWBENCH_BASELINE_ONLY)
target_include_directories(reference_baseline PUBLIC include PRIVATE src)
target_link_libraries(reference_baseline
  PUBLIC shadowbench::scene shadowbench::image
  PRIVATE embree TBB::tbb OpenImageIO::OpenImageIO)

# Lets the sampling's sqrt compile to one instruction instead of a call that may set errno, and the
# packet loops vectorise; results are the same (IEEE sqrt is exact either way), only faster. No fused
# multiply-adds: packet_sampling.cpp repeats shared::sampleLight's float operations one for one, and a
# contraction on either side (with -march=native, say) would break the bit-identity its test checks.
# -fno-trapping-math lets the packet loops' selects be computed branch-free (no result changes: FP
# exceptions are never read here).
set(SHADOWBENCH_PACKET_OPTIONS -fno-math-errno -ffp-contract=off -fno-trapping-math)
set_source_files_properties(src/shadow_pass.cpp src/packet_sampling.cpp PROPERTIES COMPILE_OPTIONS "${SHADOWBENCH_PACKET_OPTIONS}")

add_subdirectory(tests)
add_subdirectory(bench)
