#pragma once
// Fake engines whose defects are known, for the runner's and the calibration's tests.
#include "shadowbench/harness/runner.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sb {

constexpr uint32_t kSize = 32;

// An edge with a two-pixel penumbra: V = 0 left of x = 15, 0.5 on 15 and 16, 1 right of them.
inline std::vector<float> truth() {
  std::vector<float> v(kSize * kSize);
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) v[y * kSize + x] = x < 15 ? 0.0f : x < 17 ? 0.5f : 1.0f;
  return v;
}

class FakeReference : public ReferenceEngine {
 public:
  ReferenceFrame reference(const Scenario&, const Scene&, uint32_t) override {
    ReferenceFrame f;
    f.buffers = ChannelImage(kSize, kSize);
    f.buffers.add("V.0") = truth();
    f.buffers.add("V_stderr.0", 0.001f);
    f.buffers.add("coverage", 1.0f);
    f.buffers.add("depth", 5.0f);
    return f;
  }
};

// Renders the truth, plus the defects the scenario's settings ask for.
class FakeRenderer : public RendererEngine {
 public:
  EngineDevice device() const override { return {"fake", "fake", "1", ""}; }
  void begin(const Scenario& s, const Scene&) override {
    if (s.name.find("boom") != std::string::npos) throw std::runtime_error("device lost (fake)");
    mScenario = &s;
    renderedOtherFrames = false;
    ++begins;
  }
  RenderedFrame render(uint32_t frame) override {
    ++frames;
    if (sleepS > 0) std::this_thread::sleep_for(std::chrono::duration<double>(sleepS));
    RenderedFrame f;
    f.buffers = ChannelImage(kSize, kSize);
    std::vector<float>& v = f.buffers.add("V.0") = truth();
    const RendererSettings& r = mScenario->renderer;
    if (r.depthMode == DepthMode::Jittered) {
      // Origins follow the jitter: the penumbra swings by half its light every other frame.
      for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 12; x < 20; ++x) v[y * kSize + x] = frame % 2 ? 0.5f : (x < 16 ? 0.0f : 1.0f);
    }
    if (!r.debug.alphaTest) std::fill(v.begin(), v.end(), 0.0f);
    if (carriesState && renderedOtherFrames) v[kSize * kSize - 1] -= 0.25f;
    renderedOtherFrames |= frame != 0;
    // A seed-dependent error in the penumbra, as a real one-ray-per-pixel estimate has.
    for (uint32_t y = 0; y < kSize; ++y) v[y * kSize + 15] += 0.01f * static_cast<float>(mScenario->seeds.base % 3);
    // An error everywhere that falls as one over the rays cast, as averaging independent samples does.
    float rays = r.adaptive.enabled ? 1.0f : static_cast<float>(r.raysPerPixel);
    if (errorPerRay)
      for (float& x : v) x = x < 0.5f ? x + 0.1f / rays : x - 0.1f / rays;
    f.buffers.add("rays.0", rays);
    f.buffers.add("coverage", 1.0f);
    f.passMs["shadows"] = 1.0 + 0.01 * static_cast<double>(frame % 5);
    f.counters["rays_cast"] = kSize * kSize;
    f.counters["blas_built"] = frame == 0 ? 1 : 0;
    f.counters["blas_refit"] = 0;
    return f;
  }
  const Scenario* mScenario = nullptr;
  int begins = 0;
  int frames = 0;
  double sleepS = 0.0;
  bool carriesState = false;
  bool errorPerRay = false;  // a bias of 0.1 / rays on every pixel  // a renderer whose output depends on the frames before
  bool renderedOtherFrames = false;
};

struct Collect : ResultSink {
  void scenarioDone(const ScenarioResult& r) override { names.push_back(r.name); }
  std::vector<std::string> names;
};

// A suite of the given scenarios over the fakes' 32x32 straight edge.
inline Suite fakeSuite(const std::string& scenarios) {
  std::string text = R"({"defaults": {"resolution": [32, 32], "frames": 4, "warmup_frames": 1,
    "camera": {"eye": [0, 5, 5], "target": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, -1, 0]}],
    "geometry": [{"procedural": "straight_edge_blocker"}]}, "scenarios": [)" + scenarios + "]}";
  Diagnostics d;
  Suite s = parseSuiteText(text, "runner.json", SCENE_TEST_SUITES, d);
  EXPECT_TRUE(d.empty()) << d.str();
  return s;
}

}  // namespace sb
