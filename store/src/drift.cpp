// Mann-Kendall trend test and Theil-Sen slope (drift.h, docs/history.md).
#include "shadowbench/store/drift.h"

#include "shadowbench/harness/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sb::store {

namespace {

double kendallVarianceTerm(double t) { return t * (t - 1.0) * (2.0 * t + 5.0); }

void checkInput(const std::vector<double>& series, size_t first, const DriftOptions& o) {
  if (!(o.alpha > 0.0 && o.alpha <= 1.0)) throw std::invalid_argument("findDrift: alpha must be in (0, 1]");
  if (!(o.minRelativeSlope >= 0.0)) throw std::invalid_argument("findDrift: minRelativeSlope must be at least 0");
  for (size_t i = first; i < series.size(); ++i)
    if (!std::isfinite(series[i]))
      throw std::invalid_argument("findDrift: value " + std::to_string(i) + " of the series is " +
                                  (std::isnan(series[i]) ? "NaN" : "infinite"));
}

}  // namespace

MannKendall mannKendall(std::span<const double> values) {
  MannKendall r;
  size_t n = values.size();
  if (n < 2) return r;
  for (size_t i = 0; i + 1 < n; ++i)
    for (size_t j = i + 1; j < n; ++j) r.s += (values[j] > values[i]) - (values[j] < values[i]);

  // Tied values cannot be ordered, so they take away from S's variance.
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  double nd = static_cast<double>(n), ties = 0.0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && sorted[j] == sorted[i]) ++j;
    ties += kendallVarianceTerm(static_cast<double>(j - i));
    i = j;
  }
  r.variance = (kendallVarianceTerm(nd) - ties) / 18.0;
  r.tau = r.s / (nd * (nd - 1.0) / 2.0);
  if (r.variance <= 0.0 || r.s == 0.0) return r;
  r.z = (r.s - (r.s > 0.0 ? 1.0 : -1.0)) / std::sqrt(r.variance);
  r.pValue = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

double theilSenSlope(std::span<const double> values) {
  size_t n = values.size();
  if (n < 2) return 0.0;
  std::vector<double> slopes;
  slopes.reserve(n * (n - 1) / 2);
  for (size_t i = 0; i + 1 < n; ++i)
    for (size_t j = i + 1; j < n; ++j) slopes.push_back((values[j] - values[i]) / static_cast<double>(j - i));
  return median(std::move(slopes));
}

double theilSenIntercept(std::span<const double> values, double slope) {
  std::vector<double> levels(values.size());
  for (size_t i = 0; i < values.size(); ++i) levels[i] = values[i] - slope * static_cast<double>(i);
  return median(std::move(levels));
}

std::optional<Drift> findDrift(const std::vector<double>& series, const DriftOptions& o) {
  size_t first = o.window == 0 || o.window >= series.size() ? 0 : series.size() - o.window;
  checkInput(series, first, o);
  if (series.size() - first < kMinDriftValues) return std::nullopt;
  std::span<const double> w = std::span<const double>(series).subspan(first);
  MannKendall mk = mannKendall(w);
  if (mk.pValue > o.alpha) return std::nullopt;
  Drift d;
  d.begin = first;
  d.end = series.size();
  d.tau = mk.tau;
  d.z = mk.z;
  d.pValue = mk.pValue;
  d.slopePerRun = theilSenSlope(w);
  d.intercept = theilSenIntercept(w, d.slopePerRun);
  if (d.intercept != 0.0)
    d.relativeSlopePerRun = d.slopePerRun / std::abs(d.intercept);
  else if (d.slopePerRun != 0.0)
    d.relativeSlopePerRun = std::copysign(std::numeric_limits<double>::infinity(), d.slopePerRun);
  if (std::abs(d.relativeSlopePerRun) < o.minRelativeSlope) return std::nullopt;
  return d;
}

}  // namespace sb::store
