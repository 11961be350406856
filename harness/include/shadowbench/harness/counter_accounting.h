#pragma once
// The renderer's ray counters held to its own buffers. Every counter is an atomic the shaders add to,
// separately from the per-pixel channels they write, so the two are two records of the same work: a
// counter that drifts from the channels (a sample counted twice, a skipped pixel not counted, a ray
// added to the wrong light) is a renderer defect even when the image is right. The identities, per
// frame and light (docs/metrics.md, counter_mismatch):
//   rays_cast.light<i> + samples_below_horizon.light<i> = the sum of the rays channel (samples asked)
//   the skip counters' sum + pixels with rays > 0      = covered pixels
//   rays_cast                                          = the sum of rays_cast.light<i>
//   rays_retraced within [floor(r), ceil(r)] times the phase-1 rays cast, r = debug.retrace
#include "shadowbench/harness/engines.h"
#include "shadowbench/scene/scenario.h"

#include <optional>
#include <string>

namespace sb {

struct CounterMismatch {
  double share = 0.0;  // the largest miscount, as a share of what it counts (samples, pixels or rays)
  std::string what;    // which identity and light gave it, for the report; empty when share is 0
};

// None when the frame carries no ray counters (an engine that keeps none) or no coverage channel.
std::optional<CounterMismatch> counterMismatch(const Scenario& s, const RenderedFrame& frame);

}  // namespace sb
