// Cost gates against a store's history: Student's t to known values, the gate's three outcomes, and
// its power on synthetic nightly series with this machine's measured run-to-run noise (the figures
// and the choice they led to are in docs/harness.md, "Cost gates from history").
#include "shadowbench/harness/history_gate.h"

#include "shadowbench/harness/gates.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <random>

namespace sb {
namespace {

TEST(StudentT, QuantilesMatchTheTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 10), 2.228, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.99, 2), 6.965, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.999, 9), 4.297, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.95, 1), 6.314, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.5, 7), 0.0, 1e-6);
  EXPECT_NEAR(studentTUpperTail(2.228, 10), 0.025, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.995, 1e6), 2.5758, 1e-3) << "many degrees of freedom: the normal distribution";
}

TEST(PerGateAlpha, KeepsTheFamilyRate) {
  double a = perGateAlpha(0.01, 34);
  EXPECT_NEAR(1.0 - std::pow(1.0 - a, 34.0), 0.01, 1e-12);
  EXPECT_EQ(perGateAlpha(0.01, 1), 0.01);
}

TEST(HistoryGate, TooShortAHistoryIsSkipped) {
  HistoryComparison c = compareWithHistory({2.0, 2.1}, 9.0);
  EXPECT_EQ(c.verdict, Verdict::Skipped);
  EXPECT_NE(c.reason.find("2 comparable runs"), std::string::npos) << c.reason;
}

TEST(HistoryGate, FailsOnlyWhenBothLargeAndOutsideTheSpread) {
  std::vector<double> steady{2.00, 2.04, 1.97, 2.02, 1.99, 2.01, 2.03, 1.98, 2.00, 2.02};
  EXPECT_EQ(compareWithHistory(steady, 2.6).verdict, Verdict::Fail) << "30% slower than a 1% spread";
  EXPECT_EQ(compareWithHistory(steady, 2.1).verdict, Verdict::Pass) << "outside the spread but under the 10% minimum";
  EXPECT_EQ(compareWithHistory(steady, 1.5).verdict, Verdict::Pass) << "faster never fails";
  std::vector<double> noisy{2.0, 2.9, 1.6, 2.5, 1.8, 3.1, 2.2, 1.7, 2.6, 2.0};
  HistoryComparison c = compareWithHistory(noisy, 2.9);
  EXPECT_EQ(c.verdict, Verdict::Pass) << "35% above the median, inside what this machine does: " << c.reason;
  EXPECT_GT(c.relativeChange, 0.3);
}

TEST(BaselineValues, AReportShowsTheHistoryItsGatesComparedWith) {
  GateSpec g;
  g.name = "quality";
  g.metric = "rmse/visibility/all/light0";
  BaselineScenario h;
  h.fromHistory = true;
  h.historyRuns = 5;
  h.metrics[g.metric] = MetricValue::of(0.02);
  h.metrics["flip_mean/visibility/all/light0"] = MetricValue::of(0.1);
  h.passHistoryMs["shadows"] = {2.0, 5.0, 3.0, 4.0, 1.0};
  h.source.runId = "newest";
  std::optional<BaselineValues> v = baselineValues({g}, h);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->fromHistory);
  EXPECT_EQ(v->historyRuns, 5u);
  EXPECT_EQ(v->runId, "newest");
  EXPECT_EQ(v->passMedianMs.at("shadows"), 3.0) << "the median of the runs' lower quartiles, what the cost gate reads";
  EXPECT_EQ(v->metrics.size(), 1u) << "only what a gate reads";
  h.historyRuns = 0;
  h.passHistoryMs.clear();
  EXPECT_FALSE(baselineValues({g}, h)) << "an empty history is no baseline";
  BaselineScenario blessed;
  blessed.passes["shadows"].medianMs = 7.0;
  blessed.source.by = "ci-bot";
  v = baselineValues({g}, blessed);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->fromHistory);
  EXPECT_EQ(v->passMedianMs.at("shadows"), 7.0);
  EXPECT_EQ(v->by, "ci-bot");
}

// The power analysis. Each night's lower-quartile shadow-pass time is lognormal around the true cost
// with the run-to-run variation measured on this machine (2 cores, lavapipe; docs/harness.md): 8
// fresh processes of nightly's lights-spot at 64 frames gave a log-sd of 3.1% (translucency-layers
// 4.5%; at 16 frames 5.5% and 16.9%). A history of `runs` healthy nights, then one night, healthy or
// 20% slower.
constexpr double kMeasuredCv = 0.031;
size_t nightlyGateCount();  // every cost gate of nightly.json, each pass of each scenario: the Šidák split
size_t shadowGateCount();  // the shadow pass's gates among them
struct Power {
  double detected = 0.0;      // share of slowed nights whose gate fails
  double falseAlarms = 0.0;   // share of healthy nights on which any of the suite's gates fails
};

Power simulate(double cv, size_t runs, size_t gates, double familyAlpha, double slowdown, uint32_t seed) {
  std::mt19937_64 rng(seed);
  const double sigma = std::sqrt(std::log(1.0 + cv * cv));
  std::normal_distribution<double> noise(0.0, sigma);
  HistoryOptions o;
  o.alpha = perGateAlpha(familyAlpha, gates);
  o.minEffect = 0.10;
  auto night = [&](double cost) { return cost * std::exp(noise(rng)); };
  constexpr int kTrials = 2000;
  int detected = 0, alarms = 0;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<double> history;
    for (size_t i = 0; i < runs; ++i) history.push_back(night(2.0));
    detected += compareWithHistory(history, night(2.0 * (1.0 + slowdown)), o).verdict == Verdict::Fail;
    // A healthy night: any of the suite's gates failing is an alarm (each gate its own history).
    bool alarm = false;
    for (size_t g = 0; g < gates && !alarm; ++g) {
      std::vector<double> h;
      for (size_t i = 0; i < runs; ++i) h.push_back(night(2.0));
      alarm = compareWithHistory(h, night(2.0), o).verdict == Verdict::Fail;
    }
    alarms += alarm;
  }
  return {static_cast<double>(detected) / kTrials, static_cast<double>(alarms) / kTrials};
}

// One scenario's shadow pass 20% slower, caught by that scenario's gate alone. The Šidák split over
// every cost gate makes each stricter: with the shadow pass's 21 gates alone it is caught on at
// least 9 nights in 10; gating the other passes too (71 gates) lowers that, the price of guarding
// them (docs/harness.md gives both figures). A slowdown of every scenario's shadow pass is still
// caught on every night (the next tests).
TEST(HistoryGatePower, GatingEveryPassCostsOneScenariosShadowGateSomePower) {
  const size_t kShadowGates = shadowGateCount();
  Power alone = simulate(kMeasuredCv, kDefaultBaselineRuns, kShadowGates, kDefaultFamilyAlpha, 0.20, 1);
  Power all = simulate(kMeasuredCv, kDefaultBaselineRuns, nightlyGateCount(), kDefaultFamilyAlpha, 0.20, 1);
  std::cout << "one gate at " << 100 * kMeasuredCv << "% noise catches a 20% slowdown on " << 100 * alone.detected << "% of nights among "
            << kShadowGates << " gates, " << 100 * all.detected << "% among " << nightlyGateCount() << "\n";
  EXPECT_GE(alone.detected, 0.9);
  EXPECT_LT(all.detected, alone.detected);
  // No alarm in 20 unchanged nights: with a rate f per night, P(none in 20) = (1 - f)^20, 0.9 at f = 0.005.
  EXPECT_LE(alone.falseAlarms, 0.01) << "suite-wide false alarms per healthy night";
  EXPECT_LE(all.falseAlarms, 0.01) << "suite-wide false alarms per healthy night";
}

// The whole nightly suite, each gate with its own noise: the run-to-run log-sd of the lower-quartile
// time of each pass nightly gates, measured over 8 fresh `run suites/nightly.json` processes on this
// machine at nightly's 64 timing frames, nothing else running (docs/harness.md). The shadow pass is
// the one the suite must guard to 20%; the other passes are as noisy as 12-57% here (the G-buffer
// of sponza-sun most), so each pass's gates catch what that noise allows, and the table says what.
struct GateNoise {
  const char* scenario;
  double logSd;
};
struct PassGates {
  const char* pass;
  double threshold;  // nightly.json's minimum change for the pass
  double slowdown;   // the slowdown the pass's gates, together, catch in at least 9 of 10 nights
  std::vector<GateNoise> gates;
};
const std::vector<PassGates>& nightlyCostGates() {
  static const std::vector<PassGates> t = {
      {"shadows", 0.10, 0.20,
       {{"jitter-flicker-unjittered", 0.105}, {"jitter-flicker-reconstructed", 0.018}, {"translucency-layers", 0.029},
        {"adaptive-rays", 0.052}, {"adaptive-fixed-1", 0.073}, {"adaptive-fixed-3", 0.046}, {"penumbra-overlap-two-lights", 0.057},
        {"lights-spot", 0.039}, {"lights-point", 0.032}, {"lights-rect", 0.143}, {"alpha-foliage", 0.035},
        {"self-shadowing-far", 0.048}, {"light-sweep", 0.074}, {"camera-dolly", 0.035}, {"sponza-sun", 0.024},
        {"fox-walk", 0.029}, {"denoiser", 0.039}, {"sm-vs-rt-sun", 0.005}, {"sm-vs-rt-spot", 0.005}, {"sm-vs-rt-point", 0.005},
        {"sm-vs-rt-rect", 0.006}}},
      // Only the shadow-map scenarios render shadow maps (measured over 8 fresh runs of them alone).
      {"shadow_maps", 0.25, 0.50,
       {{"sm-vs-rt-sun", 0.010}, {"sm-vs-rt-spot", 0.017}, {"sm-vs-rt-point", 0.019}, {"sm-vs-rt-rect", 0.041}}},
      {"gbuffer", 0.25, 0.50,
       {{"jitter-flicker-unjittered", 0.136}, {"jitter-flicker-reconstructed", 0.128}, {"translucency-layers", 0.217},
        {"adaptive-rays", 0.064}, {"adaptive-fixed-1", 0.230}, {"adaptive-fixed-3", 0.068}, {"penumbra-overlap-two-lights", 0.062},
        {"lights-spot", 0.156}, {"lights-point", 0.121}, {"lights-rect", 0.211}, {"alpha-foliage", 0.146},
        {"self-shadowing-far", 0.078}, {"light-sweep", 0.264}, {"camera-dolly", 0.088}, {"sponza-sun", 0.488},
        {"fox-walk", 0.152}, {"denoiser", 0.137}, {"sm-vs-rt-sun", 0.011}, {"sm-vs-rt-spot", 0.014}, {"sm-vs-rt-point", 0.018},
        {"sm-vs-rt-rect", 0.037}}},
      // Only a jittered camera has a non-jittered G-buffer pass of its own.
      {"gbuffer_unjittered", 0.25, 1.00, {{"jitter-flicker-unjittered", 0.181}, {"camera-dolly", 0.095}}},
      {"tlas", 0.25, 1.00,
       {{"jitter-flicker-unjittered", 0.229}, {"jitter-flicker-reconstructed", 0.127}, {"translucency-layers", 0.211},
        {"adaptive-rays", 0.165}, {"adaptive-fixed-1", 0.163}, {"adaptive-fixed-3", 0.184}, {"penumbra-overlap-two-lights", 0.166},
        {"lights-spot", 0.143}, {"lights-point", 0.153}, {"lights-rect", 0.257}, {"alpha-foliage", 0.231},
        {"self-shadowing-far", 0.140}, {"light-sweep", 0.262}, {"camera-dolly", 0.123}, {"sponza-sun", 0.138},
        {"fox-walk", 0.150}, {"denoiser", 0.213}, {"sm-vs-rt-sun", 0.031}, {"sm-vs-rt-spot", 0.089}, {"sm-vs-rt-point", 0.149},
        {"sm-vs-rt-rect", 0.178}}},
      // Only fox-walk deforms its mesh, so only its frames refit a BLAS.
      {"blas", 0.25, 3.00, {{"fox-walk", 0.169}}},
      {"denoise", 0.10, 0.50, {{"denoiser", 0.054}}},
  };
  return t;
}

size_t shadowGateCount() { return nightlyCostGates().front().gates.size(); }

size_t nightlyGateCount() {
  size_t n = 0;
  for (const PassGates& p : nightlyCostGates()) n += p.gates.size();
  return n;
}

TEST(HistoryGatePower, TheTableIsNightlysCostGates) {
  std::set<std::pair<std::string, std::string>> table, suite;
  for (const PassGates& p : nightlyCostGates())
    for (const GateNoise& g : p.gates) table.insert({g.scenario, p.pass});
  Suite nightly = loadSuite(SHADOWBENCH_SUITES "/nightly.json");
  for (const Scenario& s : nightly.scenarios)
    for (const GateSpec& g : s.gates) {
      if (g.metric != "pass_ms" || g.comparison != Comparison::Baseline) continue;
      suite.insert({s.name, g.pass});
      const auto p = std::find_if(nightlyCostGates().begin(), nightlyCostGates().end(), [&](const PassGates& x) { return x.pass == g.pass; });
      ASSERT_NE(p, nightlyCostGates().end()) << s.name << " gates pass " << g.pass;
      EXPECT_EQ(g.threshold, p->threshold) << s.name << " " << g.name;
    }
  EXPECT_EQ(table, suite) << "a gate added to nightly.json needs its measured noise here, and one removed must leave";
  EXPECT_EQ(costGateCount({nightly}), nightlyGateCount());
}

// One night on which a pass is `slowdown` slower in every scenario that runs it (a slower shader or
// build is slower everywhere), and one healthy night; every gate with its own history.
TEST(HistoryGatePower, EachPassIsGuardedToItsSlowdownWithoutFalseAlarms) {
  const size_t gates = nightlyGateCount();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  HistoryOptions o;
  o.alpha = perGateAlpha(kDefaultFamilyAlpha, gates);
  constexpr int kTrials = 2000;
  auto fails = [&](double sigma, double threshold, double slowdown) {
    auto night = [&](double cost) { return cost * std::exp(sigma * unit(rng)); };
    std::vector<double> history;
    for (size_t i = 0; i < kDefaultBaselineRuns; ++i) history.push_back(night(4.0));
    HistoryOptions g = o;
    g.minEffect = threshold;
    return compareWithHistory(history, night(4.0 * (1.0 + slowdown)), g).verdict == Verdict::Fail;
  };
  for (const PassGates& p : nightlyCostGates()) {
    int caught = 0;
    for (int t = 0; t < kTrials; ++t) {
      bool any = false;
      for (const GateNoise& g : p.gates) any |= fails(g.logSd, p.threshold, p.slowdown);
      caught += any;
    }
    std::cout << p.pass << ": " << p.gates.size() << " gates catch a " << 100.0 * p.slowdown << "% slowdown in " << 100.0 * caught / kTrials
              << "% of nights\n";
    EXPECT_GE(static_cast<double>(caught) / kTrials, 0.9) << p.pass;
  }
  int alarms = 0;
  for (int t = 0; t < kTrials; ++t) {
    bool any = false;
    for (const PassGates& p : nightlyCostGates())
      for (const GateNoise& g : p.gates) any |= fails(g.logSd, p.threshold, 0.0);
    alarms += any;
  }
  std::cout << "false alarms on " << 100.0 * alarms / kTrials << "% of healthy nights, over " << gates << " gates\n";
  EXPECT_LE(static_cast<double>(alarms) / kTrials, 0.01) << "no alarm in 20 unchanged nights needs (1 - f)^20 >= 0.9";
}

TEST(HistoryGatePower, ATenNightHistoryIsTooShortForIt) {
  Power p = simulate(kMeasuredCv, 10, nightlyGateCount(), kDefaultFamilyAlpha, 0.20, 2);
  EXPECT_LT(p.detected, 0.85) << "why the default history is 20 runs, not 10";
}

}  // namespace
}  // namespace sb
