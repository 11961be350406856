#pragma once
// blend_seam: does the hybrid hand over from the rays to the shadow maps gradually, or at a seam? In
// bins of view depth an eighth of the band wide, from half a band before it to half a band beyond (16
// bins), the maps' share in the hybrid H of rays R and maps S is fitted by least squares,
// w = sum (H - R)(S - R) / sum (S - R)^2, over covered pixels where the two techniques differ; the
// metric is the largest change of w between neighbouring bins. A linear blend across the band changes
// it by 1/8 a bin, and by at most 1/4 whichever pixels inform each bin (a bin's fit lies within its own
// eighth of the weights); a step from one technique to the other changes it by 1 at a bin's edge, by at
// least 1/2 inside a bin. The fit reads the weight whatever the scene shows, as long as the techniques
// disagree somewhere in each bin; pooled over the referenced frames. docs/metrics.md defines it.
#include "shadowbench/harness/metric_value.h"
#include "shadowbench/harness/regions.h"

#include <optional>
#include <vector>

namespace sb {

class BlendProfile {
 public:
  static constexpr int kBinsPerBand = 8;
  static constexpr int kBins = 2 * kBinsPerBand;

  explicit BlendProfile(RegionOptions::Band band) : mBand(band) {}

  // One frame: the hybrid, the rays' and the maps' V, the reference's coverage and view depths
  // (regions.h's viewDepths).
  void add(const std::vector<float>& hybrid, const std::vector<float>& rays, const std::vector<float>& maps,
           const std::vector<float>& coverage, const std::vector<float>& viewDepth);

  // Each bin's fitted share of the maps, nearest first; none where fewer than 16 pixels of the bin
  // tell the techniques apart.
  std::vector<std::optional<double>> mapShares() const;
  // Null where the band has no width or a bin cannot tell the techniques apart.
  MetricValue seam() const;

 private:
  RegionOptions::Band mBand;
  double mCross[kBins] = {}, mSquare[kBins] = {};
  size_t mDiffering[kBins] = {};
};

}  // namespace sb
