#include "shadowbench/harness/regions.h"

#include <algorithm>
#include <cmath>

namespace sb {

namespace {

// Pixels next to a depth discontinuity: a neighbour (4-connected) whose depth differs by more than
// the relative threshold, or a covered pixel next to background.
std::vector<uint8_t> depthEdges(const std::vector<float>& coverage, const std::vector<float>& depth, uint32_t w, uint32_t h,
                                const RegionOptions& o) {
  const float relative = o.depthEdgeRelative;
  std::vector<uint8_t> edge(static_cast<size_t>(w) * h, 0);
  auto idx = [w](uint32_t x, uint32_t y) { return static_cast<size_t>(y) * w + x; };
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      size_t i = idx(x, y);
      const int dx[] = {1, 0}, dy[] = {0, 1};
      for (int k = 0; k < 2; ++k) {
        uint32_t nx = x + static_cast<uint32_t>(dx[k]), ny = y + static_cast<uint32_t>(dy[k]);
        if (nx >= w || ny >= h) continue;
        size_t j = idx(nx, ny);
        bool a = covered(coverage[i]), b = covered(coverage[j]);
        bool jump = a != b || (a && b && std::abs(depth[i] - depth[j]) > relative * std::min(std::abs(depth[i]), std::abs(depth[j])));
        if (jump) edge[i] = edge[j] = 1;
      }
    }
  }
  return edge;
}

std::vector<uint8_t> dilate(const std::vector<uint8_t>& in, uint32_t w, uint32_t h, int radius) {
  std::vector<uint8_t> out(in.size(), 0);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      if (!in[static_cast<size_t>(y) * w + x]) continue;
      for (int oy = -radius; oy <= radius; ++oy) {
        for (int ox = -radius; ox <= radius; ++ox) {
          int nx = static_cast<int>(x) + ox, ny = static_cast<int>(y) + oy;
          if (nx >= 0 && ny >= 0 && nx < static_cast<int>(w) && ny < static_cast<int>(h)) out[static_cast<size_t>(ny) * w + nx] = 1;
        }
      }
    }
  }
  return out;
}

}  // namespace

size_t coveredPixels(const std::vector<float>& coverage) {
  return static_cast<size_t>(std::count_if(coverage.begin(), coverage.end(), covered));
}

std::vector<float> viewDepths(const std::vector<float>& ndcOrDistance, const RegionOptions& o) {
  std::vector<float> depth = ndcOrDistance;
  if (o.farZ > o.nearZ && o.nearZ > 0.0f) {
    // perspectiveRH_ZO's d = f (z - n) / (z (f - n)), solved for z.
    const double n = o.nearZ, f = o.farZ;
    for (float& d : depth) d = static_cast<float>(f * n / std::max(f - d * (f - n), 1e-12));
  }
  return depth;
}

bool isBlendRegion(Region r) { return r == Region::BeforeBlend || r == Region::Blend || r == Region::AfterBlend; }

RegionMask regionMask(Region region, const std::vector<float>& v, const std::vector<float>& coverage,
                      const std::vector<float>& ndcOrDistance, uint32_t w, uint32_t h, const RegionOptions& o,
                      const std::vector<float>* rendered, const std::vector<float>* hitT) {
  RegionMask m;
  m.inside.assign(static_cast<size_t>(w) * h, 0);
  if (isBlendRegion(region) && !o.blend) return m;  // no hybrid, no band: empty, so its metrics are null
  if (region == Region::Contact && (!hitT || hitT->size() != m.inside.size())) return m;
  std::vector<float> depth;
  if (region == Region::DepthEdge || isBlendRegion(region)) depth = viewDepths(ndcOrDistance, o);
  // Where the renderer's surface and the reference's lie on two sides of a band's end (a thin caster
  // one of them sees and the other misses), the pixel is in no blend region: each is nearer than the
  // other's, so neither depth alone says which technique the hybrid gave it.
  std::vector<float> other;
  if (isBlendRegion(region)) other = rendered && rendered->size() == depth.size() ? viewDepths(*rendered, o) : depth;
  std::vector<uint8_t> band;
  if (region == Region::DepthEdge) band = dilate(depthEdges(coverage, depth, w, h, o), w, h, o.depthEdgeBand);
  for (size_t i = 0; i < m.inside.size(); ++i) {
    if (!covered(coverage[i])) continue;
    bool in = false;
    switch (region) {
      case Region::All: in = true; break;
      case Region::Lit: in = v[i] >= 1.0f; break;
      case Region::Umbra: in = v[i] <= 0.0f; break;
      case Region::Penumbra: in = v[i] > 0.0f && v[i] < 1.0f; break;
      case Region::DepthEdge: in = band[i] != 0; break;
      case Region::Contact: in = v[i] < 1.0f && (*hitT)[i] < o.contactDistance; break;
      // As hybrid.comp weighs them: the rays' alone up to the band, the maps' alone from its far end.
      case Region::BeforeBlend: in = std::max(depth[i], other[i]) <= o.blend->from; break;
      case Region::Blend: in = std::min(depth[i], other[i]) > o.blend->from && std::max(depth[i], other[i]) < o.blend->to; break;
      case Region::AfterBlend: in = std::min(depth[i], other[i]) >= o.blend->to; break;
    }
    m.inside[i] = in ? 1 : 0;
    m.count += in ? 1 : 0;
  }
  return m;
}

}  // namespace sb
