# shadowbench::scene: the scenario model and everything both renderers read.
add_library(shadowbench_scene
  src/math.cpp
  src/scene.cpp
  src/camera.cpp
  src/light.cpp
  # glTF (gltf helper)
  src/gltf_loader.cpp
  src/gltf_animation.cpp
  # procedural scenes, textures, animations, LODs (procedural helper)
  src/procedural.cpp
  src/procedural/alpha_scenes.cpp
  src/procedural/mesh_builder.cpp
  src/procedural/opaque_scenes.cpp
  src/procedural_textures.cpp
  src/animations.cpp
  src/lod.cpp
  # suite files
  src/json_reader.cpp
  src/parse_lights.cpp
  src/parse_geometry.cpp
  src/suite_keys.cpp
  src/settings_in_use.cpp
  src/suite_parser.cpp
  src/scenario_json.cpp
  src/build_scene.cpp
  src/texture_io.cpp
  src/shadow_light.cpp
)
add_library(shadowbench::scene ALIAS shadowbench_scene)
target_include_directories(shadowbench_scene PUBLIC include ${SHADOWBENCH_SOURCE_DIR}/shaders PRIVATE src)
target_link_libraries(shadowbench_scene
  PUBLIC shadowbench::vocabulary glm::glm nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO meshoptimizer::meshoptimizer)

if(NOT SHADOWBENCH_FUZZ)
  add_subdirectory(tests)
endif()
