#pragma once
// Where each light's shadow map looks from, frame by frame: the cameras the shadow-map pass draws depth
// with and reads it back through (shared::ShadowMapView), and per light how its views are laid out and
// filtered (shared::ShadowMapLight). Host-side and pure, so the split scheme and the stabilisation are
// tested without a device (tests/test_shadow_map_views.cpp). docs/shadow-maps.md defines each part.
#include "shadowbench/scene/light.h"
#include "shadowbench/scene/math.h"
#include "shadowbench/scene/scenario.h"
#include "shared/host_device.h"

#include <vector>

namespace sb::passes {

struct ShadowMapFrame {
  std::vector<shared::ShadowMapLight> lights;  // one per light, in the scenario's order
  std::vector<shared::ShadowMapView> views;    // every light's views, light by light
};

// The far end of each of `count` cascades between view depths nearZ and farZ: lambda 0 splits
// uniformly, 1 logarithmically, and between them the blend of the two (the practical split scheme).
std::vector<float> cascadeSplits(float nearZ, float farZ, uint32_t count, float lambda);

// The smallest sphere centred on the view axis that holds the frustum slice between view depths a
// and b, for a camera with these tangents of its half fields of view: its centre's view depth and
// its radius. It depends on the slice alone, not on where the camera points, so a cascade fitted to it
// keeps its size as the camera turns.
struct SliceSphere {
  double centreDepth = 0.0;
  double radius = 0.0;
};
SliceSphere sliceSphere(double a, double b, double tanHalfX, double tanHalfY);

// A spot or rect light's cone half-angle up to which one perspective map covers it; a wider cone (and
// every point light) gets a cube map.
inline constexpr float kMaxPerspectiveHalfAngleDeg = 75.0f;

// The views of frame `frame` for `lights` (the renderer's lights at that frame's time, debug scales
// applied), around the geometry's bounds: casters between a cascade and the light are inside its depth
// range however far they are from the view.
ShadowMapFrame shadowMapViews(const Scenario& s, uint32_t frame, const std::vector<Light>& lights, const Bounds& scene);

}  // namespace sb::passes
