#pragma once
// Drift in one series of per-run values, oldest first (docs/history.md): a slow monotone trend with
// no single step. The Mann-Kendall test says whether the values trend; the Theil-Sen slope (the
// median of the pairwise slopes) says how fast. Both are rank-based, so one outlier moves neither.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace sb::store {

// A window shorter than this is never tested: at 7 values even a perfect trend cannot reach
// p = 0.001, and the normal approximation of S is poor below about 10.
constexpr size_t kMinDriftValues = 10;

struct DriftOptions {
  size_t window = 30;               // the last `window` values (0: all)
  double alpha = 0.001;             // two-sided Mann-Kendall p-value at most this
  double minRelativeSlope = 0.002;  // |slope| per run over the line's value at the window's first run
};

struct Drift {
  size_t begin = 0, end = 0;  // the values tested, [begin, end) of the series given
  double tau = 0.0, z = 0.0, pValue = 1.0;
  double slopePerRun = 0.0;          // Theil-Sen, in the series' unit per run
  double relativeSlopePerRun = 0.0;  // slopePerRun / |line at begin| (infinite where that is 0)
  double intercept = 0.0;            // the Theil-Sen line at `begin`: value(i) = intercept + slope (i - begin)
};

// The drift over the window, if the trend is significant and steep enough. Throws
// std::invalid_argument for a NaN or infinite value in the window (naming its index) and for options
// out of range.
std::optional<Drift> findDrift(const std::vector<double>& series, const DriftOptions& o = {});

// The pieces, for tests.

struct MannKendall {
  double s = 0.0;         // Σ sign(x_j - x_i) over i < j
  double variance = 0.0;  // of S under no trend, less the correction for tied values
  double z = 0.0;         // (S - sign S) / sqrt(variance), continuity corrected; 0 when the variance is 0
  double pValue = 1.0;    // two-sided, normal approximation
  double tau = 0.0;       // Kendall's tau-a: S / (n (n - 1) / 2)
};
MannKendall mannKendall(std::span<const double> values);

// The median of (x_j - x_i) / (j - i) over i < j; 0 for fewer than two values.
double theilSenSlope(std::span<const double> values);
// The median of x_i - slope * i: with the slope, the Theil-Sen line at index 0.
double theilSenIntercept(std::span<const double> values, double slope);

}  // namespace sb::store
