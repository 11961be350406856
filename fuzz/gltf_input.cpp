#include "inputs.h"

#include "scratch_dir.h"

#include "shadowbench/scene/gltf.h"

namespace sb::fuzz {

namespace {

Scene loadPart(const std::filesystem::path& file, const std::string& name, const GltfOptions& options) {
  Scene scene;
  scene.parts.push_back(sb::loadGltf(file, name, options, scene));
  return scene;
}

}  // namespace

void fuzzGltf(std::string_view bytes) {
  const std::string name = bytes.substr(0, 4) == "glTF" ? "input.glb" : "input.gltf";
  const std::filesystem::path file = writeScratchFile(name, bytes);
  // What the suite parser asks of a glTF file before anything is loaded.
  unsupportedRequiredExtensions(file, name);
  const std::vector<std::string> clips = gltfAnimationNames(file, name);
  GltfOptions options;
  options.loadAllTextures = true;
  loadPart(file, name, options).at(0.0);
  if (clips.empty()) return;
  options.animation = std::to_string(0);  // the first clip; a literal trips a false -Wrestrict in GCC 12 at -O3
  const Scene animated = loadPart(file, name, options);
  // Before the first key, between keys, and far past the end (wrapped, then held).
  for (double t : {-1.0, 0.0, 0.37, 1e4}) animated.at(t);
  options.loop = false;
  loadPart(file, name, options).at(1e4);
}

}  // namespace sb::fuzz
