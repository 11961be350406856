#pragma once
// The series the history analysis reads from a scenario's history (docs/history.md): one value per
// complete run, oldest first.
// - a gated metric: its value (runs where it was null are left out);
// - pass_ms/<pass>: the lower quartile of the pass's frame times, the statistic the cost gate from
//   history compares (statistics.h says why not the median);
// - pass_ratio/<pass>: that over the run's renderer workload (harness/machine_workload.h), so a
//   machine that is slower tonight as a whole moves the raw series and not this one.
#include "shadowbench/store/store.h"

#include <map>
#include <string>
#include <vector>

namespace sb::store {

struct SeriesPoint {
  std::string runId;
  std::string start;
  double value = 0.0;
};

std::string passSeries(const std::string& pass);
std::string passRatioSeries(const std::string& pass);

// `metrics`: the gated metrics to include; pass costs (pass_ms/...) among them are the pass series.
std::map<std::string, std::vector<SeriesPoint>> seriesFrom(const std::vector<HistoryEntry>& history,
                                                           const std::vector<std::string>& metrics);

}  // namespace sb::store
