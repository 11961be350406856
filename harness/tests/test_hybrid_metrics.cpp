// What the harness measures of the hybrid: the blend regions by view depth, blend_seam against closed
// forms (a step and a linear band), metrics of one renderer buffer against
// another, and a control measured in its healthy scenario's band.
#include "shadowbench/harness/blend_seam.h"
#include "shadowbench/harness/gates.h"
#include "shadowbench/harness/measure.h"
#include "shadowbench/harness/regions.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

constexpr uint32_t kW = 256, kH = 64;

// View depth 5 m at the left edge to 25 m at the right: a band from 10 m to 20 m sits in the middle.
std::vector<float> depthRamp() {
  std::vector<float> z(kW * kH);
  for (uint32_t i = 0; i < z.size(); ++i) z[i] = 5.0f + 20.0f * (static_cast<float>(i % kW) + 0.5f) / kW;
  return z;
}

TEST(BlendRegions, AreTheDepthsBeforeInsideAndBeyondTheBand) {
  const std::vector<float> z = depthRamp(), v(kW * kH, 1.0f), coverage(kW * kH, 1.0f);
  RegionOptions o;
  o.blend = RegionOptions::Band{10.0f, 20.0f};
  const size_t before = regionMask(Region::BeforeBlend, v, coverage, z, kW, kH, o).count;
  const size_t inside = regionMask(Region::Blend, v, coverage, z, kW, kH, o).count;
  const size_t after = regionMask(Region::AfterBlend, v, coverage, z, kW, kH, o).count;
  EXPECT_EQ(before + inside + after, kW * kH);
  // Columns of 20/256 m: 5 + 20 (c + 0.5) / 256 <= 10 for c < 64, < 20 for c < 192.
  EXPECT_EQ(before, 64u * kH);
  EXPECT_EQ(inside, 128u * kH);
  EXPECT_EQ(after, 64u * kH);
  RegionOptions none;
  EXPECT_EQ(regionMask(Region::Blend, v, coverage, z, kW, kH, none).count, 0u) << "no band, no blend region";
}

// The rays at 0.6 and the maps at 0.4 everywhere (or equal, with `agree`), the hybrid the maps' share
// w(z) of the way from one to the other.
template <class F>
MetricValue seamOf(F share, RegionOptions::Band band = {10.0f, 20.0f}, bool agree = false) {
  const std::vector<float> z = depthRamp(), coverage(kW * kH, 1.0f), rays(kW * kH, 0.6f), maps(kW * kH, agree ? 0.6f : 0.4f);
  std::vector<float> hybrid(kW * kH);
  for (size_t i = 0; i < hybrid.size(); ++i) hybrid[i] = rays[i] + static_cast<float>(share(z[i])) * (maps[i] - rays[i]);
  BlendProfile p(band);
  p.add(hybrid, rays, maps, coverage, z);
  return p.seam();
}

TEST(BlendSeam, AStepIsOneAndALinearBandAnEighth) {
  // Bins of 1.25 m from 5 m: the step at 15 m falls on a bin's edge, all of it in one change.
  const MetricValue step = seamOf([](float z) { return z > 15.0f ? 1.0 : 0.0; });
  const MetricValue ramp = seamOf([](float z) { return std::clamp((z - 10.0) / 10.0, 0.0, 1.0); });
  const MetricValue flat = seamOf([](float) { return 0.3; });
  ASSERT_TRUE(step.value && ramp.value && flat.value);
  EXPECT_NEAR(*step.value, 1.0, 1e-6);
  EXPECT_NEAR(*ramp.value, 1.0 / 8, 1e-3);  // each bin's share is its mean weight: an eighth more per bin
  EXPECT_NEAR(*flat.value, 0.0, 1e-6) << "a constant share is no seam";
}

TEST(BlendSeam, IsNullWithoutWidthOrWhereTheTechniquesAgree) {
  EXPECT_FALSE(seamOf([](float) { return 0.0; }, {12.0f, 12.0f}).value);
  const MetricValue agree = seamOf([](float) { return 0.0; }, {10.0f, 20.0f}, true);
  EXPECT_FALSE(agree.value);
  EXPECT_NE(agree.note.find("fewer than 16"), std::string::npos) << agree.note;
  EXPECT_FALSE(seamOf([](float) { return 0.0; }, {40.0f, 60.0f}).value) << "a band beyond every pixel";
}

// A hybrid scenario measured from synthetic frames: the rays' buffer is the reference plus 0.1, the
// maps' minus 0.1, and the hybrid one or the other by depth with a step at `switchAt`.
Scenario hybridScenario() {
  Scenario s;
  s.name = "hybrid";
  s.width = kW;
  s.height = kH;
  s.frames = 1;
  s.lights.resize(1);
  s.camera.nearZ = s.camera.farZ = 0.0f;  // depths are distances (regions.h)
  s.renderer.shadowMaps.enabled = true;
  s.renderer.shadowMaps.rayTracedDistance = {10.0f};
  s.renderer.shadowMaps.blendWidth = {10.0f};
  return s;
}

Measurements hybridFrames(float switchAt) {
  const std::vector<float> z = depthRamp();
  Measurements m;
  RenderedFrame f;
  f.buffers = ChannelImage(kW, kH);
  std::vector<float> rays(kW * kH, 0.6f), maps(kW * kH, 0.4f), hybrid(kW * kH);
  for (size_t i = 0; i < z.size(); ++i) hybrid[i] = z[i] > switchAt ? maps[i] : rays[i];
  f.buffers.add(channelName(LightChannel::Visibility, 0)) = hybrid;
  f.buffers.add(channelName(LightChannel::Raytraced, 0)) = rays;
  f.buffers.add(channelName(LightChannel::Shadowmap, 0)) = maps;
  m.frames.push_back(f);
  ReferenceFrame r;
  r.buffers = ChannelImage(kW, kH);
  r.buffers.add(channelName(LightChannel::Visibility, 0), 0.5f);
  r.buffers.add(std::string(kDepthChannel)) = z;
  r.buffers.add(std::string(kCoverageChannel), 1.0f);
  m.references[0] = r;
  return m;
}

TEST(AgainstMetrics, TheHybridAgainstEachTechniqueInEachBandRegion) {
  const Scenario s = hybridScenario();
  const MetricMap out = measure(s, hybridFrames(15.0f));
  auto at = [&](const std::string& key) {
    auto it = out.find(key);
    EXPECT_NE(it, out.end()) << key;
    return it == out.end() || !it->second.value ? -1.0 : *it->second.value;
  };
  EXPECT_NEAR(at("rmse/visibility-against-raytraced/before_blend/light0"), 0.0, 1e-7);
  EXPECT_NEAR(at("rmse/visibility-against-shadowmap/after_blend/light0"), 0.0, 1e-7);
  EXPECT_NEAR(at("rmse/visibility-against-raytraced/after_blend/light0"), 0.2, 1e-6);
  EXPECT_NEAR(at("rmse/shadowmap-against-raytraced/all/light0"), 0.2, 1e-6);
  EXPECT_NEAR(at("rmse/visibility/after_blend/light0"), 0.1, 1e-6) << "against the reference as before";
  // The step from rays to maps at 15 m: the maps' share jumps by 1 between two bins of the band.
  EXPECT_NEAR(at("blend_seam/visibility/all/light0"), 1.0, 1e-6);
}

TEST(AgainstMetrics, AGateReadsTheKeyAndFailsWhereTheMapsReachBeforeTheBand) {
  Scenario s = hybridScenario();
  GateSpec g;
  g.name = "near-is-rays";
  g.metric = "rmse";
  g.against = BufferName::Raytraced;
  g.region = Region::BeforeBlend;
  g.threshold = 1e-4;
  s.gates = {g};
  EXPECT_EQ(gateMetricKeys(s, s.gates), std::vector<std::string>{"rmse/visibility-against-raytraced/before_blend/light0"});
  auto verdict = [&](const Scenario& measured, float switchAt, const Scenario* bands) {
    MeasureOptions o;
    o.bands = bands;
    return evaluateGates(measured, s.gates, measure(measured, hybridFrames(switchAt), o), {}, std::nullopt).at(0).verdict;
  };
  EXPECT_EQ(verdict(s, 15.0f, nullptr), Verdict::Pass);
  EXPECT_EQ(verdict(s, 8.0f, nullptr), Verdict::Fail) << "maps from 8 m where the band starts at 10 m";
  // A control that moves its own band to 6 m: in its own band it would pass; in the healthy one it fails.
  Scenario control = s;
  control.renderer.shadowMaps.rayTracedDistance = {6.0f};
  EXPECT_EQ(verdict(control, 8.0f, nullptr), Verdict::Pass);
  EXPECT_EQ(verdict(control, 8.0f, &s), Verdict::Fail);
}

}  // namespace
}  // namespace sb
