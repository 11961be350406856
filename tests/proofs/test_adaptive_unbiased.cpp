// Adaptive rays against the reference (issue 4's proof; docs/definitions.md, "Adaptive rays"): phase 2 decides
// from the 8 neighbours' phase-1 results only, so a pixel's extra rays are independent of its own
// samples and the estimate stays unbiased: averaged over frames with changing seeds it converges to the
// reference. The talk's variant that also reads the centre (adaptive.include_center) is biased: a
// near-lit pixel whose own first ray was blocked gets more rays and averages up, a near-umbra pixel whose
// own ray got through averages down, so its mean error is positive where V > 1/2 and negative below.
//
// Statistics over the penumbra P (interior pixels, reference V in [0.05, 0.95]), F frames:
// - chi-square: sum over P of (mean - ref)^2 / (V(1 - V) / F + se^2) at most |P| + 4 sqrt(2.5 |P|). A
//   frame's variance is at most V(1 - V) (the mean of 1 to 3 rays, their number independent of their
//   values), so each term's expectation is at most 1; 2.5 per term bounds its variance (a chi-square's
//   2, plus the excess kurtosis of a mean of F 0/1 rays, under 0.5 for these F and V).
// - the split: D = mean error over pixels with V > 1/2 minus mean error over those with V < 1/2, with
//   its standard error from the pixels' own frame-to-frame variances. Unbiased: |D| within 4 standard
//   errors of 0. The centre-including variant: D above 4 standard errors (its bias, measured).
#include "proof_support.h"

#include <cmath>

namespace sb {
namespace {

using proof::Json;

constexpr uint32_t kFrames = 128;
constexpr double kSigmas = 4.0;

struct Verdict {
  size_t pixels = 0;
  double chi = 0, chiLimit = 0, split = 0, splitSe = 0;
};

Verdict measure(bool includeCenter) {
  // A 16-degree sun over the straight edge (a quad at y = 1 over x < 0): a penumbra of half-width
  // tan(8 deg) ~ 14 cm on the ground, seen from just below the blocker's height, beside it.
  Scenario s = proof::scenario(Json::array({Json{{"procedural", "straight_edge_blocker"}}}),
                               Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 16}}}),
                               {{"eye", {1.0, 0.9, 0}}, {"target", {-0.1, 0, 0}}, {"fov_y_deg", 45}},
                               Json{{"frames", kFrames}});
  s.renderer.seedFrameIndex = true;
  s.renderer.tileSize = s.width;  // every pixel its own seed, so neighbours' samples are independent
  s.renderer.normalOffset = 1e-4f;  // next to the reference's own few-ulp offset (test_convergence.cpp says why)
  s.renderer.adaptive.enabled = true;
  s.renderer.adaptive.includeCenter = includeCenter;
  s.renderer.adaptive.visibilityThreshold = 0.0f;
  s.renderer.adaptive.hitTThreshold = 0.5f;
  Scene scene = buildScene(s);
  reference::ReferenceFrame ref = proof::referenceFrame(s, scene, 4096);
  proof::PixelMoments m = proof::accumulate(s, scene, 0, kFrames);
  FrameResult shape = proof::renderer().renderFrame(s, scene, 0);
  std::vector<uint8_t> interior = proof::interiorMask(shape, ref);
  const reference::LightBuffers& r = ref.lights[0];
  Verdict out;
  double sumHi = 0, sumLo = 0, varHi = 0, varLo = 0;
  size_t hi = 0, lo = 0;
  for (size_t p = 0; p < interior.size(); ++p) {
    const double v = r.visibility[p];
    if (!interior[p] || v < 0.05 || v > 0.95) continue;
    ++out.pixels;
    const double se2 = static_cast<double>(r.stdError[p]) * r.stdError[p];
    const double e = m.mean(p) - v;
    out.chi += e * e / (v * (1.0 - v) / kFrames + se2);
    const double var = m.variance(p) / kFrames + se2;
    if (v > 0.5) {
      sumHi += e, varHi += var, ++hi;
    } else {
      sumLo += e, varLo += var, ++lo;
    }
  }
  out.chiLimit = out.pixels + kSigmas * std::sqrt(2.5 * out.pixels);
  if (hi > 0 && lo > 0) {
    out.split = sumHi / hi - sumLo / lo;
    out.splitSe = std::sqrt(varHi / (hi * hi) + varLo / (lo * lo));
  }
  std::printf("include_center %d: %zu penumbra pixels (%zu above 1/2), chi-square %.1f (limit %.1f), split %.4f (se %.4f, %.1f se)\n",
              includeCenter ? 1 : 0, out.pixels, hi, out.chi, out.chiLimit, out.split, out.splitSe, out.split / out.splitSe);
  EXPECT_GE(hi, 32u);
  EXPECT_GE(lo, 32u);
  return out;
}

TEST(AdaptiveAgainstReference, NeighboursOnlyConvergesToTheReference) {
  Verdict v = measure(false);
  ASSERT_GE(v.pixels, 64u);
  EXPECT_LE(v.chi, v.chiLimit) << "the adaptive mean is farther from the reference than its noise";
  EXPECT_LE(std::abs(v.split), kSigmas * v.splitSe) << "the adaptive mean errs one way above V = 1/2 and the other below";
  proof::expectNoValidationMessages();
}

TEST(AdaptiveAgainstReference, IncludingTheCentreIsMeasurablyBiased) {
  Verdict v = measure(true);
  ASSERT_GE(v.pixels, 64u);
  EXPECT_GT(v.split, kSigmas * v.splitSe) << "the centre-including variant should err up above V = 1/2 and down below";
  proof::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb
