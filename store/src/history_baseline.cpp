#include "shadowbench/store/history_baseline.h"

#include "shadowbench/harness/statistics.h"

#include <cmath>

namespace sb::store {

namespace {

double sampleSd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double mean = 0.0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

BaselineScenario baselineFromHistory(const std::vector<HistoryEntry>& history, const HistoryOptions& options) {
  BaselineScenario b;
  b.fromHistory = true;
  b.historyRuns = history.size();
  b.history = options;
  std::map<std::string, std::vector<double>> values, spreads;
  for (const HistoryEntry& e : history) {
    for (const auto& [key, v] : e.metrics)
      if (v.value) values[key].push_back(*v.value);
    for (const auto& [key, s] : e.metricSpread) spreads[key].push_back(s);
    for (const auto& [pass, p] : e.passes) b.passHistoryMs[pass].push_back(p.samplesMs.empty() ? p.medianMs : lowerQuartile(p.samplesMs));
  }
  for (const auto& [key, v] : values) {
    b.metrics[key] = MetricValue::of(median(v));
    double recorded = spreads.count(key) ? median(spreads[key]) : 0.0;
    b.metricSpread[key] = std::max(recorded, sampleSd(v));
  }
  return b;
}

}  // namespace sb::store
