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
  src/culling.cpp
  src/content_hash.cpp
  src/cache_key.cpp
  src/cache_entry.cpp
  src/reference_cache.cpp
  src/occlusion_bench.cpp
)

# The code the reference's output depends on, hashed at build time into every cache key
# (cmake/code_hash.cmake): its own sources and build options, the scene it loads, the sampling it shares
# with the renderer, the EXR writing and the vocabulary under all of them. Tests, benchmarks and
# READMEs change no output and are left out; so are the renderer's sources, which the reference never
# runs.
file(GLOB_RECURSE SB_REFERENCE_CODE CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/reference/src/* ${PROJECT_SOURCE_DIR}/reference/include/*
  ${PROJECT_SOURCE_DIR}/scene/src/* ${PROJECT_SOURCE_DIR}/scene/include/*
  ${PROJECT_SOURCE_DIR}/shaders/shared/*
  ${PROJECT_SOURCE_DIR}/image/src/* ${PROJECT_SOURCE_DIR}/image/include/*
  ${PROJECT_SOURCE_DIR}/vocabulary/src/* ${PROJECT_SOURCE_DIR}/vocabulary/include/*)
list(APPEND SB_REFERENCE_CODE
  ${PROJECT_SOURCE_DIR}/CMakeLists.txt ${PROJECT_SOURCE_DIR}/reference/CMakeLists.txt
  ${PROJECT_SOURCE_DIR}/scene/CMakeLists.txt ${PROJECT_SOURCE_DIR}/image/CMakeLists.txt
  ${PROJECT_SOURCE_DIR}/vocabulary/CMakeLists.txt)
# The list goes through a file: a ;-list on a command line would be split into arguments.
set(SB_REFERENCE_CODE_LIST ${CMAKE_CURRENT_BINARY_DIR}/reference_code_files.txt)
list(JOIN SB_REFERENCE_CODE "\n" SB_REFERENCE_CODE_TEXT)
file(CONFIGURE OUTPUT ${SB_REFERENCE_CODE_LIST} CONTENT "${SB_REFERENCE_CODE_TEXT}\n" @ONLY)
set(SB_REFERENCE_CODE_ARGS -DROOT=${PROJECT_SOURCE_DIR} -DLIST=${SB_REFERENCE_CODE_LIST} -DEMBREE=${embree_VERSION}
    "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(SB_REFERENCE_CODE_ARGS "${SB_REFERENCE_CODE_ARGS}" PARENT_SCOPE)  # for tests/'s check that it is current
set(SB_REFERENCE_CODE_CPP ${CMAKE_CURRENT_BINARY_DIR}/reference_code_hash.cpp)
add_custom_command(OUTPUT ${SB_REFERENCE_CODE_CPP}
  COMMAND ${CMAKE_COMMAND} ${SB_REFERENCE_CODE_ARGS} -DOUT=${SB_REFERENCE_CODE_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/code_hash.cmake
  DEPENDS ${SB_REFERENCE_CODE} ${SB_REFERENCE_CODE_LIST} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/code_hash.cmake
  COMMENT "Hashing the reference's code for its cache key" VERBATIM)
list(APPEND SB_REFERENCE_SOURCES ${SB_REFERENCE_CODE_CPP})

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
