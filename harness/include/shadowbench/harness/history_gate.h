#pragma once
// Cost gates against a history (the results store's last N runs of the same series), not one
// baseline: is this run's frame time outside what those runs say the machine does? The run-to-run
// variance of a shared machine is counted, not only the frame-to-frame variance one run shows. The
// statistic is each run's lower-quartile frame time (statistics.h says why). The method
// (docs/harness.md, "Cost gates from history"): on the log of those values, the prediction interval of one new observation from n earlier ones, t = (x - mean) / (s sqrt(1 + 1/n))
// against Student's t with n - 1 degrees of freedom, one-sided (slower), at a significance level the
// suite divides among its cost gates; and a minimum relative change below which nothing fails.
#include "shadowbench/vocabulary/names.h"

#include <string>
#include <vector>

namespace sb {

// The defaults the power analysis chose for nightly use (docs/harness.md, "Cost gates from history"):
// how many earlier runs a history holds, and the suite-wide false-alarm rate per run.
constexpr size_t kDefaultBaselineRuns = 20;
constexpr double kDefaultFamilyAlpha = 0.005;

struct HistoryOptions {
  double alpha = 0.01;      // per gate, after the suite's correction for its number of cost gates
  double minEffect = 0.10;  // relative slowdown (against the history's median) below this never fails
  // A shorter history is skipped. With 3 runs (2 degrees of freedom) the critical t at the default
  // alpha is about 10, so one noisy healthy run hid a fivefold slowdown on a loaded machine; with 5
  // it is about 4.6.
  size_t minRuns = 5;
};

struct HistoryComparison {
  Verdict verdict = Verdict::Skipped;
  double relativeChange = 0.0;  // value / median(history) - 1
  double t = 0.0;
  double critical = 0.0;        // the t the value had to exceed
  std::string reason;
};

// `history`: each earlier run's value of the statistic, oldest first; `run`: this run's.
HistoryComparison compareWithHistory(const std::vector<double>& history, double run, const HistoryOptions& o = {});

// Student's t distribution: the upper-tail probability P(T > t) and its inverse.
double studentTUpperTail(double t, double dof);
double studentTQuantile(double p, double dof);  // the t with P(T <= t) = p

// The per-gate significance level that keeps the suite's family-wise rate at `familyAlpha` over
// `gates` cost gates (Šidák: 1 - (1 - a)^(1/k)).
double perGateAlpha(double familyAlpha, size_t gates);

}  // namespace sb
