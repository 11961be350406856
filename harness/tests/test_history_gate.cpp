// Cost gates against a store's history: Student's t to known values, the gate's three outcomes, and
// its power on synthetic nightly series with this machine's measured run-to-run noise (the figures
// and the choice they led to are in docs/harness.md, "Cost gates from history").
#include "shadowbench/harness/history_gate.h"

#include <gtest/gtest.h>

#include <cmath>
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

// The power analysis. Each night's lower-quartile shadow-pass time is lognormal around the true cost
// with the run-to-run variation measured on this machine (2 cores, lavapipe; docs/harness.md): 8
// fresh processes of nightly's lights-spot at 64 frames gave a log-sd of 3.1% (translucency-layers
// 4.5%; at 16 frames 5.5% and 16.9%). A history of `runs` healthy nights, then one night, healthy or
// 20% slower.
constexpr double kMeasuredCv = 0.031;
constexpr size_t kNightlyShadowGates = 17;  // nightly's cost_gates: the shadow pass of each scenario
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

TEST(HistoryGatePower, TheDefaultsCatchATwentyPercentSlowdownWithoutFalseAlarms) {
  Power p = simulate(kMeasuredCv, kDefaultBaselineRuns, kNightlyShadowGates, kDefaultFamilyAlpha, 0.20, 1);
  EXPECT_GE(p.detected, 0.9) << "detection of a 20% slowdown";
  // No alarm in 20 unchanged nights: with a rate f per night, P(none in 20) = (1 - f)^20, 0.9 at f = 0.005.
  EXPECT_LE(p.falseAlarms, 0.01) << "suite-wide false alarms per healthy night";
}

// The whole nightly suite, each scenario with its own noise: the run-to-run log-sd of its
// lower-quartile shadow-pass time, measured over 8 fresh `run suites/nightly.json` processes on
// this machine at nightly's 64 timing frames, nothing else running (docs/harness.md). A night whose
// shadow pass is 20% slower everywhere is caught when any of the 17 gates fails.
constexpr std::pair<const char*, double> kNightlyLogSd[] = {
    {"jitter-flicker-unjittered", 0.105}, {"jitter-flicker-reconstructed", 0.018}, {"translucency-layers", 0.029},
    {"adaptive-rays", 0.052}, {"adaptive-fixed-1", 0.074}, {"adaptive-fixed-3", 0.046}, {"penumbra-overlap-two-lights", 0.057},
    {"lights-spot", 0.039}, {"lights-point", 0.033}, {"lights-rect", 0.143}, {"alpha-foliage", 0.035},
    {"self-shadowing-far", 0.048}, {"light-sweep", 0.074}, {"camera-dolly", 0.035}, {"sponza-sun", 0.024},
    {"fox-walk", 0.028}, {"denoiser", 0.040}};

TEST(HistoryGatePower, TheNightlySuiteCatchesATwentyPercentSlowdownAtItsMeasuredNoise) {
  constexpr size_t kGates = std::size(kNightlyLogSd);
  static_assert(kGates == kNightlyShadowGates);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  HistoryOptions o;
  o.alpha = perGateAlpha(kDefaultFamilyAlpha, kGates);
  o.minEffect = 0.10;
  constexpr int kTrials = 2000;
  std::vector<int> caughtBy(kGates, 0);
  int caught = 0, alarms = 0;
  for (int t = 0; t < kTrials; ++t) {
    bool anySlow = false, anyHealthy = false;
    for (size_t g = 0; g < kGates; ++g) {
      const double sigma = kNightlyLogSd[g].second;
      auto night = [&](double cost) { return cost * std::exp(sigma * unit(rng)); };
      std::vector<double> history;
      for (size_t i = 0; i < kDefaultBaselineRuns; ++i) history.push_back(night(4.0));
      bool slow = compareWithHistory(history, night(4.0 * 1.2), o).verdict == Verdict::Fail;
      caughtBy[g] += slow;
      anySlow |= slow;
      anyHealthy |= compareWithHistory(history, night(4.0), o).verdict == Verdict::Fail;
    }
    caught += anySlow;
    alarms += anyHealthy;
  }
  for (size_t g = 0; g < kGates; ++g)
    std::cout << kNightlyLogSd[g].first << ": log-sd " << kNightlyLogSd[g].second << ", its gate catches " << 100.0 * caughtBy[g] / kTrials
              << "% of slowed nights\n";
  std::cout << "the suite catches " << 100.0 * caught / kTrials << "% of slowed nights; false alarms on " << 100.0 * alarms / kTrials
            << "% of healthy nights\n";
  EXPECT_GE(static_cast<double>(caught) / kTrials, 0.9);
  EXPECT_LE(static_cast<double>(alarms) / kTrials, 0.01);
}

TEST(HistoryGatePower, ATenNightHistoryIsTooShortForIt) {
  Power p = simulate(kMeasuredCv, 10, kNightlyShadowGates, kDefaultFamilyAlpha, 0.20, 2);
  EXPECT_LT(p.detected, 0.85) << "why the default history is 20 runs, not 10";
}

}  // namespace
}  // namespace sb
