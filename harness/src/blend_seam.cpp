#include "shadowbench/harness/blend_seam.h"

#include <cmath>
#include <string>

namespace sb {

namespace {

// Below this the two techniques agree at a pixel (both lit, both in umbra) and it says nothing of the weight.
constexpr double kDiffers = 1e-3;
// The fit has no noise to average (H - R is w (S - R) at each pixel, to float rounding over kDiffers),
// so a few pixels give a bin's share; fewer than this and the bin is called uninformed, not guessed.
constexpr size_t kMinDiffering = 16;

}  // namespace

void BlendProfile::add(const std::vector<float>& hybrid, const std::vector<float>& rays, const std::vector<float>& maps,
                       const std::vector<float>& coverage, const std::vector<float>& viewDepth) {
  const double width = static_cast<double>(mBand.to) - mBand.from;
  if (width <= 0.0) return;
  const double start = mBand.from - width / 2.0, bin = width / kBinsPerBand;
  for (size_t i = 0; i < hybrid.size(); ++i) {
    if (!covered(coverage[i])) continue;
    const double b = std::floor((viewDepth[i] - start) / bin);
    const double d = static_cast<double>(maps[i]) - rays[i];
    if (b < 0.0 || b >= kBins || std::abs(d) < kDiffers) continue;
    const int k = static_cast<int>(b);
    mCross[k] += (static_cast<double>(hybrid[i]) - rays[i]) * d;
    mSquare[k] += d * d;
    ++mDiffering[k];
  }
}

std::vector<std::optional<double>> BlendProfile::mapShares() const {
  std::vector<std::optional<double>> out(kBins);
  for (int b = 0; b < kBins; ++b)
    if (mDiffering[b] >= kMinDiffering) out[b] = mCross[b] / mSquare[b];
  return out;
}

MetricValue BlendProfile::seam() const {
  if (mBand.to <= mBand.from) return MetricValue::none("the band has no width (renderer.shadow_maps.blend_width 0): no bins to profile");
  const std::vector<std::optional<double>> w = mapShares();
  double worst = 0.0;
  for (int b = 0; b < kBins; ++b) {
    if (!w[b])
      return MetricValue::none("bin " + std::to_string(b) + " of the band's profile has " + std::to_string(mDiffering[b]) +
                               " covered pixels where the rays and the maps differ, fewer than " + std::to_string(kMinDiffering));
    if (b > 0) worst = std::max(worst, std::abs(*w[b] - *w[b - 1]));
  }
  return MetricValue::of(worst);
}

}  // namespace sb
