#pragma once
// Change points in one series of per-run values, oldest first (docs/history.md): E-divisive means
// (Matteson & James 2014, the energy statistic with exponent 1) proposes where a segment splits, and
// a two-sample Student t-test between the values on either side decides whether it does, as Apache
// Otava does. A step is kept only if it is also large enough to matter (minRelativeStep).
#include <cstddef>
#include <span>
#include <vector>

namespace sb::store {

struct ChangePointOptions {
  size_t window = 0;  // analyse only the last `window` values (0: all)
  // A split whose t-test p-value is above this is not a change point. The p-value is the t-test's at
  // the split E-divisive chose, not corrected for that choice: in flat Gaussian noise some split
  // passes 7 to 18 times as often as alpha (at the default, 0.4% of 15-value windows, 0.6 to 0.9% of
  // 20 to 200). 0.0005 is the largest of 0.0007, 0.0006 and 0.0005 that keeps that under 1% at every
  // length from 15 to 200 values (docs/history.md).
  double alpha = 0.0005;
  double minRelativeStep = 0.05;  // |after - before| / |before| below this is not reported
  size_t minSegment = 3;          // fewest values on either side of a change point (at least 1)
};

struct ChangePoint {
  size_t index = 0;                  // the first value after the change, an index into the series given
  double before = 0.0, after = 0.0;  // means of the segments on either side, between neighbouring change points
  double absolute = 0.0;             // after - before
  double relative = 0.0;             // absolute / |before| (infinite where before is 0 and after is not)
  double pValue = 1.0;               // two-sided Student t-test of [windowBegin, index) against [index, windowEnd)
  size_t windowBegin = 0, windowEnd = 0;
};

// The change points of `series`, earliest first. Throws std::invalid_argument for a NaN or infinite
// value among those analysed (naming its index) and for options out of range. Fewer than
// 2 * minSegment values, or a constant series, give none.
std::vector<ChangePoint> findChangePoints(const std::vector<double>& series, const ChangePointOptions& o = {});

// The pieces, for tests.

// q̂(τ) of Matteson & James for splitting `values` before index τ, with κ the end of `values`:
// element τ of the result, for τ in [1, n); elements 0 and n are 0.
std::vector<double> energyStatistics(std::span<const double> values);

struct TTest {
  double t = 0.0;       // (mean(b) - mean(a)) / standard error, ±infinity when both are constant and differ
  double dof = 0.0;     // na + nb - 2
  double pValue = 1.0;  // two-sided; 1 when there are no degrees of freedom
};
// Student's two-sample t-test with pooled variance: under "no change" both sides have one
// distribution, so one variance.
TTest studentTTest(std::span<const double> a, std::span<const double> b);

}  // namespace sb::store
