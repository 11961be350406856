#pragma once
// Embree filter functions: the anyhit logic of docs/definitions.md, "Visibility, defined" for
// alpha-tested and translucent meshes (opaque meshes have no filter, so their hits block at once).
// Every query passes a QueryContext, whose `query` says which rule applies:
// - Primary: translucent hits are ignored; alpha-tested hits count where alpha >= cutoff.
// - Shadow (occluded): alpha-tested hits block where alpha >= cutoff; a translucent hit with
//   alpha >= cutoff is a layer, shared::translucentLayer(v, kTranslucentLayerWeight), and blocks once v
//   reaches 0. Each (instance, geometry, primitive) counts once per ray: Embree may call a filter
//   twice for one primitive (spatial splits), so each ray keeps the layers it has counted. And a ray
//   through an edge or vertex that triangles of one surface share hits each of them at the same
//   distance: hits on one mesh instance within kSameSurface (relative) of a counted layer's distance
//   are that layer again.
// - NearestBlocker (intersect): any blocker, alpha-passing or translucent, is accepted; Embree keeps
//   the nearest.
// Rays find their state through their `id`, which the caller sets to the index into `rays`.
#include "embree_scene.h"

#include <embree3/rtcore.h>

#include <cstdint>

namespace sb::reference {

enum class Query : uint32_t { Primary, Shadow, NearestBlocker };

struct LayerKey {
  uint32_t instance, geometry, primitive;
  float t;
};

inline constexpr float kSameSurface = 1e-5f;

// Three layers of weight 1/3 bring v to 0 and end the ray, so a ray never holds more than three
// distinct layers; one spare keeps the bound obvious.
inline constexpr uint32_t kMaxLayers = 4;

struct ShadowRayState {
  float visibility = 1.0f;
  uint32_t layerCount = 0;
  LayerKey layers[kMaxLayers];
};

struct QueryContext {
  RTCIntersectContext rtc;  // first member: Embree hands the filters a pointer to it
  Query query = Query::Primary;
  ShadowRayState* rays = nullptr;  // Shadow queries: indexed by the ray's id

  explicit QueryContext(Query q, ShadowRayState* r = nullptr) : query(q), rays(r) { rtcInitIntersectContext(&rtc); }
};

// Sets the intersect and occluded filters of a non-opaque mesh's geometry; `data` must outlive it.
void installFilters(RTCGeometry geometry, const GeometryData& data);

}  // namespace sb::reference
