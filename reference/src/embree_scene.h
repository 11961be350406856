#pragma once
// One frame's geometry as Embree sees it: a BLAS (an Embree scene with one triangle geometry) per
// FrameGeometry mesh, and a top-level scene with one instance per FrameInstance, whose instance ID is
// the FrameInstance's index. Alpha-tested and translucent meshes carry a GeometryData for the filters.
#include "shadowbench/scene/scene.h"

#include <embree3/rtcore.h>

#include <vector>

namespace sb::reference {

// What the filter functions need to decide about a hit on one mesh.
struct GeometryData {
  const Mesh* mesh = nullptr;
  MaterialKind kind = MaterialKind::Opaque;
  float alphaCutoff = 0.5f;
  float alphaFactor = 1.0f;           // material.baseColorFactor.a
  const Texture* texture = nullptr;   // nullptr: alpha is alphaFactor alone

  // alpha = baseColorFactor.a * texture alpha at the hit's UV; a mesh without UVs reads texel (0, 0).
  float alphaAt(uint32_t primitive, float u, float v) const;
  bool passes(uint32_t primitive, float u, float v) const { return alphaAt(primitive, u, v) >= alphaCutoff; }
};

struct WorldTriangle {
  glm::vec3 p0, p1, p2;
};

class EmbreeScene {
 public:
  EmbreeScene(const Scene& scene, FrameGeometry frame);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return mTop; }
  // Whether any ray can pass through a partial layer: elsewhere an unblocked shadow ray has V = 1.
  bool hasTranslucent() const { return mHasTranslucent; }
  WorldTriangle triangle(uint32_t instance, uint32_t primitive) const;
  // The geometric normal of the triangle in world space (normal matrix of the instance), unit length.
  glm::vec3 geometricNormal(uint32_t instance, uint32_t primitive) const;

 private:
  FrameGeometry mFrame;  // keeps the meshes alive for the filters
  std::vector<GeometryData> mGeometry;  // per mesh; its addresses are the geometries' user pointers
  std::vector<RTCScene> mBlas;          // per mesh; null for a mesh with no triangles
  std::vector<glm::mat3> mNormalFromObject;  // per instance
  RTCScene mTop = nullptr;
  bool mHasTranslucent = false;
};

}  // namespace sb::reference
