// evaluateGates on metric maps written out by hand: a versus gate's value is its two buffers'
// difference per light, the worst light decides (and reports itself even when every light passes), and a missing value makes it inconclusive with the
// missing key's reason, never a pass.
#include "shadowbench/harness/gates.h"
#include "shadowbench/harness/measure.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

Scenario twoLights() {
  Scenario s;
  s.lights.resize(2);
  return s;
}

GateSpec raysBeatMaps(double margin) {
  GateSpec g;
  g.name = "rays-beat-maps";
  g.metric = "rmse";
  g.buffer = BufferName::Accumulated;
  g.versus = BufferName::Shadowmap;
  g.region = Region::Penumbra;
  g.comparison = Comparison::LessEqual;
  g.threshold = -margin;
  return g;
}

TEST(Gates, VersusJudgesTheDifferenceOfTheTwoBuffersAndTheWorstLight) {
  MetricMap m;
  m["rmse/accumulated/penumbra/light0"] = MetricValue::of(0.05);
  m["rmse/shadowmap/penumbra/light0"] = MetricValue::of(0.20);
  m["rmse/accumulated/penumbra/light1"] = MetricValue::of(0.10);
  m["rmse/shadowmap/penumbra/light1"] = MetricValue::of(0.13);
  Scenario s = twoLights();
  GateResult wide = evaluateGates(s, {raysBeatMaps(0.02)}, m, {}, std::nullopt).at(0);
  EXPECT_EQ(wide.verdict, Verdict::Pass) << wide.reason;
  GateResult strict = evaluateGates(s, {raysBeatMaps(0.05)}, m, {}, std::nullopt).at(0);
  EXPECT_EQ(strict.verdict, Verdict::Fail);
  ASSERT_TRUE(strict.value.value);
  EXPECT_NEAR(*strict.value.value, 0.10 - 0.13, 1e-12);  // light 1, where the rays win by less
  EXPECT_EQ(strict.metric, "rmse/accumulated/penumbra/light1 - rmse/shadowmap/penumbra/light1");
  EXPECT_NE(strict.reason.find("rmse/accumulated/penumbra/light1 - rmse/shadowmap/penumbra/light1 = -0.03"), std::string::npos) << strict.reason;
}

// A passing gate over every light reports the light nearest its threshold: the one calibrate must
// place the threshold above, and the one a report reader needs to see.
TEST(Gates, APassingGateReportsTheLightNearestFailing) {
  MetricMap m;
  m["rmse/visibility/penumbra/light0"] = MetricValue::of(0.10);
  m["rmse/visibility/penumbra/light1"] = MetricValue::of(0.25);
  Scenario s = twoLights();
  GateSpec below;
  below.name = "penumbra";
  below.metric = "rmse";
  below.region = Region::Penumbra;
  below.threshold = 0.4;
  GateResult r = evaluateGates(s, {below}, m, {}, std::nullopt).at(0);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.metric, "rmse/visibility/penumbra/light1");
  GateSpec above = below;
  above.comparison = Comparison::GreaterEqual;
  above.threshold = 0.05;
  r = evaluateGates(s, {above}, m, {}, std::nullopt).at(0);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.metric, "rmse/visibility/penumbra/light0");
}

TEST(Gates, VersusWithoutEitherValueIsInconclusiveWithItsReason) {
  Scenario s = twoLights();
  s.lights.resize(1);
  MetricMap m;
  m["rmse/accumulated/penumbra/light0"] = MetricValue::of(0.05);
  m["rmse/shadowmap/penumbra/light0"] = MetricValue::none("the penumbra has fewer than 64 pixels");
  GateResult r = evaluateGates(s, {raysBeatMaps(0.02)}, m, {}, std::nullopt).at(0);
  EXPECT_EQ(r.verdict, Verdict::Inconclusive);
  EXPECT_NE(r.reason.find("fewer than 64 pixels"), std::string::npos) << r.reason;
  m.erase("rmse/shadowmap/penumbra/light0");
  r = evaluateGates(s, {raysBeatMaps(0.02)}, m, {}, std::nullopt).at(0);
  EXPECT_EQ(r.verdict, Verdict::Inconclusive);
  EXPECT_NE(r.reason.find("did not measure rmse/shadowmap/penumbra/light0"), std::string::npos) << r.reason;
}

TEST(Gates, AVersusGateWantsBothBuffersMeasured) {
  Scenario s = twoLights();
  s.lights.resize(1);
  std::vector<std::string> keys = gateMetricKeys(s, {raysBeatMaps(0.02)});
  EXPECT_EQ(keys, (std::vector<std::string>{"rmse/shadowmap/penumbra/light0", "rmse/accumulated/penumbra/light0"}));
}

}  // namespace
}  // namespace sb
