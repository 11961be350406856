#pragma once
// The worker side of a supervised run (run_supervisor.h): `shadowbench run ... --worker`, started by
// the supervisor with the run's own arguments. It opens the engines once, then answers requests on
// stdin, one JSON line each on fd 3, until its stdin closes:
//   start             -> {"hello": {"device": {...}}}       (sent unasked once the engines are open)
//   {"workload": true} -> {"workload_ms": {...}} or {"workload_error": "..."}
//   {"run": REPORT}    -> nothing; REPORT is report.json of no scenarios, the run's identity
//   {"scenario": [i, j]} -> {"result": REPORT}, REPORT holding that one scenario
// Results travel as report.json does, so what the supervisor records is what a report would read.
#include "engine_factory.h"

#include "shadowbench/harness/runner.h"

#include <functional>
#include <vector>

namespace sb::cli {

// The baselines the worker's scenarios are gated against, once the run's identity is known (the
// store's history is keyed by its branch, device and CPU model).
using BaselineFactory = std::function<BaselineLookup(const RunInfo& run)>;

// The worker's exit code: 0 when its stdin closed, kExitScenarioError when the engines cannot open
// (the reason on stderr, which the supervisor passes on).
int runWorker(const EngineOptions& engines, const std::vector<Suite>& suites, RunOptions options, const BaselineFactory& baselines);

}  // namespace sb::cli
