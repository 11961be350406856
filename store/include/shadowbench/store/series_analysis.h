#pragma once
// One series' history analysed for both kinds of change (docs/history.md): steps (change_points.h)
// and drift (drift.h), told apart. A step also makes the Mann-Kendall test significant, and
// E-divisive cuts a drift into steps, so where both are found in the drift window the two
// explanations are compared (Schwarz's BIC, least squares): a line, two parameters, against the
// best single step, three (two levels and where). The line wins when
// RSS_line < RSS_step * n^(1/n), n the window's length; then the series drifts and the change
// points in the window are dropped; otherwise it stepped and the drift is dropped.
#include "shadowbench/store/change_points.h"
#include "shadowbench/store/drift.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace sb::store {

struct SeriesAnalysisOptions {
  ChangePointOptions changePoints;
  DriftOptions drift;
};

struct SeriesAnalysis {
  std::vector<ChangePoint> changePoints;
  std::optional<Drift> drift;
};

// Change points before the drift window (index <= drift begin) are kept either way. Throws what
// findChangePoints and findDrift throw.
SeriesAnalysis analyseSeries(const std::vector<double>& series, const SeriesAnalysisOptions& o = {});

// The pieces, for tests: residual sums of squares of the least-squares line, and of the best
// single step with at least `minSegment` values on either side (that of the mean where none fits).
double lineResidualSquares(std::span<const double> values);
double stepResidualSquares(std::span<const double> values, size_t minSegment);

}  // namespace sb::store
