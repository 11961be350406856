#include "shadowbench/harness/history_gate.h"

#include "shadowbench/harness/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sb {

namespace {

// The regularised incomplete beta function I_x(a, b), by Lentz's continued fraction (as in Numerical
// Recipes' betacf), using the symmetry relation where the fraction converges slowly.
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return h;
}

double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  double lnFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(lnFront) * betaContinuedFraction(a, b, x) / a;
  return 1.0 - std::exp(lnFront) * betaContinuedFraction(b, a, 1.0 - x) / b;
}

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f%%", 100.0 * v);
  return b;
}

}  // namespace

double studentTUpperTail(double t, double dof) {
  double x = dof / (dof + t * t);
  double tail = 0.5 * incompleteBeta(dof / 2.0, 0.5, x);
  return t >= 0.0 ? tail : 1.0 - tail;
}

double studentTQuantile(double p, double dof) {
  // P(T <= t) rises with t: bisection on a bracket wide enough for any p this harness asks for.
  double lo = -1e6, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    double mid = (lo + hi) / 2.0;
    (1.0 - studentTUpperTail(mid, dof) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2.0;
}

double perGateAlpha(double familyAlpha, size_t gates) {
  if (gates <= 1) return familyAlpha;
  return 1.0 - std::pow(1.0 - familyAlpha, 1.0 / static_cast<double>(gates));
}

HistoryComparison compareWithHistory(const std::vector<double>& history, double run, const HistoryOptions& o) {
  HistoryComparison c;
  if (history.size() < o.minRuns) {
    c.reason = "the store's history has " + std::to_string(history.size()) + " comparable runs, fewer than the " +
               std::to_string(o.minRuns) + " a cost gate needs";
    return c;
  }
  std::vector<double> logs;
  for (double h : history) logs.push_back(std::log(std::max(h, 1e-9)));
  const double n = static_cast<double>(logs.size());
  const double mean = sampleMean(logs);
  const double sd = sampleStdDev(logs);
  const double x = std::log(std::max(run, 1e-9));
  c.relativeChange = run / median(history) - 1.0;
  c.critical = studentTQuantile(1.0 - o.alpha, n - 1.0);
  c.t = sd > 0.0 ? (x - mean) / (sd * std::sqrt(1.0 + 1.0 / n)) : (x > mean ? std::numeric_limits<double>::infinity() : 0.0);
  char buf[256];
  if (c.relativeChange > o.minEffect && c.t > c.critical) {
    c.verdict = Verdict::Fail;
    std::snprintf(buf, sizeof buf, "lower-quartile frame time %s against the last %zu runs', more than %.0f%%, and outside their spread (t = %.2f > %.2f)",
                  pct(c.relativeChange).c_str(), history.size(), 100.0 * o.minEffect, c.t, c.critical);
  } else {
    c.verdict = Verdict::Pass;
    std::snprintf(buf, sizeof buf, "lower-quartile frame time %s against the last %zu runs' (t = %.2f; fails above %.2f and %.0f%%)",
                  pct(c.relativeChange).c_str(), history.size(), c.t, c.critical, 100.0 * o.minEffect);
  }
  c.reason = buf;
  return c;
}

}  // namespace sb
