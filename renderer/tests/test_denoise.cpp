// The spatial denoiser (shaders/denoise.comp): on a soft penumbra at one ray a pixel its output is much
// closer to the converged visibility than the raw rays are; fully lit pixels far from any blocker pass
// through untouched; every value stays in [0, 1]; it is timed as its own pass, and off by default.
#include "test_scenes.h"

#include <cmath>

namespace sb {
namespace {

using test::Json;

Scenario penumbraScenario() {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.0, -1, 0.0}}, {"angular_diameter_deg", 8}}});
  Scenario s = test::scenario("straight_edge_blocker", Json::object(), sun,
                              Json{{"resolution", {96, 96}}, {"camera", {{"eye", {0.0, 3.0, 0.01}}, {"target", {0, 0, 0}}, {"fov_y_deg", 50}}}});
  s.renderer.raysPerPixel = 1;
  s.renderer.seedFrameIndex = true;
  s.renderer.denoiser.enabled = true;
  s.renderer.denoiser.radius = 8;
  return s;
}

// Over the penumbra (where the converged V is strictly between 0 and 1), where the noise is.
double penumbraRmse(const std::vector<float>& a, const std::vector<double>& truth, const std::vector<float>& coverage) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t p = 0; p < a.size(); ++p) {
    if (coverage[p] == 0.0f || truth[p] < 0.02 || truth[p] > 0.98) continue;
    sum += (a[p] - truth[p]) * (a[p] - truth[p]);
    ++n;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

TEST(Denoise, OneRayAPixelComesMuchCloserToTheConvergedShadow) {
  Scenario s = penumbraScenario();
  Scene scene = buildScene(s);
  // The renderer's own converged estimate: 64 frames with changing seeds, 16 rays each.
  Scenario converged = s;
  converged.renderer.raysPerPixel = 16;
  converged.renderer.denoiser.enabled = false;
  std::vector<double> truth;
  for (uint32_t f = 0; f < 64; ++f) {
    FrameResult r = test::renderer().renderFrame(converged, scene, f);
    truth.resize(r.lights[0].visibility.size(), 0.0);
    for (size_t p = 0; p < truth.size(); ++p) truth[p] += r.lights[0].visibility[p] / 64.0;
  }
  FrameResult f = test::renderer().renderFrame(s, scene, 3);
  ASSERT_EQ(f.lights[0].denoised.size(), f.lights[0].visibility.size());
  const double raw = penumbraRmse(f.lights[0].visibility, truth, f.coverage);
  const double denoised = penumbraRmse(f.lights[0].denoised, truth, f.coverage);
  RecordProperty("raw_rmse", std::to_string(raw));
  RecordProperty("denoised_rmse", std::to_string(denoised));
  EXPECT_GT(raw, 0.2) << "the scene should have a noisy penumbra to denoise";
  EXPECT_LT(denoised, 0.5 * raw) << "raw " << raw << ", denoised " << denoised;
  for (float v : f.lights[0].denoised) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_GT(f.passMs.count("denoise"), 0u);
  test::expectNoValidationMessages();
}

TEST(Denoise, LitPixelsFarFromAnyBlockerPassThrough) {
  Scenario s = penumbraScenario();
  Scene scene = buildScene(s);
  FrameResult f = test::renderer().renderFrame(s, scene, 0);
  const uint32_t w = s.width, h = s.height;
  size_t checked = 0;
  for (uint32_t y = 3; y + 3 < h; ++y) {
    for (uint32_t x = 3; x + 3 < w; ++x) {
      bool clear = true;  // no blocked ray in the denoiser's 7x7 blocker window
      for (int dy = -3; dy <= 3 && clear; ++dy)
        for (int dx = -3; dx <= 3 && clear; ++dx) clear = f.lights[0].hitT[(y + dy) * w + (x + dx)] >= 1e29f;
      const size_t p = static_cast<size_t>(y) * w + x;
      if (!clear || f.coverage[p] == 0.0f) continue;
      EXPECT_EQ(f.lights[0].denoised[p], f.lights[0].visibility[p]) << "pixel " << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
}

TEST(Denoise, OffByDefault) {
  Scenario s = penumbraScenario();
  s.renderer.denoiser.enabled = false;
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  EXPECT_TRUE(f.lights[0].denoised.empty());
  EXPECT_EQ(f.passMs.count("denoise"), 0u);
}

}  // namespace
}  // namespace sb
