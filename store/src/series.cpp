#include "shadowbench/store/series.h"

#include "shadowbench/harness/machine_workload.h"
#include "shadowbench/harness/statistics.h"

#include <fnmatch.h>

namespace sb::store {

std::string passSeries(const std::string& pass) { return "pass_ms/" + pass; }
std::string passRatioSeries(const std::string& pass) { return "pass_ratio/" + pass; }

std::map<std::string, std::vector<SeriesPoint>> seriesFrom(const std::vector<HistoryEntry>& history,
                                                           const std::vector<std::string>& metrics) {
  std::map<std::string, std::vector<SeriesPoint>> out;
  for (const HistoryEntry& e : history) {
    for (const std::string& m : metrics) {
      if (m.rfind("pass_ms/", 0) == 0) continue;
      auto it = e.metrics.find(m);
      if (it == e.metrics.end() || !it->second.value) continue;
      auto spread = e.metricSpread.find(m);
      out[m].push_back({e.runId, e.start, *it->second.value, spread == e.metricSpread.end() ? std::nullopt : std::optional<double>(spread->second)});
    }
    auto workload = e.workloadMs.find(kWorkloadRenderer);
    for (const auto& [pass, p] : e.passes) {
      const double ms = p.samplesMs.empty() ? p.medianMs : lowerQuartile(p.samplesMs);
      out[passSeries(pass)].push_back({e.runId, e.start, ms, std::nullopt});
      if (workload != e.workloadMs.end() && workload->second > 0.0)
        out[passRatioSeries(pass)].push_back({e.runId, e.start, ms / workload->second, std::nullopt});
    }
  }
  return out;
}

std::vector<KeyedSeries> listSeries(const Store& store, FindingFilter filter, size_t runs, const std::string& device) {
  filter.after.clear();
  filter.group.clear();
  const std::string& glob = filter.seriesGlob;
  std::vector<KeyedSeries> out;
  for (const SeriesKey& k : store.seriesKeys(filter)) {
    if (!device.empty() && k.device != device) continue;
    std::vector<HistoryEntry> h;
    std::vector<std::string> metrics;
    std::vector<GateThreshold> gates;
    if (glob.empty()) {
      // Only the newest run's gated metrics, of the hundred and more a run holds: reading every
      // metric of 1,000 runs cost 330 ms a scenario (service_bench).
      const std::vector<std::string> none;
      std::vector<HistoryEntry> newest = store.history(k, 1, "", false, &none);
      if (newest.empty()) continue;
      metrics = store.gatedMetrics(newest.back().runId, k.suite, k.scenario);
      gates = store.gateThresholds(newest.back().runId, k.suite, k.scenario);
      h = store.history(k, runs, "", false, &metrics);
    } else {
      h = store.history(k, runs);
      if (h.empty()) continue;
      for (const auto& [m, v] : h.back().metrics) metrics.push_back(m);
      gates = store.gateThresholds(h.back().runId, k.suite, k.scenario);
    }
    for (auto& [name, points] : seriesFrom(h, metrics))
      if (glob.empty() || fnmatch(glob.c_str(), name.c_str(), 0) == 0) {
        std::vector<GateThreshold> mine;
        for (const GateThreshold& g : gates)
          if (g.metric == name) mine.push_back(g);
        out.push_back({k, name, std::move(points), std::move(mine)});
      }
  }
  return out;
}

}  // namespace sb::store
