// counter_mismatch: each identity between the renderer's counters and its buffers, broken one at a
// time on a frame whose every count is known, and the gate that reads it.
#include "fake_engines.h"
#include "shadowbench/harness/counter_accounting.h"
#include "shadowbench/harness/gates.h"
#include "shadowbench/harness/measure.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

Scenario scenario(const std::string& renderer = "{}") {
  return fakeSuite(R"({"name": "counters", "description": "d", "renderer": )" + renderer + "}").scenarios.at(0);
}

// 10 pixels: 2 background, 3 skipped (faces away 1, out of range 2), 5 casting. Without adaptive
// sampling each casting pixel asks `perPixel` samples; the last one asks two more (a phase 2).
RenderedFrame frame(double perPixel = 1.0, double extra = 0.0) {
  RenderedFrame f;
  f.buffers = ChannelImage(10, 1);
  f.buffers.add(std::string(kCoverageChannel)) = {0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
  std::vector<float> rays(10, 0.0f);
  for (size_t p = 5; p < 10; ++p) rays[p] = static_cast<float>(perPixel);
  rays[9] += static_cast<float>(extra);
  f.buffers.add(channelName(LightChannel::Rays, 0)) = rays;
  const double asked = 5 * perPixel + extra;
  f.counters = {{"rays_cast", asked - 1}, {"rays_cast.light0", asked - 1}, {"samples_below_horizon.light0", 1},
                {skipCounterName("faces_away", 0), 1}, {skipCounterName("out_of_range", 0), 2},
                {skipCounterName("outside_cone", 0), 0}, {"rays_retraced", 0}};
  return f;
}

double share(const Scenario& s, const RenderedFrame& f) { return counterMismatch(s, f).value().share; }

TEST(CounterAccounting, ACountThatMatchesItsBuffersIsZero) {
  EXPECT_EQ(share(scenario(), frame()), 0.0);
  EXPECT_EQ(share(scenario(R"({"rays_per_pixel": 4})"), frame(4)), 0.0);
  EXPECT_EQ(share(scenario(R"({"adaptive": {"enabled": true}})"), frame(1, 2)), 0.0);
  EXPECT_TRUE(counterMismatch(scenario(), frame())->what.empty());
}

TEST(CounterAccounting, SamplesBelowTheHorizonCountedWrongShow) {
  RenderedFrame f = frame(4);
  f.counters["samples_below_horizon.light0"] = 3;  // 2 samples too many of 20 asked
  const CounterMismatch c = counterMismatch(scenario(R"({"rays_per_pixel": 4})"), f).value();
  EXPECT_DOUBLE_EQ(c.share, 2.0 / 20.0);
  EXPECT_NE(c.what.find("samples_below_horizon.light0"), std::string::npos) << c.what;
}

TEST(CounterAccounting, ASkippedPixelNotCountedShows) {
  RenderedFrame f = frame();
  f.counters[skipCounterName("out_of_range", 0)] = 1;  // 1 of 8 covered pixels unaccounted for
  EXPECT_DOUBLE_EQ(share(scenario(), f), 1.0 / 8.0);
}

TEST(CounterAccounting, RaysAddedToTheWrongTotalShow) {
  RenderedFrame f = frame();
  f.counters["rays_cast"] = 8;  // the lights' counters say 4
  EXPECT_DOUBLE_EQ(share(scenario(), f), 4.0 / 4.0);
  f = frame();
  f.counters["rays_cast.light0"] = 5;  // and the total 4; the channel asked 5 with 1 below the horizon
  EXPECT_GT(share(scenario(), f), 0.0);
}

TEST(CounterAccounting, RetracesAreHeldToTheRetraceSetting) {
  RenderedFrame f = frame();
  f.counters["rays_retraced"] = 2;  // retrace 0: none at all
  EXPECT_GT(share(scenario(), f), 0.0);
  const Scenario s = scenario(R"({"debug": {"retrace": 1.5}})");
  f.counters["rays_retraced"] = 4;  // 4 rays cast: between 4 and 8 retraces
  EXPECT_EQ(share(s, f), 0.0);
  f.counters["rays_retraced"] = 8;
  EXPECT_EQ(share(s, f), 0.0);
  f.counters["rays_retraced"] = 12;
  EXPECT_DOUBLE_EQ(share(s, f), 4.0 / 8.0);
  f.counters["rays_retraced"] = 2;
  EXPECT_DOUBLE_EQ(share(s, f), 2.0 / 4.0);
}

TEST(CounterAccounting, ALightWithoutItsCountersIsAMismatchAndAnEngineWithoutCountersHasNone) {
  RenderedFrame f = frame();
  f.counters.erase("samples_below_horizon.light0");
  EXPECT_GE(share(scenario(), f), 1.0);
  f.counters.clear();
  EXPECT_FALSE(counterMismatch(scenario(), f).has_value());
}

TEST(CounterAccounting, TheGateFailsOnTheWorstFrameAndNamesTheIdentity) {
  Scenario s = fakeSuite(R"({"name": "counters", "description": "d",
    "gates": [{"name": "counters", "metric": "counter_mismatch", "comparison": "<=", "threshold": 0}]})").scenarios.at(0);
  Measurements m;
  m.frames = {frame(), frame()};
  std::vector<GateResult> healthy = evaluateGates(s, s.gates, measure(s, m), passStats(m), std::nullopt);
  ASSERT_EQ(healthy.size(), 1u);
  EXPECT_EQ(healthy[0].verdict, Verdict::Pass) << healthy[0].reason;
  m.frames[1].counters["samples_below_horizon.light0"] = 0;
  std::vector<GateResult> broken = evaluateGates(s, s.gates, measure(s, m), passStats(m), std::nullopt);
  EXPECT_EQ(broken[0].verdict, Verdict::Fail);
  EXPECT_NE(broken[0].reason.find("samples_below_horizon.light0"), std::string::npos) << broken[0].reason;
}

}  // namespace
}  // namespace sb
