// Change points (change_points.h): the energy statistic and t-test checked by hand, the edge cases,
// and the power and false-alarm rates docs/history.md quotes, measured on seeded Gaussian noise.
#include "shadowbench/store/change_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace sb::store {
namespace {

// `runs` values at each level, each level * (1 + noise * N(0, 1)): the store's series are relative
// timings and metrics, whose noise grows with their level.
std::vector<double> levels(std::mt19937_64& rng, const std::vector<std::pair<int, double>>& runs, double noise = 0.05) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> v;
  for (auto [count, level] : runs)
    for (int i = 0; i < count; ++i) v.push_back(level * (1.0 + noise * n(rng)));
  return v;
}

// Printed and kept in the test's XML properties, for docs/history.md.
void report(const std::string& name, double rate) {
  ::testing::Test::RecordProperty(name, std::to_string(rate));
  std::cout << "[   rate   ] " << name << " = " << rate << "\n";
}

bool hasIndex(const std::vector<ChangePoint>& cps, size_t index) {
  return std::any_of(cps.begin(), cps.end(), [&](const ChangePoint& p) { return p.index == index; });
}

TEST(EnergyStatistic, HandComputedOnThreeValues) {
  // {0, 1, 3}: before 1, X = {0}, Y = {1, 3}: 2 * mean|x - y| = 4, less Y's mean distance 2: Ê = 2,
  // q̂ = (1 * 2 / 3) * 2. Before 2, X = {0, 1}, Y = {3}: 2 * 2.5 - 1 = 4, q̂ = (2 * 1 / 3) * 4.
  std::vector<double> v{0.0, 1.0, 3.0};
  std::vector<double> q = energyStatistics(v);
  ASSERT_EQ(q.size(), 4u);
  EXPECT_DOUBLE_EQ(q[1], 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(q[2], 8.0 / 3.0);
  EXPECT_EQ(q[0], 0.0);
  EXPECT_EQ(q[3], 0.0);
}

TEST(EnergyStatistic, PeaksExactlyAtANoiselessStep) {
  std::vector<double> v(10, 1.0);
  v.insert(v.end(), 5, 2.0);
  std::vector<double> q = energyStatistics(v);
  EXPECT_EQ(std::max_element(q.begin(), q.end()) - q.begin(), 10);
  // All within-side distances are 0 and all across are 1: q̂ = (10 * 5 / 15) * 2.
  EXPECT_NEAR(q[10], 20.0 / 3.0, 1e-12);
}

TEST(EnergyStatistic, IsZeroForAConstantSeries) {
  std::vector<double> v(12, 0.1);
  for (double q : energyStatistics(v)) EXPECT_EQ(q, 0.0);
}

TEST(StudentTTest, HandComputed) {
  // Means 2 and 5, pooled variance 1, standard error sqrt(2/3): t = 3.674 on 4 degrees of freedom.
  std::vector<double> a{1.0, 2.0, 3.0}, b{4.0, 5.0, 6.0};
  TTest t = studentTTest(a, b);
  EXPECT_NEAR(t.t, 3.0 / std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_EQ(t.dof, 4.0);
  EXPECT_NEAR(t.pValue, 0.02131, 1e-4);
}

TEST(StudentTTest, ConstantSidesThatDifferHaveNoDoubt) {
  std::vector<double> a(4, 1.0), b(3, 2.0);
  TTest t = studentTTest(a, b);
  EXPECT_EQ(t.pValue, 0.0);
  EXPECT_EQ(t.t, std::numeric_limits<double>::infinity());
  EXPECT_EQ(studentTTest(a, a).pValue, 1.0);
  std::vector<double> one{1.0}, other{2.0};
  EXPECT_EQ(studentTTest(one, other).pValue, 1.0);  // no degrees of freedom: no evidence
}

TEST(ChangePoints, NoneInEmptyShortOrConstantSeries) {
  EXPECT_TRUE(findChangePoints({}).empty());
  EXPECT_TRUE(findChangePoints({1.0, 5.0, 1.0, 5.0, 1.0}).empty());  // fewer than 2 * minSegment
  EXPECT_TRUE(findChangePoints(std::vector<double>(40, 3.25)).empty());
}

TEST(ChangePoints, ConstantSidesThatDifferAreAChangeWithPZero) {
  std::vector<double> v(5, 1.0);
  v.insert(v.end(), 5, 2.0);
  std::vector<ChangePoint> cps = findChangePoints(v);
  ASSERT_EQ(cps.size(), 1u);
  EXPECT_EQ(cps[0].index, 5u);
  EXPECT_EQ(cps[0].pValue, 0.0);
  EXPECT_EQ(cps[0].before, 1.0);
  EXPECT_EQ(cps[0].after, 2.0);
  EXPECT_EQ(cps[0].absolute, 1.0);
  EXPECT_EQ(cps[0].relative, 1.0);
  EXPECT_EQ(cps[0].windowBegin, 0u);
  EXPECT_EQ(cps[0].windowEnd, 10u);
}

TEST(ChangePoints, RefusesNonFiniteValuesNamingTheIndex) {
  std::vector<double> v(12, 1.0);
  v[7] = std::numeric_limits<double>::quiet_NaN();
  try {
    findChangePoints(v);
    FAIL() << "a NaN was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("value 7 of the series is NaN"), std::string::npos) << e.what();
  }
  v[7] = -std::numeric_limits<double>::infinity();
  try {
    findChangePoints(v);
    FAIL() << "an infinity was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("value 7 of the series is infinite"), std::string::npos) << e.what();
  }
  ChangePointOptions lastFour;
  lastFour.window = 4;  // the bad value is not analysed
  EXPECT_NO_THROW(findChangePoints(v, lastFour));
}

TEST(ChangePoints, RefusesOptionsOutOfRange) {
  std::vector<double> v(10, 1.0);
  ChangePointOptions o;
  o.alpha = 0.0;
  EXPECT_THROW(findChangePoints(v, o), std::invalid_argument);
  o = {};
  o.minSegment = 0;
  EXPECT_THROW(findChangePoints(v, o), std::invalid_argument);
  o = {};
  o.minRelativeStep = -0.1;
  EXPECT_THROW(findChangePoints(v, o), std::invalid_argument);
}

TEST(ChangePoints, AWindowAnalysesTheLastValuesAndKeepsTheSeriesIndexes) {
  std::mt19937_64 rng(7);
  // Steps at 10 and 40; the last 30 values hold only the second.
  std::vector<double> v = levels(rng, {{10, 100.0}, {30, 150.0}, {20, 200.0}}, 0.01);
  std::vector<ChangePoint> all = findChangePoints(v);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].index, 10u);
  EXPECT_EQ(all[1].index, 40u);
  EXPECT_EQ(all[1].windowBegin, 10u);  // between its neighbours
  EXPECT_EQ(all[1].windowEnd, 60u);
  ChangePointOptions o;
  o.window = 30;
  std::vector<ChangePoint> recent = findChangePoints(v, o);
  ASSERT_EQ(recent.size(), 1u);
  EXPECT_EQ(recent[0].index, 40u);
  EXPECT_EQ(recent[0].windowBegin, 30u);
  EXPECT_EQ(recent[0].windowEnd, 60u);
  EXPECT_NEAR(recent[0].relative, 1.0 / 3.0, 0.02);
}

TEST(ChangePoints, MinRelativeStepSuppressesASignificantSmallStep) {
  std::mt19937_64 rng(11);
  std::vector<double> v = levels(rng, {{20, 100.0}, {10, 102.0}}, 0.001);  // a 2% step, 20 sigma
  EXPECT_TRUE(findChangePoints(v).empty());
  ChangePointOptions o;
  o.minRelativeStep = 0.01;
  std::vector<ChangePoint> cps = findChangePoints(v, o);
  ASSERT_EQ(cps.size(), 1u);
  EXPECT_EQ(cps[0].index, 20u);
  EXPECT_LT(cps[0].pValue, 1e-12);
  EXPECT_NEAR(cps[0].relative, 0.02, 0.002);
}

// Criterion: a 10% step in 5% noise, 20 runs before and 10 after, found at 20 or 21 in at least
// 95% of trials. NOT MET, and no method can meet it: even the maximum-likelihood location that is
// told both levels and the noise (BestPossibleLocationOfTheTenPercentStep) puts it at 20 or 21 in
// only about 74% of trials, and the likelihood-ratio test held to 1% false alarms detects it in
// about 91% (BestPossiblePowerAtOnePercentFalseAlarms). So the assertions below hold the measured
// figures (docs/history.md quotes them), each a little under what this seed gives.
TEST(ChangePointPower, TenPercentStepInFivePercentNoise) {
  constexpr int kTrials = 4000;
  std::mt19937_64 rng(20260101);
  int any = 0, at20 = 0, at21 = 0, at19 = 0, within2 = 0;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<ChangePoint> cps = findChangePoints(levels(rng, {{20, 100.0}, {10, 110.0}}));
    any += !cps.empty();
    at20 += hasIndex(cps, 20);
    at21 += hasIndex(cps, 21);
    at19 += hasIndex(cps, 19);
    within2 += std::any_of(cps.begin(), cps.end(), [](const ChangePoint& p) { return p.index >= 18 && p.index <= 22; });
  }
  double n = kTrials;
  report("step10_detected", any / n);
  report("step10_at_20", at20 / n);
  report("step10_at_21", at21 / n);
  report("step10_at_20_or_21", (at20 + at21) / n);
  report("step10_at_19", at19 / n);
  report("step10_within_2", within2 / n);
  EXPECT_GE(any / n, 0.86);
  EXPECT_GE(at20 / n, 0.50);
  EXPECT_GE(at21 / n, 0.09);
  EXPECT_GE(within2 / n, 0.78);
}

TEST(ChangePointPower, BestPossibleLocationOfTheTenPercentStep) {
  constexpr int kTrials = 4000;
  std::mt19937_64 rng(20260101);
  int at20 = 0, at21 = 0;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<double> v = levels(rng, {{20, 100.0}, {10, 110.0}});
    // The log-likelihood of a change before tau, knowing the levels and the noise.
    double best = -std::numeric_limits<double>::infinity();
    size_t where = 0;
    for (size_t tau = 1; tau < v.size(); ++tau) {
      double ll = 0.0;
      for (size_t i = 0; i < v.size(); ++i) {
        double level = i < tau ? 100.0 : 110.0, sd = 0.05 * level;
        ll -= std::log(sd) + 0.5 * (v[i] - level) * (v[i] - level) / (sd * sd);
      }
      if (ll > best) {
        best = ll;
        where = tau;
      }
    }
    at20 += where == 20;
    at21 += where == 21;
  }
  report("oracle_at_20", at20 / double(kTrials));
  report("oracle_at_20_or_21", (at20 + at21) / double(kTrials));
  EXPECT_LT((at20 + at21) / double(kTrials), 0.80);
}

TEST(ChangePointPower, BestPossiblePowerAtOnePercentFalseAlarms) {
  // The likelihood-ratio test for one change in the mean: the largest |t| over the splits with 3
  // values on either side, against its own 99th percentile in flat noise.
  auto maxAbsT = [](const std::vector<double>& v) {
    double best = 0.0;
    std::span<const double> s(v);
    for (size_t t = 3; t + 3 <= v.size(); ++t) best = std::max(best, std::abs(studentTTest(s.first(t), s.subspan(t)).t));
    return best;
  };
  std::mt19937_64 rng(5);
  std::vector<double> null;
  for (int t = 0; t < 20000; ++t) null.push_back(maxAbsT(levels(rng, {{30, 100.0}})));
  std::sort(null.begin(), null.end());
  double critical = null[static_cast<size_t>(0.99 * null.size())];
  int detected = 0;
  constexpr int kTrials = 4000;
  for (int t = 0; t < kTrials; ++t) detected += maxAbsT(levels(rng, {{20, 100.0}, {10, 110.0}})) > critical;
  report("likelihood_ratio_power_at_1pct", detected / double(kTrials));
  EXPECT_LT(detected / double(kTrials), 0.95);
}

// Criterion: flat 30-value series in 5% noise, any change point in at most 1% of trials.
TEST(ChangePointPower, FlatSeriesFalseAlarms) {
  constexpr int kTrials = 10000;
  for (int length : {15, 30, 60}) {
    std::mt19937_64 rng(3000 + length);
    int alarms = 0;
    for (int t = 0; t < kTrials; ++t) alarms += !findChangePoints(levels(rng, {{length, 100.0}})).empty();
    report("flat" + std::to_string(length) + "_false_alarms", alarms / double(kTrials));
    EXPECT_LE(alarms / double(kTrials), 0.01) << length << " values";
  }
}

TEST(ChangePointPower, TwoSteps) {
  constexpr int kTrials = 2000;
  std::mt19937_64 rng(42);
  int both = 0;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<ChangePoint> cps = findChangePoints(levels(rng, {{20, 100.0}, {15, 120.0}, {15, 100.0}}));
    both += cps.size() == 2 && cps[0].index >= 19 && cps[0].index <= 21 && cps[1].index >= 34 && cps[1].index <= 36;
  }
  report("two_steps_both_within_1", both / double(kTrials));
  EXPECT_GE(both / double(kTrials), 0.90);
}

TEST(ChangePointPower, LargerStepsAndLongerWindows) {
  constexpr int kTrials = 2000;
  struct Case {
    const char* name;
    std::vector<std::pair<int, double>> runs;
    size_t at;
    double minDetected, minWithin2;
  };
  // A 5% step is at minRelativeStep: about half of those measured fall below it and are dropped.
  std::vector<Case> cases{{"step20_15_15", {{15, 100.0}, {15, 120.0}}, 15, 0.99, 0.98},
                          {"step10_30_30", {{30, 100.0}, {30, 110.0}}, 30, 0.99, 0.90},
                          {"step5_30_30", {{30, 100.0}, {30, 105.0}}, 30, 0.50, 0.30}};
  for (const Case& c : cases) {
    std::mt19937_64 rng(99);
    int detected = 0, near = 0;
    for (int t = 0; t < kTrials; ++t) {
      std::vector<ChangePoint> cps = findChangePoints(levels(rng, c.runs));
      detected += !cps.empty();
      near += std::any_of(cps.begin(), cps.end(), [&](const ChangePoint& p) { return p.index + 2 >= c.at && p.index <= c.at + 2; });
    }
    report(std::string(c.name) + "_detected", detected / double(kTrials));
    report(std::string(c.name) + "_within_2", near / double(kTrials));
    EXPECT_GE(detected / double(kTrials), c.minDetected) << c.name;
    EXPECT_GE(near / double(kTrials), c.minWithin2) << c.name;
  }
}

// The trade-off docs/history.md tabulates: for each alpha, false alarms in flat 30-value windows,
// new false change points per recorded run when a window of the last 30 moves one run at a time, and
// the detection of 10% and 20% steps (5% noise) 10 and 5 runs after they happened.
TEST(ChangePointPower, AlphaTradeOff) {
  double lastFalse = 1.0;
  for (double alpha : {0.001, 0.0005, 0.0002, 0.0001, 0.00002}) {
    ChangePointOptions o;
    o.alpha = alpha;
    std::mt19937_64 rng(61);
    int flat = 0;
    constexpr int kFlat = 10000, kStep = 2000;
    for (int t = 0; t < kFlat; ++t) flat += !findChangePoints(levels(rng, {{30, 100.0}}), o).empty();
    auto detected = [&](int after, double level) {
      int n = 0;
      for (int t = 0; t < kStep; ++t) n += !findChangePoints(levels(rng, {{20, 100.0}, {after, level}}), o).empty();
      return n / double(kStep);
    };
    double step10After10 = detected(10, 110.0), step10After5 = detected(5, 110.0), step20After5 = detected(5, 120.0);
    ChangePointOptions moving = o;
    moving.window = 30;
    int fresh = 0, runs = 0;
    for (int s = 0; s < 100; ++s) {
      std::vector<double> v = levels(rng, {{330, 100.0}});
      std::vector<size_t> seen;
      for (size_t end = 30; end <= v.size(); ++end, ++runs) {
        bool any = false;
        for (const ChangePoint& p : findChangePoints(std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(end)), moving))
          if (std::find(seen.begin(), seen.end(), p.index) == seen.end()) {
            seen.push_back(p.index);
            any = true;
          }
        fresh += any;
      }
    }
    std::string a = std::to_string(alpha);
    report("alpha_" + a + "_flat30_false_alarms", flat / double(kFlat));
    report("alpha_" + a + "_new_false_per_run", fresh / double(runs));
    report("alpha_" + a + "_step10_after10", step10After10);
    report("alpha_" + a + "_step10_after5", step10After5);
    report("alpha_" + a + "_step20_after5", step20After5);
    EXPECT_LE(flat / double(kFlat), lastFalse);
    lastFalse = flat / double(kFlat);
    if (alpha == ChangePointOptions{}.alpha) {
      EXPECT_LE(lastFalse, 0.01);
    }
  }
}

}  // namespace
}  // namespace sb::store
