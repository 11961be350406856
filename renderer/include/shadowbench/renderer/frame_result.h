#pragma once
// What one rendered frame gives back: the named buffers (row-major, row 0 at the top), per-pass times
// and counters. Pixels with no surface have coverage 0 and visibility 0.
#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sb {

struct LightBuffers {
  std::vector<float> visibility;  // mean of the rays, 0..1; with the hybrid, the rays and the maps blended
  std::vector<float> raytraced;   // the rays' own V where the hybrid blends them (else empty)
  std::vector<float> hitT;        // distance to the blocker the anyhit accepted; kNoBlocker (shared/sampling.h) where none
  std::vector<float> rays;        // samples taken (0 where skipped or no surface)
  std::vector<float> denoised;    // the spatial denoiser's V; empty unless renderer.denoiser.enabled
  std::vector<float> shadowmap;   // the shadow maps' V; empty unless renderer.shadow_maps.enabled
};

struct LightCounters {
  uint64_t raysTraced = 0;
  uint64_t skippedFacesAway = 0;    // skipReason 1
  uint64_t skippedOutOfRange = 0;   // skipReason 2
  uint64_t skippedOutsideCone = 0;  // skipReason 3
  uint64_t samplesBelowHorizon = 0; // counted blocked without tracing
  uint64_t raysRetraced = 0;        // debug.retrace's extra traces, not in raysTraced
};

struct FrameCounters {
  std::vector<LightCounters> lights;
  uint64_t raysTraced = 0;
  double blasBuildMs = 0.0;   // GPU timestamps around this frame's BLAS builds and refits (0: none)
  double tlasBuildMs = 0.0;   // GPU timestamps around the TLAS build
  uint64_t blasBuilt = 0;     // BLASes built (or rebuilt) this frame
  uint64_t blasRefit = 0;
  uint64_t blasBytes = 0;     // acceleration structure storage
  uint64_t tlasBytes = 0;
  uint64_t scratchBytes = 0;
  uint64_t triangles = 0;     // instanced triangles in the TLAS
};

struct FrameResult {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t frame = 0;
  std::vector<LightBuffers> lights;
  std::vector<float> depth;      // the shading depth-buffer value (0..1)
  std::vector<glm::vec3> normal; // world geometric normal facing the camera
  std::vector<glm::vec2> motion; // pixels: this frame's position minus last frame's (unjittered)
  std::vector<float> coverage;   // 1 where a surface was rasterised
  std::vector<glm::vec3> position;  // world position the shadow rays start from (before the offset)
  std::map<std::string, double> passMs;  // GPU timestamps per pass
  FrameCounters counters;
};

}  // namespace sb
