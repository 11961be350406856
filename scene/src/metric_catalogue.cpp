#include "shadowbench/scene/metric_catalogue.h"

#include <algorithm>

namespace sb {

const std::vector<MetricInfo>& metricCatalogue() {
  using K = MetricKind;
  static const std::vector<MetricInfo> kMetrics = {
      {"flip_mean", K::Image, false, false, "mean LDR-FLIP error against the reference"},
      {"flip_median", K::Image, false, false, "weighted median of LDR-FLIP"},
      {"flip_q1", K::Image, false, false, "first quartile of LDR-FLIP"},
      {"flip_q3", K::Image, false, false, "third quartile of LDR-FLIP"},
      {"flip_max", K::Image, false, false, "largest LDR-FLIP value"},
      {"rmse", K::Image, false, false, "root mean square error of V"},
      {"psnr", K::Image, false, true, "peak signal-to-noise ratio of V, dB (peak 1)"},
      {"mean_abs_error", K::Image, false, false, "mean absolute error of V"},
      {"max_abs_error", K::Image, false, false, "largest absolute error of V"},
      {"over_tolerance_share", K::Image, false, false, "share of pixels whose |error| exceeds the tolerance"},
      {"worst_tile_rmse", K::Image, false, false, "RMSE of the worst 16x16 tile"},
      {"temporal_std_mean", K::Temporal, false, false, "mean per-pixel standard deviation over the timed frames"},
      {"temporal_std_p99", K::Temporal, false, false, "99th percentile of the per-pixel standard deviation"},
      {"temporal_change_mean", K::Temporal, false, false, "mean absolute frame-to-frame change"},
      {"temporal_std_excess", K::Temporal, false, false, "temporal_std_mean minus the reference's own"},
      {"lag_frames", K::Temporal, false, false, "frames until the buffer follows a light that moved", false},
      {"temporal_reprojected_change", K::Temporal, false, false, "mean change along the motion vectors (moving camera)", false},
      {"temporal_reprojected_excess", K::Temporal, false, false, "temporal_reprojected_change minus the reference's own", false},
      {"disoccluded_share", K::Other, false, false, "share of covered pixels not followed between frames"},
      {"pass_ms", K::Cost, true, false, "median time of one pass, milliseconds"},
      {"frame_ms", K::Cost, false, false, "median time of all passes of a frame, milliseconds"},
      {"rays_cast", K::Cost, false, false, "shadow rays cast per frame"},
      {"rays_per_pixel", K::Cost, false, false, "shadow rays per lit, facing pixel"},
      {"as_build_ms", K::Cost, false, false, "acceleration structure build time, milliseconds"},
      {"as_bytes", K::Cost, false, false, "acceleration structure memory, bytes"},
      {"determinism_max_diff", K::Other, false, false, "largest difference between two renders of one frame"},
      {"determinism_pixels", K::Other, false, false, "pixels that differ between two renders of one frame"},
  };
  return kMetrics;
}

const MetricInfo* findMetric(std::string_view name) {
  const auto& m = metricCatalogue();
  auto it = std::find_if(m.begin(), m.end(), [&](const MetricInfo& i) { return i.name == name; });
  return it == m.end() ? nullptr : &*it;
}

const std::vector<std::string_view>& passNames() {
  static const std::vector<std::string_view> kPasses = {"vertex_transform", "blas", "tlas", "gbuffer", "gbuffer_unjittered",
                                                        "shadow_maps", "shadows", "adaptive", "denoise", "composite"};
  return kPasses;
}

}  // namespace sb
