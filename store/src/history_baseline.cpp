#include "shadowbench/store/history_baseline.h"

#include "shadowbench/harness/statistics.h"

#include <algorithm>

namespace sb::store {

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
    b.metricSpread[key] = std::max(recorded, sampleStdDev(v));
  }
  if (!history.empty()) {
    const HistoryEntry& newest = history.back();
    b.source.commit = newest.commit;
    b.source.at = newest.start;
    b.source.runId = newest.runId;
  }
  return b;
}

}  // namespace sb::store
