// E-divisive means with a t-test per split (change_points.h, docs/history.md).
#include "shadowbench/store/change_points.h"

#include "shadowbench/harness/history_gate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace sb::store {

namespace {

// The divisive search proposes every split with a t-test p-value up to this (and a step of at least
// minRelativeStep), and the pruning then holds each to alpha between its final neighbours. A segment
// that holds two changes compares a mixture on one side, so a real change looks weak until its
// neighbour is split off: with proposals held to alpha itself, 20 values at 100, 15 at 120 and 15 at
// 100 in 5% noise gave both change points (within one run) in 46% of trials, with this in 94%;
// flat 30-value series gave 0.69% false alarms against 0.76%.
constexpr double kProposalAlpha = 0.05;

struct Moments {
  double mean = 0.0;
  double sumSquares = 0.0;  // of deviations from the mean
};

// Shifted by the first value, so that a constant run of values has exactly that mean and no spread
// (a rounding difference between two constant sides must not read as a step with no noise).
Moments moments(std::span<const double> v) {
  Moments m;
  if (v.empty()) return m;
  double shift = v[0], sum = 0.0;
  for (double x : v) sum += x - shift;
  double meanShifted = sum / static_cast<double>(v.size());
  for (double x : v) m.sumSquares += (x - shift - meanShifted) * (x - shift - meanShifted);
  m.mean = shift + meanShifted;
  return m;
}

// Prefix sums over the ranks of the values inserted so far: Σ|x_i - x| over them in O(log n).
class DistanceSums {
 public:
  explicit DistanceSums(size_t n) : mCount(n + 1, 0.0), mSum(n + 1, 0.0) {}
  void insert(size_t rank, double x) {
    mTotalCount += 1.0;
    mTotalSum += x;
    for (size_t i = rank + 1; i < mCount.size(); i += i & (~i + 1)) {
      mCount[i] += 1.0;
      mSum[i] += x;
    }
  }
  // Ties contribute 0 whichever side of `rank` they were given, so distinct ranks are enough.
  double distancesTo(size_t rank, double x) const {
    double countBelow = 0.0, sumBelow = 0.0;
    for (size_t i = rank; i > 0; i -= i & (~i + 1)) {
      countBelow += mCount[i];
      sumBelow += mSum[i];
    }
    return (countBelow * x - sumBelow) + ((mTotalSum - sumBelow) - (mTotalCount - countBelow) * x);
  }

 private:
  std::vector<double> mCount, mSum;
  double mTotalCount = 0.0, mTotalSum = 0.0;
};

double pairs(size_t n) { return n < 2 ? 0.0 : static_cast<double>(n) * static_cast<double>(n - 1) / 2.0; }

double relativeStep(double before, double after) {
  double d = after - before;
  if (before != 0.0) return d / std::abs(before);
  if (d == 0.0) return 0.0;
  return d > 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
}

struct Candidate {
  size_t split = 0;
  bool valid = false;
};

// The split of [begin, end) with the largest q̂ and at least `minSegment` values on either side;
// none if q̂ is nowhere positive (nothing separates the two sides).
Candidate bestSplit(std::span<const double> values, size_t begin, size_t end, size_t minSegment) {
  Candidate c;
  if (end - begin < 2 * minSegment) return c;
  std::vector<double> q = energyStatistics(values.subspan(begin, end - begin));
  double best = 0.0;
  for (size_t t = minSegment; t + minSegment <= end - begin; ++t)
    if (q[t] > best) {
      best = q[t];
      c = {begin + t, true};
    }
  return c;
}

struct SplitTest {
  double before = 0.0, after = 0.0, relative = 0.0, pValue = 1.0;
  bool passes(const ChangePointOptions& o) const { return pValue <= o.alpha && std::abs(relative) >= o.minRelativeStep; }
};

SplitTest testSplit(std::span<const double> values, size_t begin, size_t split, size_t end) {
  std::span<const double> a = values.subspan(begin, split - begin), b = values.subspan(split, end - split);
  SplitTest s;
  s.before = moments(a).mean;
  s.after = moments(b).mean;
  s.relative = relativeStep(s.before, s.after);
  s.pValue = studentTTest(a, b).pValue;
  return s;
}

void checkInput(const std::vector<double>& series, size_t first, const ChangePointOptions& o) {
  if (!(o.alpha > 0.0 && o.alpha <= 1.0)) throw std::invalid_argument("findChangePoints: alpha must be in (0, 1]");
  if (!(o.minRelativeStep >= 0.0)) throw std::invalid_argument("findChangePoints: minRelativeStep must be at least 0");
  if (o.minSegment < 1) throw std::invalid_argument("findChangePoints: minSegment must be at least 1");
  for (size_t i = first; i < series.size(); ++i)
    if (!std::isfinite(series[i]))
      throw std::invalid_argument("findChangePoints: value " + std::to_string(i) + " of the series is " +
                                  (std::isnan(series[i]) ? "NaN" : "infinite"));
}

}  // namespace

std::vector<double> energyStatistics(std::span<const double> values) {
  size_t n = values.size();
  std::vector<double> q(n + 1, 0.0);
  if (n < 2) return q;
  // Shifted by the first value: a constant series gives exactly 0 everywhere.
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = values[i] - values[0];
  std::vector<size_t> order(n), rank(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  for (size_t r = 0; r < n; ++r) rank[order[r]] = r;

  // left[t]: Σ|x_i - x_k| over i < k < t; right[t]: over t <= i < k < n; the sum across a split
  // is what remains of the total.
  std::vector<double> left(n + 1, 0.0), right(n + 1, 0.0);
  DistanceSums fromLeft(n), fromRight(n);
  for (size_t t = 0; t < n; ++t) {
    left[t + 1] = left[t] + fromLeft.distancesTo(rank[t], x[t]);
    fromLeft.insert(rank[t], x[t]);
  }
  for (size_t t = n; t-- > 0;) {
    right[t] = right[t + 1] + fromRight.distancesTo(rank[t], x[t]);
    fromRight.insert(rank[t], x[t]);
  }
  double all = left[n];
  for (size_t t = 1; t < n; ++t) {
    double na = static_cast<double>(t), nb = static_cast<double>(n - t);
    double between = all - left[t] - right[t];
    double e = 2.0 * between / (na * nb);
    if (t >= 2) e -= left[t] / pairs(t);
    if (n - t >= 2) e -= right[t] / pairs(n - t);
    q[t] = na * nb / (na + nb) * e;
  }
  return q;
}

TTest studentTTest(std::span<const double> a, std::span<const double> b) {
  TTest r;
  if (a.empty() || b.empty()) return r;
  Moments ma = moments(a), mb = moments(b);
  r.dof = static_cast<double>(a.size() + b.size()) - 2.0;
  if (r.dof <= 0.0) return r;
  double diff = mb.mean - ma.mean;
  double pooled = (ma.sumSquares + mb.sumSquares) / r.dof;
  if (pooled == 0.0) {
    if (diff == 0.0) return r;
    r.t = diff > 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    r.pValue = 0.0;
    return r;
  }
  r.t = diff / std::sqrt(pooled * (1.0 / static_cast<double>(a.size()) + 1.0 / static_cast<double>(b.size())));
  r.pValue = std::min(1.0, 2.0 * studentTUpperTail(std::abs(r.t), r.dof));
  return r;
}

std::vector<ChangePoint> findChangePoints(const std::vector<double>& series, const ChangePointOptions& o) {
  size_t first = o.window == 0 || o.window >= series.size() ? 0 : series.size() - o.window;
  checkInput(series, first, o);
  std::span<const double> values(series);
  size_t end = series.size();

  // Divisive search: a segment is split at its best candidate if the t-test between the two sides
  // passes kProposalAlpha; a segment whose best candidate fails is final. The decision for a segment
  // depends on its values only, so the order the segments are taken in does not change the result.
  ChangePointOptions proposal = o;
  proposal.alpha = std::max(o.alpha, kProposalAlpha);
  std::vector<size_t> splits;
  std::vector<std::pair<size_t, size_t>> open{{first, end}};
  while (!open.empty()) {
    auto [b, e] = open.back();
    open.pop_back();
    Candidate c = bestSplit(values, b, e, o.minSegment);
    if (!c.valid || !testSplit(values, b, c.split, e).passes(proposal)) continue;
    splits.push_back(c.split);
    open.push_back({b, c.split});
    open.push_back({c.split, e});
  }
  std::sort(splits.begin(), splits.end());

  // Each split was tested against its whole parent segment; test it again between its final
  // neighbours, and drop the weakest failing one until all pass, so that what is reported (means,
  // p-value, window) is what was compared. A step too small goes first, then the largest p-value.
  for (;;) {
    size_t weakest = splits.size();
    double weakestScore = 0.0;
    for (size_t i = 0; i < splits.size(); ++i) {
      size_t b = i == 0 ? first : splits[i - 1], e = i + 1 == splits.size() ? end : splits[i + 1];
      SplitTest s = testSplit(values, b, splits[i], e);
      if (s.passes(o)) continue;
      double score = std::abs(s.relative) < o.minRelativeStep ? 2.0 : s.pValue;
      if (score > weakestScore) {
        weakestScore = score;
        weakest = i;
      }
    }
    if (weakest == splits.size()) break;
    splits.erase(splits.begin() + static_cast<std::ptrdiff_t>(weakest));
  }

  std::vector<ChangePoint> out;
  for (size_t i = 0; i < splits.size(); ++i) {
    ChangePoint p;
    p.index = splits[i];
    p.windowBegin = i == 0 ? first : splits[i - 1];
    p.windowEnd = i + 1 == splits.size() ? end : splits[i + 1];
    SplitTest s = testSplit(values, p.windowBegin, p.index, p.windowEnd);
    p.before = s.before;
    p.after = s.after;
    p.absolute = s.after - s.before;
    p.relative = s.relative;
    p.pValue = s.pValue;
    out.push_back(p);
  }
  return out;
}

}  // namespace sb::store
