#pragma once
// Rendering one scenario's frames and references: what the runner and the calibration share.
#include "shadowbench/harness/engines.h"
#include "shadowbench/harness/measure.h"

#include <chrono>
#include <map>
#include <string>

namespace sb {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The scenario's time limit: checked after every frame, so a hung scenario errors and the run goes on.
struct Deadline {
  Clock::time_point start;
  double limitS;
  void check(const std::string& what) const;
};

struct RenderRequest {
  uint32_t frames = 0;          // timed frames; timed frame k is scenario frame k mod frames
  bool repeatFirst = false;     // render frame 0 once more after the timed frames (determinism)
  uint32_t timingOnly = 0;      // frames rendered after those for their pass timings only
};

// Warm-up frames (frame 0, so pipelines compile and caches fill without changing what is
// measured), the timed frames, then the references of the frames the scenario asks for.
// `seconds` gains the time spent rendering ("render") and in the reference ("reference").
// The timing-only frames a request of `frames` measured frames adds (Scenario::timingFrames),
// scaled with `frames` when a rerun doubles them.
uint32_t timingOnlyFrames(const Scenario& s, uint32_t frames);

Measurements renderScenario(const Scenario& s, const Scene& scene, RendererEngine& renderer, ReferenceEngine& reference,
                            const RenderRequest& request, const Deadline& deadline, std::map<std::string, double>& seconds);

}  // namespace sb
