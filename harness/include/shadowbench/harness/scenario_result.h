#pragma once
// One scenario's outcome, as the report carries it (reports/schema/report.schema.json).
#include "shadowbench/harness/engines.h"
#include "shadowbench/harness/metric_value.h"
#include "shadowbench/harness/statistics.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sb {

// Status, Verdict and ControlVerdict are the vocabulary's (shadowbench/vocabulary/names.h).

struct GateResult {
  std::string name;
  std::string metric;  // the full metric key the gate read, e.g. rmse/visibility/lit/light0
  std::string comparison;
  double threshold = 0.0;
  MetricValue value;
  Verdict verdict = Verdict::Inconclusive;
  std::string reason;
};

struct PassStats {
  double medianMs = 0.0;
  std::vector<double> samplesMs;
};

struct ControlResult {
  std::string name;
  std::string description;
  std::vector<GateResult> gates;
  // FailsAsExpected: the gate works; Passed: the gate lost its power.
  ControlVerdict verdict = ControlVerdict::Error;
  std::string error;
};

// A curve a scenario measured (scaling, quality per ray): named series of (x, y) points, for the
// HTML report's line charts.
struct CurveSeries {
  std::string label;
  std::vector<std::pair<double, double>> points;
};
struct Curve {
  std::string name;
  std::string xLabel;
  std::string yLabel;
  std::vector<CurveSeries> series;
};

// The baseline the scenario's gates compared with, kept so a report can show its values beside
// the run's: the metrics the gates read, each pass's median, and who blessed it.
struct BaselineValues {
  MetricMap metrics;
  std::map<std::string, double> passMedianMs;
  std::string by, why, commit, at, runId;
  // A baseline from the store's history (--baseline-from-store) rather than a blessed one.
  bool fromHistory = false;
  size_t historyRuns = 0;
};

struct ScenarioResult {
  std::string name;
  std::string suite;
  std::string suiteFile;  // the suite's path as given to the run
  std::string description;
  Status status = Status::Error;
  std::string error;
  MetricMap metrics;
  // Standard deviation of each quality metric over the scenario's seed offsets (when it has more
  // than one): the noise a baseline comparison must allow for.
  std::map<std::string, double> metricSpread;
  std::vector<GateResult> gates;
  std::map<std::string, PassStats> passes;
  std::map<std::string, double> counters;
  std::vector<ControlResult> controls;
  std::map<std::string, std::string> images;  // role -> path relative to the run folder
  // Heat map role -> the value at the top of its colour scale (absolute, the same for every run).
  std::map<std::string, double> imageScales;
  std::optional<BaselineValues> baseline;  // none when the scenario had no baseline
  std::vector<Curve> curves;               // none until a scenario measures curves
  double seconds = 0.0;
  std::map<std::string, double> harnessSeconds;  // render, reference, metrics, io
};

// A control counts as a failing gate when it passed; an inconclusive gate or control makes the
// scenario inconclusive unless something failed.
Status scenarioStatus(const std::vector<GateResult>& gates, const std::vector<ControlResult>& controls);

}  // namespace sb
