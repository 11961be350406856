#pragma once
// Region masks taken from the reference: where a metric is computed. lit: V = 1, umbra: V = 0,
// penumbra: 0 < V < 1 (translucent shadows fall here too), depth_edge: a band along depth
// discontinuities, where a denoiser bleeds; contact: shadowed pixels (V < 1) whose nearest blocker,
// the reference's hitT, is within contactDistance, where a caster meets its receiver and shadow maps
// lose the shadow to their bias; before_blend, blend, after_blend: view depths up to, inside
// and from the far end of the hybrid's band (docs/metrics.md). Only covered pixels (a surface, not
// background) count.
#include "shadowbench/scene/scenario.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace sb {

// A pixel with a surface: coverage is 1 there and 0 over the background.
inline bool covered(float coverage) { return coverage > 0.5f; }
size_t coveredPixels(const std::vector<float>& coverage);

// A region with fewer pixels gives null metrics and inconclusive gates (docs/metrics.md).
constexpr size_t kMinRegionPixels = 64;

struct RegionMask {
  std::vector<uint8_t> inside;  // per pixel, 1 inside
  size_t count = 0;
};

struct RegionOptions {
  float depthEdgeRelative = 0.05f;  // neighbours whose distances from the eye differ by more than this fraction
  int depthEdgeBand = 2;            // pixels on each side of an edge
  float contactDistance = 0.25f;    // metres: a blocker this near makes a contact shadow
  // The projection the depth buffer came from: with farZ > nearZ > 0, depths are Vulkan NDC depths
  // (0..1, as the renderers write them) and are turned back into distances along the view axis before
  // the relative test; NDC depth itself is squeezed near 1 (a 10 m and a 12 m surface differ by 0.02%
  // of it at a 5 cm near plane), so no surface edge would pass the test. 0: depths are distances already.
  float nearZ = 0.0f;
  float farZ = 0.0f;
  // The hybrid's band for this light, metres of view depth: the blend regions' bounds. None: no hybrid,
  // and those regions are empty.
  struct Band {
    float from = 0.0f, to = 0.0f;
  };
  std::optional<Band> blend;
};

bool isBlendRegion(Region r);
// Distances along the view axis from the reference's depths (NDC with the options' planes, else as given).
std::vector<float> viewDepths(const std::vector<float>& ndcOrDistance, const RegionOptions& o);

// `referenceV`, `coverage` and `depth` are the reference's buffers (width * height each). `rendered`,
// the renderer's depth of the same frame where there is one, bounds the blend regions too: a pixel is
// in one only where both depths put it there. `hitT`, the reference's nearest blocker per pixel, makes
// the contact region (empty without it).
RegionMask regionMask(Region region, const std::vector<float>& referenceV, const std::vector<float>& coverage,
                      const std::vector<float>& depth, uint32_t width, uint32_t height, const RegionOptions& o = {},
                      const std::vector<float>* rendered = nullptr, const std::vector<float>* hitT = nullptr);

}  // namespace sb
