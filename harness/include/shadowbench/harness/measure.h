#pragma once
// From one scenario's rendered frames and references to the flat metric map the report carries and
// the gates read. Keys: `<metric>/<buffer>/<region>/light<i>` for image and temporal metrics (the
// buffer `<buffer>-against-<other>` for an image metric taken against another renderer buffer),
// `pass_ms/<pass>`, `frame_ms`, `rays_cast`, `rays_per_pixel`, `as_build_ms`, `as_bytes` for costs,
// `reference_stderr_mean/light<i>` for the reference's own noise, `flip_ppd`, and
// `determinism_max_diff`, `determinism_pixels` when frame 0 was rendered twice.
#include "shadowbench/harness/engines.h"
#include "shadowbench/harness/flip.h"
#include "shadowbench/harness/image_metrics.h"
#include "shadowbench/harness/scenario_result.h"

#include <map>
#include <optional>
#include <set>
#include <vector>

namespace sb {

struct Measurements {
  std::vector<RenderedFrame> frames;              // the timed frames, in order
  std::map<uint32_t, ReferenceFrame> references;  // by timed frame index
  std::optional<RenderedFrame> repeat;            // frame 0 rendered again after the timed frames
  // Pass timings of the frames rendered for their timings only (Scenario::timingFrames), after
  // the measured frames; their images were not kept.
  std::vector<std::map<std::string, double>> timingOnlyPassMs;
};

struct MeasureOptions {
  ImageMetricOptions image;
  RegionOptions regions;
  FlipOptions flip;
  // The metric keys wanted (a control's gates read a handful of the hundreds): the families none
  // of them belongs to are not computed (FLIP's error maps, temporal statistics, lag,
  // reprojection), and every wanted key has the value a full measure() gives it. Unset: all.
  std::optional<std::set<std::string>> only;
  // The scenario whose hybrid band bounds the blend regions; null: the one measured. A control is
  // measured in its healthy scenario's band, as against its reference, so one that moves the band
  // is seen where the scenario says the band is.
  const Scenario* bands = nullptr;
};

// `against`: the metric taken against that renderer buffer instead of the reference
// (`rmse/visibility-against-raytraced/before_blend/light0`).
std::string metricKey(std::string_view metric, BufferName buffer, Region region, uint32_t light,
                      std::optional<BufferName> against = std::nullopt);
std::string costKey(std::string_view metric, std::string_view pass = {});

// Image metrics are computed on every frame that has a reference and averaged over them
// (max_abs_error and worst_tile_rmse take the largest); temporal metrics use the timed frames of
// a still camera, region masks from the first reference.
MetricMap measure(const Scenario& scenario, const Measurements& m, const MeasureOptions& o = {});

// Per-pass medians and samples over the timed frames.
// Every timed frame's pass times, the measured frames' and the timing-only ones'.
std::map<std::string, PassStats> passStats(const Measurements& m);

}  // namespace sb
