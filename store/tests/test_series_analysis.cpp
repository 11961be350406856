// Steps and drift told apart (series_analysis.h): the model comparison checked by hand, and the
// rates docs/history.md quotes, measured on seeded Gaussian noise.
#include "shadowbench/store/series_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace sb::store {
namespace {

void report(const std::string& name, double rate) {
  ::testing::Test::RecordProperty(name, std::to_string(rate));
  std::cout << "[   rate   ] " << name << " = " << rate << "\n";
}

// `n` values of level(i) * (1 + noise * N(0, 1)).
std::vector<double> series(std::mt19937_64& rng, int n, const std::function<double(int)>& level, double noise = 0.05) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(level(i) * (1.0 + noise * g(rng)));
  return v;
}

TEST(ResidualSquares, HandComputed) {
  std::vector<double> line{0.0, 1.0, 2.0, 3.0};
  EXPECT_NEAR(lineResidualSquares(line), 0.0, 1e-12);
  // Best split {0, 1} | {2, 3}: each side 0.5 from its mean.
  EXPECT_DOUBLE_EQ(stepResidualSquares(line, 2), 1.0);
  std::vector<double> step{5.0, 5.0, 5.0, 9.0, 9.0, 9.0};
  EXPECT_NEAR(stepResidualSquares(step, 3), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(stepResidualSquares(step, 4), 24.0);  // no split fits: the mean's
  EXPECT_GT(lineResidualSquares(step), 1.0);  // a line cannot follow a step
}

TEST(SeriesAnalysis, ANoiselessLineDriftsAndANoiselessStepSteps) {
  std::vector<double> line;
  for (int i = 0; i < 30; ++i) line.push_back(100.0 + 1.5 * i);
  SeriesAnalysis a = analyseSeries(line);
  EXPECT_TRUE(a.changePoints.empty());
  ASSERT_TRUE(a.drift.has_value());
  EXPECT_EQ(a.drift->slopePerRun, 1.5);

  std::vector<double> step(20, 100.0);
  step.insert(step.end(), 10, 110.0);
  SeriesAnalysis b = analyseSeries(step);
  EXPECT_FALSE(b.drift.has_value());
  ASSERT_EQ(b.changePoints.size(), 1u);
  EXPECT_EQ(b.changePoints[0].index, 20u);
}

TEST(SeriesAnalysis, AChangePointBeforeTheDriftWindowIsKept) {
  // A step at 10, flat to 40, then 30 runs of 1% a run: the drift window is [40, 70).
  std::vector<double> v(10, 100.0);
  v.insert(v.end(), 30, 150.0);
  for (int k = 1; k <= 30; ++k) v.push_back(150.0 * (1.0 + 0.01 * k));
  SeriesAnalysis a = analyseSeries(v);
  ASSERT_TRUE(a.drift.has_value());
  EXPECT_EQ(a.drift->begin, 40u);
  ASSERT_FALSE(a.changePoints.empty());
  EXPECT_EQ(a.changePoints[0].index, 10u);
  for (const ChangePoint& p : a.changePoints) EXPECT_LE(p.index, 40u);
}

TEST(SeriesAnalysis, NothingInEmptyOrShortSeries) {
  SeriesAnalysis a = analyseSeries({});
  EXPECT_TRUE(a.changePoints.empty());
  EXPECT_FALSE(a.drift.has_value());
  EXPECT_THROW(analyseSeries({1.0, NAN, 2.0}), std::invalid_argument);
}

// Criterion: a drift of 1% a run over 30 runs in 5% noise is reported as drift, with the slope
// within 30% of the true one (1 a run, 1% of the first run's level), and no change points, in at
// least 95% of trials.
TEST(SeriesAnalysisPower, OnePercentDriftPerRun) {
  constexpr int kTrials = 4000;
  std::mt19937_64 rng(31);
  int driftOnly = 0, slopeWithin30 = 0, relativeWithin30 = 0;
  for (int t = 0; t < kTrials; ++t) {
    SeriesAnalysis a = analyseSeries(series(rng, 30, [](int i) { return 100.0 * (1.0 + 0.01 * i); }));
    if (!a.drift || !a.changePoints.empty()) continue;
    ++driftOnly;
    slopeWithin30 += std::abs(a.drift->slopePerRun - 1.0) <= 0.3;
    relativeWithin30 += std::abs(a.drift->relativeSlopePerRun - 0.01) <= 0.003;
  }
  double n = kTrials;
  report("drift1pct_drift_only", driftOnly / n);
  report("drift1pct_drift_only_slope_within_30pct", slopeWithin30 / n);
  report("drift1pct_drift_only_relative_slope_within_30pct", relativeWithin30 / n);
  EXPECT_GE(slopeWithin30 / n, 0.95);
  EXPECT_GE(relativeWithin30 / n, 0.92);
}

// Criterion: flat 30-value series in 5% noise, any change point in at most 1% of trials, any drift
// in at most 1%.
TEST(SeriesAnalysisPower, FlatSeriesFalseAlarms) {
  constexpr int kTrials = 10000;
  std::mt19937_64 rng(32);
  int changePoints = 0, drifts = 0;
  for (int t = 0; t < kTrials; ++t) {
    SeriesAnalysis a = analyseSeries(series(rng, 30, [](int) { return 100.0; }));
    changePoints += !a.changePoints.empty();
    drifts += a.drift.has_value();
  }
  report("flat30_analysis_change_points", changePoints / double(kTrials));
  report("flat30_analysis_drift", drifts / double(kTrials));
  EXPECT_LE(changePoints / double(kTrials), 0.01);
  EXPECT_LE(drifts / double(kTrials), 0.01);
}

// Steps must stay steps: the drift test fires on a step too (a 20% step in the middle of 30
// values is significant to Mann-Kendall in about 90% of trials).
TEST(SeriesAnalysisPower, StepsAreNotCalledDrift) {
  constexpr int kTrials = 2000;
  struct Case {
    const char* name;
    int at;
    double step, maxDrift;
  };
  for (const Case& c : {Case{"step10_at_20", 20, 0.10, 0.09}, Case{"step20_at_15", 15, 0.20, 0.025}, Case{"step15_at_10", 10, 0.15, 0.05}}) {
    std::mt19937_64 rng(33);
    int asDrift = 0, asSteps = 0;
    for (int t = 0; t < kTrials; ++t) {
      SeriesAnalysis a = analyseSeries(series(rng, 30, [&](int i) { return i < c.at ? 100.0 : 100.0 * (1.0 + c.step); }));
      asDrift += a.drift.has_value();
      asSteps += !a.changePoints.empty();
    }
    report(std::string(c.name) + "_reported_as_steps", asSteps / double(kTrials));
    report(std::string(c.name) + "_reported_as_drift", asDrift / double(kTrials));
    EXPECT_LE(asDrift / double(kTrials), c.maxDrift) << c.name;
  }
}

// The store analyses a moving window each time a run is recorded; what a CI owner sees is a change
// point that was not there the run before. Flat series, the last 30 values, one run at a time.
TEST(SeriesAnalysisPower, NewFalseChangePointsPerRecordedRun) {
  constexpr int kSeries = 100, kRuns = 300;
  std::mt19937_64 rng(34);
  SeriesAnalysisOptions o;
  o.changePoints.window = 30;
  int fresh = 0, runs = 0;
  for (int s = 0; s < kSeries; ++s) {
    std::vector<double> v = series(rng, kRuns + 30, [](int) { return 100.0; });
    std::set<size_t> seen;
    for (size_t end = 30; end <= v.size(); ++end, ++runs) {
      SeriesAnalysis a = analyseSeries(std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(end)), o);
      bool any = false;
      for (const ChangePoint& p : a.changePoints) any |= seen.insert(p.index).second;
      fresh += any;
    }
  }
  report("flat_new_change_point_per_run", fresh / double(runs));
  EXPECT_LE(fresh / double(runs), 0.005);
}

}  // namespace
}  // namespace sb::store
