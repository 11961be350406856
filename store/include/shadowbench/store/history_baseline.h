#pragma once
// A baseline made from a store's history (--baseline-from-store): the gates' BaselineScenario from
// the last N comparable runs of a scenario (docs/harness.md, "Baselines from the store").
#include "shadowbench/harness/gates.h"
#include "shadowbench/store/store.h"

namespace sb::store {

// Quality metrics: the median of the runs' values, with the larger of the recorded spread over seed
// offsets and the spread of the values across the runs as the noise. Costs: each pass's median in
// each run, for the history cost gate.
BaselineScenario baselineFromHistory(const std::vector<HistoryEntry>& history, const HistoryOptions& options);

}  // namespace sb::store
