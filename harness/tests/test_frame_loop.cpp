// The harness's frame loop: the CPU-side defects it applies around the renderer (history_weight,
// delay_ms), with a renderer whose every frame is known, and rays per casting pixel.
#include "fake_engines.h"
#include "shadowbench/harness/frame_loop.h"

#include <gtest/gtest.h>

#include <chrono>

namespace sb {
namespace {

// Frame k's visibility is k + 1 + p / 1000 at pixel p; its denoised buffer is 2 (k + 1); one pass.
class CountingRenderer : public RendererEngine {
 public:
  EngineDevice device() const override { return {"counting", "fake", "1", ""}; }
  void begin(const Scenario&, const Scene&) override { ++begins; }
  RenderedFrame render(uint32_t frame) override {
    RenderedFrame f;
    f.buffers = ChannelImage(4, 2);
    std::vector<float>& v = f.buffers.add("V.0");
    for (size_t p = 0; p < v.size(); ++p) v[p] = static_cast<float>(frame + 1) + static_cast<float>(p) / 1000.0f;
    f.buffers.add("denoised.0", 2.0f * static_cast<float>(frame + 1));
    f.passMs["shadows"] = 1.0;
    return f;
  }
  int begins = 0;
};

Scenario scenario(const std::string& renderer) {
  return fakeSuite(R"({"name": "loop", "description": "d", "warmup_frames": 2, "renderer": )" + renderer + "}").scenarios.at(0);
}

float v(const RenderedFrame& f, size_t p) { return f.buffers.at("V.0")[p]; }

TEST(FrameLoop, HistoryWeightBlendsThePreviousFrameIn) {
  CountingRenderer r;
  Scenario s = scenario(R"({"debug": {"history_weight": 0.25}})");
  FrameLoop loop(r, s, Scene{});
  EXPECT_EQ(r.begins, 1);
  ASSERT_TRUE(loop.warmUp());
  RenderedFrame f0 = loop.render(0), f1 = loop.render(1), f2 = loop.render(2);
  for (size_t p = 0; p < 8; ++p) {
    const float a0 = 1 + p / 1000.0f, a1 = 2 + p / 1000.0f, a2 = 3 + p / 1000.0f;
    EXPECT_FLOAT_EQ(v(f0, p), a0) << "frame 0 has no history, the warm-up frames' included";
    EXPECT_FLOAT_EQ(v(f1, p), 0.75f * a1 + 0.25f * v(f0, p));
    EXPECT_FLOAT_EQ(v(f2, p), 0.75f * a2 + 0.25f * v(f1, p)) << "a moving average: the blended frame is the history";
  }
  EXPECT_EQ(f2.buffers.at("denoised.0")[0], 6.0f) << "the denoiser filtered the unblended visibility: its buffer stays";
  EXPECT_FLOAT_EQ(v(loop.render(0), 3), 1.003f) << "frame 0 starts the history again";
}

TEST(FrameLoop, WithoutDefectsFramesAreTheRenderersOwn) {
  CountingRenderer r;
  Scenario s = scenario("{}");
  FrameLoop loop(r, s, Scene{});
  loop.render(0);
  RenderedFrame f1 = loop.render(1);
  EXPECT_FLOAT_EQ(v(f1, 5), 2.005f);
  EXPECT_EQ(f1.passMs.at("shadows"), 1.0);
}

TEST(FrameLoop, DelayIsASleepAddedToThePassTime) {
  CountingRenderer r;
  Scenario s = scenario(R"({"debug": {"delay_ms": {"shadows": 30, "gbuffer": 5}}})");
  FrameLoop loop(r, s, Scene{});
  const auto start = std::chrono::steady_clock::now();
  RenderedFrame f = loop.render(0);
  const std::map<std::string, double> timing = loop.renderForTiming(1);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(f.passMs.at("shadows"), 31.0);
  EXPECT_EQ(f.passMs.at("gbuffer"), 5.0) << "a delay on a pass the renderer did not time still adds its time";
  EXPECT_EQ(timing.at("shadows"), 31.0) << "timing-only frames are delayed too";
  EXPECT_GE(ms, 70.0) << "the delay is spent, not only reported";
}

TEST(FrameLoop, WarmUpWithoutWarmUpFramesRendersNothing) {
  CountingRenderer r;
  Scenario s = fakeSuite(R"({"name": "cold", "description": "d", "warmup_frames": 0})").scenarios.at(0);
  FrameLoop loop(r, s, Scene{});
  EXPECT_FALSE(loop.warmUp());
}

TEST(FrameLoop, RaysPerCastingPixelCountsOnlyPixelsThatCast) {
  RenderedFrame a, b;
  a.buffers = ChannelImage(2, 2);
  a.buffers.add("rays.0") = {0, 1, 3, 0};
  a.buffers.add("rays.1") = {2, 0, 0, 0};
  b.buffers = ChannelImage(2, 2);
  b.buffers.add("rays.0") = {0, 0, 0, 6};
  EXPECT_DOUBLE_EQ(*raysPerCastingPixel({&a}, 2), 2.0);         // (1 + 3 + 2) / 3
  EXPECT_DOUBLE_EQ(*raysPerCastingPixel({&a, &b}, 1), 10.0 / 3);  // light 0 of both frames
  b.buffers.at("rays.0") = {0, 0, 0, 0};
  EXPECT_FALSE(raysPerCastingPixel({&b}, 1));
}

}  // namespace
}  // namespace sb
