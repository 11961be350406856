# shadowbench::renderer: the Vulkan ray-tracing renderer (the system under test).
# Shaders are compiled with glslc at build time and embedded into the library as byte arrays, so the
# binaries are relocatable (no path to the build folder is baked in).
set(SB_SHADER_DIR ${SHADOWBENCH_SOURCE_DIR}/shaders)
set(SB_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${SB_SPIRV_DIR})

# sb_compile_shader(NAME SOURCE [DEFINES...]): SOURCE -> ${NAME}.spv, appended to SB_SPIRV_FILES.
set(SB_SPIRV_FILES "")
set(SB_SHADER_DEPS
  ${SB_SHADER_DIR}/shared/sampling.h
  ${SB_SHADER_DIR}/shared/host_device.h
  ${SB_SHADER_DIR}/shared/ray_origin.h
  ${SB_SHADER_DIR}/bindings.glsl
  ${SB_SHADER_DIR}/shadow_common.glsl
  ${SB_SHADER_DIR}/layers.glsl
  ${SB_SHADER_DIR}/hit_common.glsl
  ${SB_SHADER_DIR}/material.glsl
  ${SB_SHADER_DIR}/shading_position.glsl)
function(sb_compile_shader name source)
  set(out ${SB_SPIRV_DIR}/${name}.spv)
  set(defines "")
  foreach(d ${ARGN})
    list(APPEND defines -D${d})
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND Vulkan::glslc --target-env=vulkan1.3 -O -I ${SB_SHADER_DIR}/shared -I ${SB_SHADER_DIR}
            ${defines} ${SB_SHADER_DIR}/${source} -o ${out}
    DEPENDS ${SB_SHADER_DIR}/${source} ${SB_SHADER_DEPS}
    COMMENT "glslc ${source} -> ${name}.spv" VERBATIM)
  set(SB_SPIRV_FILES ${SB_SPIRV_FILES} ${out} PARENT_SCOPE)
endfunction()

sb_compile_shader(gbuffer_vert gbuffer.vert)
sb_compile_shader(gbuffer_frag gbuffer.frag)
sb_compile_shader(shadow_rmiss shadow.rmiss)
sb_compile_shader(opaque_rahit opaque.rahit)
sb_compile_shader(alpha_rahit alpha.rahit)
sb_compile_shader(translucent_rahit translucent.rahit)
sb_compile_shader(denoise_comp denoise.comp)
sb_compile_shader(shadow_map_vert shadow_map.vert)
sb_compile_shader(shadow_map_frag shadow_map.frag)
sb_compile_shader(shadow_map_comp shadow_map.comp)
sb_compile_shader(hybrid_comp hybrid.comp)
# One raygen source per phase, compiled once per light type (kLight* in sampling.h); the ray-query
# variant's compute shader the same way.
foreach(phase 1 2)
  foreach(light 0 1 2 3)
    sb_compile_shader(shadow_p${phase}_l${light}_rgen shadow.rgen SB_PHASE=${phase} SB_LIGHT_TYPE=${light}u)
    sb_compile_shader(shadow_query_p${phase}_l${light}_comp shadow_query.comp SB_PHASE=${phase} SB_LIGHT_TYPE=${light}u)
  endforeach()
endforeach()
# renderer_bench's floor: the same phase-1 rays and nothing else (ShadowTracing::Minimal).
foreach(light 0 1 2 3)
  sb_compile_shader(shadow_min_l${light}_rgen shadow.rgen SB_PHASE=1 SB_LIGHT_TYPE=${light}u SB_MINIMAL=1)
endforeach()

set(SB_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_spirv.cpp)
# A list would split the command line at its semicolons; pass it joined with commas.
string(REPLACE ";" "," SB_SPIRV_JOINED "${SB_SPIRV_FILES}")
add_custom_command(OUTPUT ${SB_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SB_EMBEDDED_CPP} "-DINPUTS=${SB_SPIRV_JOINED}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_spirv.cmake
  DEPENDS ${SB_SPIRV_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_spirv.cmake
  COMMENT "Embedding SPIR-V" VERBATIM)

# One folder per pass of the frame graph (src/passes/frame_graph.cpp lists them): a new pass's sources
# join the library without an edit here.
file(GLOB pass_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/passes/*/*.cpp)
add_library(shadowbench_renderer
  src/renderer.cpp
  src/frame_uniforms.cpp
  src/vk/check.cpp
  src/vk/device.cpp
  src/vk/buffers.cpp
  src/vk/morton.cpp
  src/vk/blas.cpp
  src/vk/tlas.cpp
  src/vk/sbt.cpp
  src/vk/pipeline.cpp
  src/vk/descriptors.cpp
  src/vk/timer.cpp
  src/vk/shaders.cpp
  src/passes/frame_graph.cpp
  ${pass_sources}
  ${SB_EMBEDDED_CPP}
)
add_library(shadowbench::renderer ALIAS shadowbench_renderer)
target_include_directories(shadowbench_renderer PUBLIC include PRIVATE src ${SB_SHADER_DIR})
target_link_libraries(shadowbench_renderer PUBLIC shadowbench::scene PRIVATE Vulkan::Vulkan)
# Vulkan structs are initialised as `VkFoo info{VK_STRUCTURE_TYPE_FOO}`: sType set, every other member
# value-initialised to zero, which is what Vulkan wants; -Wextra would flag each one.
target_compile_options(shadowbench_renderer PRIVATE -Wno-missing-field-initializers)

add_subdirectory(tests)
add_subdirectory(bench)
