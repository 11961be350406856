#pragma once
// Raw Embree occlusion queries on rays the caller gives, with the reference's own scene and anyhit
// filters (alpha test, translucent layers): the least work that answers the same shadow rays, for
// benchmarks that set a renderer's shadow pass beside it (renderer/bench). Embree stays behind this
// header. Single-threaded, so a throughput compares with one core's worth of tracing.
#include "shadowbench/scene/scene.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <memory>
#include <vector>

namespace sb::reference {

struct OcclusionRay {
  glm::vec3 origin;
  glm::vec3 direction;
  float tMax;
};

class OcclusionBench {
 public:
  OcclusionBench(const Scene& scene, const FrameGeometry& frame, std::vector<OcclusionRay> rays);
  ~OcclusionBench();
  OcclusionBench(const OcclusionBench&) = delete;
  OcclusionBench& operator=(const OcclusionBench&) = delete;

  size_t rays() const;
  // rtcOccluded1 on every ray in turn; the number blocked.
  size_t traceOneByOne();
  // rtcOccluded16 on packets of 16 consecutive rays (neighbouring pixels, as coherent as the rays
  // allow). Occluded queries overwrite the packets, so resetPackets() restores them first: call it
  // outside the timed part, then tracePackets16() inside it, then blockedInPackets().
  void resetPackets();
  void tracePackets16();
  size_t blockedInPackets() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> mImpl;
};

}  // namespace sb::reference
