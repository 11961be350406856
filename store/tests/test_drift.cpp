// Drift (drift.h): Mann-Kendall and Theil-Sen checked by hand, the edge cases, and the false-alarm
// rate docs/history.md quotes, measured on seeded Gaussian noise.
#include "shadowbench/store/drift.h"
#include "shadowbench/store/store.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace sb::store {
namespace {

void report(const std::string& name, double rate) {
  ::testing::Test::RecordProperty(name, std::to_string(rate));
  std::cout << "[   rate   ] " << name << " = " << rate << "\n";
}

TEST(MannKendall, HandComputedWithTies) {
  // {1, 2, 2, 3, 1}: the signs from each value onwards sum to 3, 0, 0, -1, so S = 2. Ties: two 1s
  // and two 2s, each taking 2 * 1 * 9 from n (n - 1)(2n + 5) = 300: variance (300 - 36) / 18.
  std::vector<double> v{1.0, 2.0, 2.0, 3.0, 1.0};
  MannKendall mk = mannKendall(v);
  EXPECT_EQ(mk.s, 2.0);
  EXPECT_DOUBLE_EQ(mk.variance, 264.0 / 18.0);
  EXPECT_DOUBLE_EQ(mk.z, 1.0 / std::sqrt(264.0 / 18.0));
  EXPECT_NEAR(mk.pValue, 0.7940, 1e-4);
  EXPECT_DOUBLE_EQ(mk.tau, 0.2);
}

TEST(MannKendall, StrictlyIncreasing) {
  std::vector<double> v;
  for (int i = 0; i < 10; ++i) v.push_back(i * i);
  MannKendall mk = mannKendall(v);
  EXPECT_EQ(mk.s, 45.0);
  EXPECT_DOUBLE_EQ(mk.variance, 125.0);  // 10 * 9 * 25 / 18
  EXPECT_DOUBLE_EQ(mk.z, 44.0 / std::sqrt(125.0));
  EXPECT_NEAR(mk.pValue, 8.30e-5, 0.02e-5);
  EXPECT_EQ(mk.tau, 1.0);
}

TEST(MannKendall, ConstantAndTinySeriesHaveNoTrend) {
  MannKendall mk = mannKendall(std::vector<double>(8, 2.5));
  EXPECT_EQ(mk.s, 0.0);
  EXPECT_EQ(mk.variance, 0.0);
  EXPECT_EQ(mk.pValue, 1.0);
  EXPECT_EQ(mannKendall(std::vector<double>{1.0}).pValue, 1.0);
  EXPECT_EQ(mannKendall(std::vector<double>{}).pValue, 1.0);
}

TEST(TheilSen, SlopeOfAnExactLineAndOneOutlier) {
  std::vector<double> v;
  for (int i = 0; i < 10; ++i) v.push_back(3.0 + 0.5 * i);
  EXPECT_EQ(theilSenSlope(v), 0.5);
  EXPECT_EQ(theilSenIntercept(v, 0.5), 3.0);
  v[7] = 1000.0;  // 36 of the 45 pairwise slopes do not involve it, and they are all 0.5
  EXPECT_EQ(theilSenSlope(v), 0.5);
  EXPECT_EQ(theilSenIntercept(v, 0.5), 3.0);
  EXPECT_EQ(theilSenSlope(std::vector<double>{4.0}), 0.0);
}

TEST(Drift, FoundOnANoiselessLineOverTheWindow) {
  std::vector<double> v;
  for (int i = 0; i < 50; ++i) v.push_back(200.0 + 2.0 * i);
  std::optional<Drift> d = findDrift(v);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->begin, 20u);  // the last 30 values
  EXPECT_EQ(d->end, 50u);
  EXPECT_EQ(d->slopePerRun, 2.0);
  EXPECT_EQ(d->intercept, 240.0);
  EXPECT_DOUBLE_EQ(d->relativeSlopePerRun, 2.0 / 240.0);
  EXPECT_EQ(d->tau, 1.0);
  EXPECT_LT(d->pValue, 1e-6);
}

TEST(Drift, NoneWhenFlatShortOrTooGentle) {
  EXPECT_FALSE(findDrift(std::vector<double>(30, 7.0)).has_value());
  EXPECT_FALSE(findDrift({}).has_value());
  std::vector<double> shortLine{1, 2, 3, 4, 5, 6, 7, 8, 9};  // kMinDriftValues - 1
  EXPECT_FALSE(findDrift(shortLine).has_value());
  std::vector<double> gentle;  // significant (no noise) but 0.1% per run
  for (int i = 0; i < 30; ++i) gentle.push_back(100.0 + 0.1 * i);
  EXPECT_FALSE(findDrift(gentle).has_value());
  DriftOptions o;
  o.minRelativeSlope = 0.0005;
  EXPECT_TRUE(findDrift(gentle, o).has_value());
}

TEST(Drift, RefusesNonFiniteValuesNamingTheIndex) {
  std::vector<double> v(40, 1.0);
  v[33] = std::numeric_limits<double>::quiet_NaN();
  try {
    findDrift(v);
    FAIL() << "a NaN was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("value 33 of the series is NaN"), std::string::npos) << e.what();
  }
  v[33] = 1.0;
  v[2] = std::numeric_limits<double>::infinity();  // outside the window of 30
  EXPECT_NO_THROW(findDrift(v));
  DriftOptions o;
  o.alpha = 2.0;
  EXPECT_THROW(findDrift(v, o), std::invalid_argument);
}

// The share of 30-value series in 5% multiplicative noise, rising `slopePerRun` (relative) a run,
// in which a drift is found.
double driftFound(double slopePerRun, int trials, uint64_t seed, const DriftOptions& o = {}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  int found = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> v;
    for (int i = 0; i < 30; ++i) v.push_back(100.0 * (1.0 + slopePerRun * i) * (1.0 + 0.05 * n(rng)));
    found += findDrift(v, o).has_value();
  }
  return found / double(trials);
}

// Criterion: flat 30-value series in 5% noise, any drift in at most 1% of trials.
TEST(DriftPower, FlatSeriesFalseAlarms) {
  const double rate = driftFound(0.0, 10000, 77);
  report("flat30_false_drift", rate);
  EXPECT_LE(rate, 0.01);
}

TEST(DriftPower, HalfAPercentPerRun) {
  const double rate = driftFound(0.005, 2000, 78);
  report("drift0.5pct_found", rate);
  EXPECT_GE(rate, 0.60);
}

// The store's stricter drift level (store.h): over ~200 series a run, false drifts must stay rare,
// and a drift of 1% a run over 30 runs must still be found.
DriftOptions storeDrift() {
  DriftOptions o;
  o.alpha = kStoreDriftAlpha;
  return o;
}

TEST(StoreDrift, FlatSeriesAtTheStoresLevel) {
  const double rate = driftFound(0.0, 20000, 79, storeDrift());
  report("store_flat30_false_drift", rate);
  EXPECT_LE(rate, 0.0002) << "at most 0.02% of windows: 0.04 false drifts a run over 200 series";
}

TEST(StoreDrift, OnePercentPerRunAtTheStoresLevel) {
  const double rate = driftFound(0.01, 4000, 80, storeDrift());
  report("store_drift1pct_found", rate);
  EXPECT_GE(rate, 0.95);
}

}  // namespace
}  // namespace sb::store
