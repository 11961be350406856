#include "shadowbench/harness/statistics.h"

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace sb {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  double hi = v[mid];
  if (v.size() % 2 == 1) return hi;
  double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return (lo + hi) / 2.0;
}

double sampleMean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double sampleStdDev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double mean = sampleMean(v);
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

double lowerQuartile(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  double pos = 0.25 * static_cast<double>(v.size() - 1);
  size_t lo = static_cast<size_t>(pos);
  double frac = pos - static_cast<double>(lo);
  return lo + 1 < v.size() ? v[lo] + frac * (v[lo + 1] - v[lo]) : v[lo];
}

TestResult mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  if (a.empty() || b.empty()) return {};
  struct Item {
    double value;
    int group;
  };
  std::vector<Item> all;
  all.reserve(a.size() + b.size());
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end(), [](const Item& l, const Item& r) { return l.value < r.value; });
  // Mid-ranks for ties, and the tie term of the variance.
  double rankSumA = 0.0, tieTerm = 0.0;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j].value == all[i].value) ++j;
    double rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    double t = static_cast<double>(j - i);
    tieTerm += t * t * t - t;
    for (size_t k = i; k < j; ++k)
      if (all[k].group == 0) rankSumA += rank;
    i = j;
  }
  double u1 = rankSumA - n1 * (n1 + 1.0) / 2.0;
  double mean = n1 * n2 / 2.0;
  double n = n1 + n2;
  double variance = n1 * n2 / 12.0 * ((n + 1.0) - tieTerm / (n * (n - 1.0)));
  if (variance <= 0.0) return {u1, 1.0};
  double z = (std::abs(u1 - mean) - 0.5) / std::sqrt(variance);
  z = std::max(z, 0.0);
  return {u1, std::erfc(z / std::sqrt(2.0))};
}

namespace {
// Q(lambda) = 2 sum_{k>=1} (-1)^(k-1) exp(-2 k^2 lambda^2), the Kolmogorov distribution's tail.
double kolmogorovTail(double lambda) {
  if (lambda < 1e-3) return 1.0;
  double sum = 0.0;
  for (int k = 1; k <= 100; ++k) {
    double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += (k % 2 == 1 ? term : -term);
    if (term < 1e-12) break;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}
}  // namespace

TestResult kolmogorovSmirnov(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return {};
  std::vector<double> x = a, y = b;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  const double n1 = static_cast<double>(x.size()), n2 = static_cast<double>(y.size());
  size_t i = 0, j = 0;
  double d = 0.0;
  while (i < x.size() && j < y.size()) {
    double v = std::min(x[i], y[j]);
    while (i < x.size() && x[i] == v) ++i;
    while (j < y.size() && y[j] == v) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / n1 - static_cast<double>(j) / n2));
  }
  double ne = std::sqrt(n1 * n2 / (n1 + n2));
  return {d, kolmogorovTail((ne + 0.12 + 0.11 / ne) * d)};
}

CostComparison compareCosts(const std::vector<double>& baseline, const std::vector<double>& run, const CostOptions& o) {
  CostComparison c;
  char buf[256];
  if (baseline.size() < o.minSamples || run.size() < o.minSamples) {
    std::snprintf(buf, sizeof buf, "too few samples (%zu baseline, %zu run; need %zu each)", baseline.size(), run.size(),
                  o.minSamples);
    c.reason = buf;
    return c;
  }
  double base = median(baseline);
  c.relativeChange = base > 0.0 ? median(run) / base - 1.0 : 0.0;
  c.pValue = std::min(mannWhitneyU(baseline, run).pValue, kolmogorovSmirnov(baseline, run).pValue);
  bool significant = c.pValue < o.alpha;
  if (c.relativeChange <= o.minEffect) {
    c.verdict = Verdict::Pass;
    std::snprintf(buf, sizeof buf, "median %+.1f%%, within the %.0f%% allowed (p = %.3g)", 100 * c.relativeChange,
                  100 * o.minEffect, c.pValue);
  } else if (significant) {
    c.verdict = Verdict::Fail;
    std::snprintf(buf, sizeof buf, "median %+.1f%% slower, more than %.0f%%, and significant (p = %.3g < %.2g)",
                  100 * c.relativeChange, 100 * o.minEffect, c.pValue, o.alpha);
  } else {
    c.verdict = Verdict::Inconclusive;
    std::snprintf(buf, sizeof buf, "median %+.1f%% slower but not significant (p = %.3g >= %.2g): needs more samples",
                  100 * c.relativeChange, c.pValue, o.alpha);
  }
  c.reason = buf;
  return c;
}

}  // namespace sb
