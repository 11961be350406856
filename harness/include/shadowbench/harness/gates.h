#pragma once
// Gates are data: a metric key, a comparator and a threshold (scenario.h's GateSpec). A gate whose
// metric is null or missing is inconclusive, never a pass. Baseline gates compare with the
// baseline's value (quality) or samples (costs, statistics.h); without a baseline they are
// inconclusive and say how to make one.
#include "shadowbench/harness/history_gate.h"
#include "shadowbench/harness/scenario_result.h"

#include <optional>

namespace sb {

// Who made a baseline and why: a blessing, or for a baseline from the store the newest run of its
// history (then only commit, at and runId).
struct BlessInfo {
  std::string by;
  std::string why;
  std::string commit;
  std::string at;     // ISO 8601, UTC
  std::string runId;
  bool operator==(const BlessInfo&) const = default;
};

struct BaselineScenario {
  MetricMap metrics;
  std::map<std::string, PassStats> passes;
  // The spread of each quality metric over runs with several seed offsets (its noise).
  std::map<std::string, double> metricSpread;
  // From a results store's history (--baseline-from-store): the comparable runs it held and each
  // pass's lower-quartile frame time in each of them, oldest first. A cost gate with a history
  // compares this run's lower quartile with those (history_gate.h); without one, its samples with
  // `passes`' samples.
  bool fromHistory = false;
  size_t historyRuns = 0;
  std::map<std::string, std::vector<double>> passHistoryMs;
  HistoryOptions history;  // alpha already divided among the suite's cost gates
  BlessInfo source;  // for the reports
};

// What the reports show beside the run's values: the baseline's value of each metric the gates read
// and each pass's median (a history's: the median of its runs' lower quartiles, what the cost gates
// compare with). Nothing from a history that holds no run.
std::optional<BaselineValues> baselineValues(const std::vector<GateSpec>& gates, const std::optional<BaselineScenario>& baseline);

// The cost gates that compare with a baseline in these suites (each scenario's, not its controls'):
// the number the suite's false-alarm rate is divided among.
size_t costGateCount(const std::vector<Suite>& suites);

// The quality metric keys the scenario's baseline gates read (what a baseline from history must
// hold); cost gates read pass timings instead.
std::vector<std::string> baselineMetricKeys(const Scenario& s);

// Every metric key these gates read, costs included: what a control must measure.
std::vector<std::string> gateMetricKeys(const Scenario& s, const std::vector<GateSpec>& gates);

std::vector<GateResult> evaluateGates(const Scenario& scenario, const std::vector<GateSpec>& gates, const MetricMap& metrics,
                                      const std::map<std::string, PassStats>& passes,
                                      const std::optional<BaselineScenario>& baseline);

}  // namespace sb
