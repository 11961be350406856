#include "shadowbench/scene/build_scene.h"

#include "shadowbench/scene/animations.h"
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/scene/gltf.h"
#include "shadowbench/scene/lod.h"
#include "shadowbench/scene/texture_io.h"

#include <set>

namespace sb {

namespace {

void applyMaterialOverride(const MaterialOverride& o, const ScenePart& part, Scene& scene, const GeometrySpec& g) {
  int texture = -1;
  if (!o.textureResolved.empty()) {
    try {
      texture = static_cast<int>(scene.addTexture(loadTexture(o.textureResolved, o.texture)));
    } catch (const InputError& e) {
      throw InputError(g.where.file, g.where.path + ".material.texture", e.what());
    }
  }
  std::set<uint32_t> used;
  for (const auto& mesh : part.meshes) used.insert(mesh->material);
  for (uint32_t index : used) {
    Material& m = scene.materials[index];
    if (o.kind) m.kind = *o.kind;
    if (o.alphaCutoff) m.alphaCutoff = *o.alphaCutoff;
    if (o.baseColor) m.baseColorFactor = *o.baseColor;
    if (texture >= 0) m.baseColorTexture = texture;
  }
}

ScenePart buildPart(const GeometrySpec& g, Scene& scene) {
  if (!g.procedural.empty()) return buildProcedural(g.procedural, g.params, scene);
  GltfOptions options;
  if (g.animation.gltf) {
    options.animation = g.animation.gltf->clip;
    options.speed = g.animation.gltf->speed;
    options.loop = g.animation.gltf->loop;
  }
  try {
    return loadGltf(g.gltfResolved, g.gltf, options, scene);
  } catch (const InputError& e) {
    throw InputError(g.where.file, g.where.path + ".gltf", e.what());
  }
}

}  // namespace

Scene buildScene(const Scenario& scenario) {
  Scene scene;
  for (const GeometrySpec& g : scenario.geometry) {
    ScenePart part = buildPart(g, scene);
    part.name = g.procedural.empty() ? g.gltf : g.procedural;
    if (g.lod > 0) {
      for (auto& mesh : part.meshes) mesh = meshAtLod(mesh, g.lod);
    }
    if (g.material) applyMaterialOverride(*g.material, part, scene, g);
    // Deformation first, so rigid motion carries the deformed shape.
    if (g.animation.vertexWave) part.animations.push_back(makeVertexWave(*g.animation.vertexWave));
    if (!g.animation.rigid.empty()) part.animations.push_back(makeRigidAnimation(g.animation.rigid));
    glm::mat4 placement = g.transform.matrix();
    part.worldFromPart.clear();
    if (g.instances.empty()) part.worldFromPart.push_back(placement);
    for (const Transform& copy : g.instances) part.worldFromPart.push_back(placement * copy.matrix());
    scene.parts.push_back(std::move(part));
  }
  return scene;
}

}  // namespace sb
