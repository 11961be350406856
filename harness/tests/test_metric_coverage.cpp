// The metric catalogue and measure() held to each other both ways: every metric measure() writes is
// catalogued (so a gate can name it and the docs list it), and every catalogued metric is written by
// measure() for some scenario (a catalogued name nothing produces would only surface as a gate that
// is inconclusive at run time). Value-level behaviour is test_metrics.cpp's; this checks the names.
#include "shadowbench/harness/measure.h"
#include "shadowbench/vocabulary/metric_catalogue.h"

#include <gtest/gtest.h>

#include <set>

namespace sb {
namespace {

constexpr uint32_t kSide = 32;

// A plausible frame: a penumbra ramp across the image, so every region has pixels.
RenderedFrame renderedFrame(uint32_t k) {
  RenderedFrame f;
  f.buffers = ChannelImage(kSide, kSide);
  std::vector<float> v(kSide * kSide);  // a copy: add() may move the channels it has handed out
  for (uint32_t i = 0; i < v.size(); ++i) v[i] = std::min(1.0f, static_cast<float>(i % kSide) / 16.0f + 0.01f * (k % 2));
  f.buffers.add(channelName(LightChannel::Visibility, 0)) = v;
  f.buffers.add(channelName(LightChannel::Denoised, 0)) = v;
  f.buffers.add(channelName(LightChannel::Shadowmap, 0)) = v;
  f.buffers.add(channelName(LightChannel::Raytraced, 0)) = v;
  f.buffers.add(channelName(LightChannel::Rays, 0), 1.0f);
  f.buffers.add(channelName(VectorChannel::Motion, 0), 0.0f);
  f.buffers.add(channelName(VectorChannel::Motion, 1), 0.0f);
  f.passMs = {{"shadows", 1.0}, {"gbuffer", 0.5}};
  f.counters = {{"rays_cast", 1024.0}, {"as_build_ms", 2.0}, {"as_bytes", 4096.0}, {"blas_built", 0.0}, {"blas_refit", 1.0},
                {"rays_skipped_faces_away.light0", 10.0},
                {"rays_skipped_out_of_range.light0", 20.0}, {"rays_skipped_outside_cone.light0", 30.0}};
  return f;
}

ReferenceFrame referenceFrame() {
  ReferenceFrame r;
  r.buffers = ChannelImage(kSide, kSide);
  std::vector<float> v(kSide * kSide), depth(kSide * kSide);
  for (uint32_t i = 0; i < v.size(); ++i) {
    v[i] = std::min(1.0f, static_cast<float>(i % kSide) / 16.0f);
    depth[i] = i / kSide < kSide / 2 ? 0.5f : 0.9f;  // one depth edge
  }
  r.buffers.add(channelName(LightChannel::Visibility, 0)) = v;
  r.buffers.add(std::string(kDepthChannel)) = depth;
  r.buffers.add(channelName(LightChannel::StdError, 0), 0.01f);
  r.buffers.add(channelName(LightChannel::Culled, 0), 0.0f);
  r.buffers.add(std::string(kCoverageChannel), 1.0f);
  for (int axis = 0; axis < 3; ++axis) r.buffers.add(channelName(VectorChannel::Position, axis), 0.0f);
  return r;
}

Measurements measurements(const Scenario& s) {
  Measurements m;
  for (uint32_t k = 0; k < s.frames; ++k) {
    m.frames.push_back(renderedFrame(k));
    m.references[k] = referenceFrame();
  }
  m.repeat = m.frames.front();
  return m;
}

std::set<std::string> measuredNames(const Scenario& s) {
  const Measurements m = measurements(s);
  std::set<std::string> names;
  for (const auto& [key, value] : measure(s, m)) names.insert(key.substr(0, key.find('/')));
  return names;
}

// `hybrid`: shadow maps blended from 10 m over 20 m, which the fixture's two depths straddle.
Scenario scenario(bool moving, bool hybrid = false) {
  Scenario s;
  s.name = moving ? "moving" : hybrid ? "hybrid" : "still";
  if (hybrid) {
    s.renderer.shadowMaps.enabled = true;
    s.renderer.shadowMaps.rayTracedDistance = {10.0f};
    s.renderer.shadowMaps.blendWidth = {20.0f};
  }
  s.width = s.height = kSide;
  s.frames = 4;
  s.lights.resize(1);
  if (moving) {
    if (s.camera.keys.empty()) s.camera.keys.push_back(CameraKey{});
    CameraKey later;
    later.t = 1.0;
    later.pose.eye.x += 0.1f;
    s.camera.keys.push_back(later);
  }
  return s;
}

TEST(MetricCoverage, MeasureWritesOnlyCataloguedMetrics) {
  for (const Scenario& s : {scenario(false), scenario(true), scenario(false, true)}) {
    for (const std::string& name : measuredNames(s))
      EXPECT_NE(findMetric(name), nullptr) << "measure() writes \"" << name << "\", which the catalogue does not list";
  }
}

TEST(MetricCoverage, EveryCataloguedMetricIsMeasured) {
  std::set<std::string> measured = measuredNames(scenario(false));
  measured.merge(measuredNames(scenario(true)));
  measured.merge(measuredNames(scenario(false, true)));
  for (const MetricInfo& info : metricCatalogue())
    EXPECT_TRUE(measured.count(std::string(info.name))) << "the catalogue lists \"" << info.name << "\", which measure() never writes";
}

// A control measures only what its gates read (MeasureOptions::only): each key alone must come out
// as the full measure() gives it, value and note, or a control would judge another number.
TEST(MetricCoverage, EveryKeyMeasuredAloneHasItsFullValue) {
  for (const Scenario& s : {scenario(false), scenario(true), scenario(false, true)}) {
    const Measurements m = measurements(s);
    const MetricMap full = measure(s, m);
    for (const auto& [key, value] : full) {
      MeasureOptions o;
      o.only = std::set<std::string>{key};
      const MetricMap alone = measure(s, m, o);
      auto it = alone.find(key);
      ASSERT_NE(it, alone.end()) << key << " is not measured when it alone is wanted (" << s.name << ")";
      EXPECT_EQ(it->second.value, value.value) << key;
      EXPECT_EQ(it->second.note, value.note) << key;
    }
  }
}

TEST(MetricCoverage, FamiliesNoWantedKeyBelongsToAreNotComputed) {
  const Scenario s = scenario(false);  // still: the accumulated buffer is measured, FLIP and all
  MeasureOptions o;
  o.only = std::set<std::string>{"rmse/accumulated/all/light0", "culled_share_difference"};
  size_t computed = 0;
  for (const auto& [key, value] : measure(s, measurements(s), o)) {
    ++computed;
    EXPECT_FALSE(key.starts_with("flip_") || key.starts_with("temporal_") || key.starts_with("lag_") || key.starts_with("rmse/visibility/"))
        << key << " was computed though nothing wanted its family";
  }
  EXPECT_LT(computed, measure(s, measurements(s)).size() / 4);
}

}  // namespace
}  // namespace sb
