#pragma once
// What the runner drives: a renderer under test and a reference, behind small interfaces so the
// runner is tested with fakes and the real engines (Vulkan, Embree) plug in with thin adapters.
//
// Buffers use the channel names both real engines write (docs/metrics.md, "Buffers"): per light i
// `V.<i>` and `hitT.<i>`, then `coverage` (1 where a surface was seen), `depth`, `N.X N.Y N.Z`,
// `P.X P.Y P.Z` (where the shadow rays start, before the normal offset); the renderer adds `rays.<i>`
// and may add `denoised.<i>` and `final.R/G/B`.
#include "shadowbench/image/channel_image.h"
#include "shadowbench/scene/scenario.h"
#include "shadowbench/scene/scene.h"

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sb {

struct EngineDevice {
  std::string name;
  std::string driver;
  std::string driverVersion;
  std::string mesaVersion;  // empty off Mesa
  bool operator==(const EngineDevice&) const = default;
};

// Why the renderer cast no ray at a covered pixel, as its skip counters name it, with the code the
// reference's culled channel gives the same reason (reference/src/culling.h, shared::skipReason).
struct SkipReasonName {
  std::string_view name;  // faces_away, out_of_range, outside_cone
  float code;             // 1, 2, 3
};
inline constexpr SkipReasonName kSkipReasons[] = {{"faces_away", 1.0f}, {"out_of_range", 2.0f}, {"outside_cone", 3.0f}};
// The counter of pixels of `light` skipped for `reason`, e.g. rays_skipped_faces_away.light0.
inline std::string skipCounterName(std::string_view reason, size_t light) {
  return "rays_skipped_" + std::string(reason) + ".light" + std::to_string(light);
}

struct RenderedFrame {
  ChannelImage buffers;
  std::map<std::string, double> passMs;    // pass name -> milliseconds this frame
  std::map<std::string, double> counters;  // rays_cast, rays_skipped_*, as_bytes, ...
};

class RendererEngine {
 public:
  virtual ~RendererEngine() = default;
  virtual EngineDevice device() const = 0;
  // Prepares a scenario (builds its scene, uploads, compiles); frames of it follow.
  virtual void begin(const Scenario& scenario, const Scene& scene) = 0;
  virtual RenderedFrame render(uint32_t frame) = 0;
  // A frame rendered only for its pass times (timing_frames): an engine may skip turning its
  // buffers into images no metric reads.
  virtual std::map<std::string, double> renderForTiming(uint32_t frame) { return render(frame).passMs; }
  // With a validation layer on (SHADOWBENCH_VALIDATION=1): its message counts so far and the first
  // messages, e.g. "validation layer: 0 errors, 0 warnings"; empty when none is on.
  virtual std::string validationSummary() const { return {}; }
};

struct ReferenceFrame {
  ChannelImage buffers;  // V.<i>, V_stderr.<i>, hitT.<i>, coverage, depth, N.*
  bool fromCache = false;
};

class ReferenceEngine {
 public:
  virtual ~ReferenceEngine() = default;
  virtual ReferenceFrame reference(const Scenario& scenario, const Scene& scene, uint32_t frame) = 0;
  // A scenario whose reference.mode is matched: the reference of `frame` from the shaded points of
  // the renderer's own buffers of that frame (coverage, depth, N.*, P.*). An engine without matched
  // mode says so rather than answering from its own points.
  virtual ReferenceFrame matchedReference(const Scenario& scenario, const Scene&, uint32_t, const ChannelImage&) {
    throw std::runtime_error("scenario " + scenario.name + ": this reference engine has no matched mode");
  }
};

}  // namespace sb
