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
#include <optional>
#include <string>
#include <vector>

namespace sb::store {

struct SeriesPoint {
  std::string runId;
  std::string start;
  double value = 0.0;
  std::optional<double> spread;  // a metric's spread over the run's seed offsets, where it had several
};

std::string passSeries(const std::string& pass);
std::string passRatioSeries(const std::string& pass);

// `metrics`: the gated metrics to include; pass costs (pass_ms/...) among them are the pass series.
std::map<std::string, std::vector<SeriesPoint>> seriesFrom(const std::vector<HistoryEntry>& history,
                                                           const std::vector<std::string>& metrics);

// The series a filter selects, as `history` prints them and GET /api/series answers: for each series
// key the filter matches (and `device`, when not empty), over its last `runs` complete runs, the
// series the analysis reads (the newest run's gated metrics and every pass's costs), or with a
// series glob every metric and cost matching it. Findings are not read here: the filter's `after`
// and `group` do not apply.
struct KeyedSeries {
  SeriesKey key;
  std::string name;
  std::vector<SeriesPoint> points;
  std::vector<GateThreshold> gates;  // the newest run's gates on this series
};
std::vector<KeyedSeries> listSeries(const Store& store, FindingFilter filter, size_t runs, const std::string& device = "");

}  // namespace sb::store
