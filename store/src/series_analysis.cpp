// Steps and drift told apart (series_analysis.h, docs/history.md).
#include "shadowbench/store/series_analysis.h"

#include <algorithm>
#include <cmath>

namespace sb::store {

namespace {

// Centred on the mean, so that a noiseless step or line leaves residuals at rounding level rather
// than the difference of two large sums.
std::vector<double> centred(std::span<const double> values) {
  double mean = 0.0;
  for (double x : values) mean += x;
  mean /= static_cast<double>(values.size());
  std::vector<double> c(values.begin(), values.end());
  for (double& x : c) x -= mean;
  return c;
}

}  // namespace

double lineResidualSquares(std::span<const double> values) {
  size_t n = values.size();
  if (n < 3) return 0.0;
  std::vector<double> y = centred(values);
  double mid = static_cast<double>(n - 1) / 2.0, sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double d = static_cast<double>(i) - mid;
    sxy += d * y[i];
    sxx += d * d;
  }
  double slope = sxy / sxx, rss = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double e = y[i] - slope * (static_cast<double>(i) - mid);
    rss += e * e;
  }
  return rss;
}

double stepResidualSquares(std::span<const double> values, size_t minSegment) {
  size_t n = values.size();
  if (n == 0) return 0.0;
  std::vector<double> y = centred(values);
  double squares = 0.0;
  for (double x : y) squares += x * x;
  // Σy = 0 once centred, so splitting before t leaves squares - s²/t - s²/(n - t), s the sum before t.
  double best = squares, before = 0.0;
  minSegment = std::max<size_t>(minSegment, 1);
  for (size_t t = 1; t < n; ++t) {
    before += y[t - 1];
    if (t < minSegment || n - t < minSegment) continue;
    double explained = before * before * (1.0 / static_cast<double>(t) + 1.0 / static_cast<double>(n - t));
    best = std::min(best, std::max(0.0, squares - explained));
  }
  return best;
}

SeriesAnalysis analyseSeries(const std::vector<double>& series, const SeriesAnalysisOptions& o) {
  SeriesAnalysis r;
  r.changePoints = findChangePoints(series, o.changePoints);
  std::optional<Drift> drift = findDrift(series, o.drift);
  if (!drift) return r;

  auto firstInside = r.changePoints.begin();
  while (firstInside != r.changePoints.end() && firstInside->index <= drift->begin) ++firstInside;
  if (firstInside != r.changePoints.end()) {
    std::span<const double> w = std::span<const double>(series).subspan(drift->begin, drift->end - drift->begin);
    double n = static_cast<double>(w.size());
    // In multiplicative form, so that a noiseless fit (RSS 0) compares too.
    bool lineWins = lineResidualSquares(w) < stepResidualSquares(w, o.changePoints.minSegment) * std::pow(n, 1.0 / n);
    if (!lineWins) return r;
    r.changePoints.erase(firstInside, r.changePoints.end());
  }
  r.drift = drift;
  return r;
}

}  // namespace sb::store
