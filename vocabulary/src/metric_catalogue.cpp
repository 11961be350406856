#include "shadowbench/vocabulary/metric_catalogue.h"

#include <algorithm>

namespace sb {

const std::vector<MetricInfo>& metricCatalogue() {
  using K = MetricKind;
  using A = Aggregation;
  static const std::vector<MetricInfo> kMetrics = {
      {"flip_mean", K::Image, A::MeanOverFrames, false, false, "mean LDR-FLIP error against the reference"},
      {"flip_median", K::Image, A::MeanOverFrames, false, false, "weighted median of LDR-FLIP"},
      {"flip_q1", K::Image, A::MeanOverFrames, false, false, "first quartile of LDR-FLIP"},
      {"flip_q3", K::Image, A::MeanOverFrames, false, false, "third quartile of LDR-FLIP"},
      {"flip_max", K::Image, A::MaxOverFrames, false, false, "largest LDR-FLIP value"},
      {"rmse", K::Image, A::MeanOverFrames, false, false, "root mean square error of V"},
      {"psnr", K::Image, A::MeanOverFrames, false, true, "peak signal-to-noise ratio of V, dB (peak 1)"},
      {"mean_abs_error", K::Image, A::MeanOverFrames, false, false, "mean absolute error of V"},
      {"max_abs_error", K::Image, A::MaxOverFrames, false, false, "largest absolute error of V"},
      {"over_tolerance_share", K::Image, A::MeanOverFrames, false, false, "share of pixels whose |error| exceeds the tolerance"},
      {"worst_tile_rmse", K::Image, A::MaxOverFrames, false, false, "RMSE of the worst 16x16 tile"},
      {"blend_seam", K::Image, A::OverTimedFrames, false, false,
       "largest change of the shadow maps' fitted share in the hybrid between neighbouring eighths of its band", false},
      {"temporal_std_mean", K::Temporal, A::OverTimedFrames, false, false, "mean per-pixel standard deviation over the timed frames"},
      {"temporal_std_p99", K::Temporal, A::OverTimedFrames, false, false, "99th percentile of the per-pixel standard deviation"},
      {"temporal_change_mean", K::Temporal, A::OverTimedFrames, false, false, "mean absolute frame-to-frame change"},
      {"temporal_std_excess", K::Temporal, A::OverTimedFrames, false, false, "temporal_std_mean minus the reference's own"},
      {"lag_frames", K::Temporal, A::OverTimedFrames, false, false, "frames until the buffer follows a light that moved", false},
      {"temporal_reprojected_change", K::Temporal, A::OverTimedFrames, false, false, "mean change along the motion vectors (moving camera)", false},
      {"temporal_reprojected_excess", K::Temporal, A::OverTimedFrames, false, false, "temporal_reprojected_change minus the reference's own", false},
      {"disoccluded_share", K::Other, A::OverTimedFrames, false, false, "share of covered pixels not followed between frames"},
      {"pass_ms", K::Cost, A::MedianOverFrames, true, false, "median time of one pass, milliseconds"},
      {"frame_ms", K::Cost, A::MedianOverFrames, false, false, "median time of all passes of a frame, milliseconds"},
      {"rays_cast", K::Cost, A::MedianOverFrames, false, false, "shadow rays cast per frame"},
      {"rays_per_pixel", K::Cost, A::LastFrame, false, false, "shadow rays per lit, facing pixel"},
      {"as_build_ms", K::Cost, A::LastFrame, false, false, "acceleration structure build time, milliseconds"},
      {"as_bytes", K::Cost, A::LastFrame, false, false, "acceleration structure memory, bytes"},
      {"blas_built", K::Cost, A::LastFrame, false, false, "BLASes built from scratch in the last frame"},
      {"blas_refit", K::Cost, A::LastFrame, false, false, "BLASes refitted in the last frame"},
      {"determinism_max_diff", K::Other, A::RepeatedFrame, false, false, "largest difference between two renders of one frame"},
      {"determinism_pixels", K::Other, A::RepeatedFrame, false, false, "pixels that differ between two renders of one frame"},
      {"culled_share_difference", K::Other, A::MaxOverFrames, false, false,
       "largest difference between the renderer's and the reference's share of pixels given no ray for one reason"},
      {"culled_share_faces_away", K::Info, A::MeanOverFrames, false, false, "the renderer's share of covered pixels facing away from the light, per light"},
      {"culled_share_out_of_range", K::Info, A::MeanOverFrames, false, false, "the renderer's share of covered pixels beyond the light's range, per light"},
      {"culled_share_outside_cone", K::Info, A::MeanOverFrames, false, false, "the renderer's share of covered pixels outside the light's cone, per light"},
      {"reference_culled_share_faces_away", K::Info, A::MeanOverFrames, false, false, "the reference's share of covered pixels facing away, per light"},
      {"reference_culled_share_out_of_range", K::Info, A::MeanOverFrames, false, false, "the reference's share of covered pixels beyond the range, per light"},
      {"reference_culled_share_outside_cone", K::Info, A::MeanOverFrames, false, false, "the reference's share of covered pixels outside the cone, per light"},
      {"counter_mismatch", K::Other, A::MaxOverFrames, false, false,
       "largest share of samples, pixels or rays the renderer's counters leave unaccounted for by its own buffers"},
      {"reference_stderr_mean", K::Info, A::MeanOverFrames, false, false, "the reference's own mean standard error of V, per light"},
      {"flip_ppd", K::Info, A::Setting, false, false, "pixels per degree FLIP was evaluated at"},
  };
  return kMetrics;
}

const MetricInfo* findMetric(std::string_view name) {
  const auto& m = metricCatalogue();
  auto it = std::find_if(m.begin(), m.end(), [&](const MetricInfo& i) { return i.name == name; });
  return it == m.end() ? nullptr : &*it;
}

std::string_view toString(Aggregation a) {
  switch (a) {
    case Aggregation::MeanOverFrames: return "mean over frames";
    case Aggregation::MaxOverFrames: return "max over frames";
    case Aggregation::OverTimedFrames: return "over the timed frames";
    case Aggregation::MedianOverFrames: return "median over frames";
    case Aggregation::LastFrame: return "last frame";
    case Aggregation::RepeatedFrame: return "frame 0 and its repeat";
    case Aggregation::Setting: return "setting";
  }
  return "?";
}

}  // namespace sb
