#pragma once
// Statistics for cost gates: is this run's timing different from the baseline's? Following
// Chromium's Pinpoint, two rank tests look at the samples (Mann-Whitney U for a shift,
// Kolmogorov-Smirnov for any change of distribution) and a minimum effect size keeps a change that
// is real but too small to matter from failing a build. The verdict has three outcomes.
#include "shadowbench/vocabulary/names.h"

#include <string>
#include <vector>

namespace sb {

struct TestResult {
  double statistic = 0.0;  // U for Mann-Whitney, D for Kolmogorov-Smirnov
  double pValue = 1.0;     // two-sided
};

// Two-sided Mann-Whitney U test with the normal approximation, tie and continuity corrections.
// Needs at least one sample on each side; identical samples give p = 1.
TestResult mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

// Two-sample Kolmogorov-Smirnov test; p from the Kolmogorov distribution with Stephens' correction
// for small samples.
TestResult kolmogorovSmirnov(const std::vector<double>& a, const std::vector<double>& b);

double median(std::vector<double> v);
double sampleMean(const std::vector<double>& v);    // 0 for none
double sampleStdDev(const std::vector<double>& v);  // with n - 1; 0 for fewer than two
// The 25th percentile (linear interpolation between order statistics, as numpy's default). Frame
// times on a shared machine are a fast mode plus slow outliers; the lower quartile follows the fast
// mode and varies about a third as much from run to run as the median (docs/harness.md).
double lowerQuartile(std::vector<double> v);

// Skipped: nothing to compare with (a baseline gate before any baseline was blessed). It neither
// passes nor fails the scenario, is not rerun (more frames cannot create a baseline), and shows as
// skipped in the reports.
// Verdict is the vocabulary's (shadowbench/vocabulary/names.h).

struct CostComparison {
  Verdict verdict = Verdict::Inconclusive;
  double relativeChange = 0.0;  // median(run) / median(baseline) - 1
  double pValue = 1.0;          // the smaller of the two tests' p values
  std::string reason;
};

struct CostOptions {
  double alpha = 0.01;      // significance: p below this is a real difference
  double minEffect = 0.10;  // relative slowdown below this never fails
  size_t minSamples = 5;    // fewer on either side is inconclusive
};

// Lower is better (times). Fail: slower by more than minEffect and significant. Pass: not slower by
// minEffect, or the samples show no difference at a p well above alpha. Otherwise inconclusive, and
// the harness reruns with more samples.
CostComparison compareCosts(const std::vector<double>& baseline, const std::vector<double>& run, const CostOptions& o = {});

}  // namespace sb
