#pragma once
// The supervisor side of a run (docs/reliability.md, "Crash isolation"): the renderer and the
// reference run in a worker process (run_worker.h) that keeps its device from one scenario to the
// next. When the worker dies (a driver crash), the scenario it was running is recorded as `error`
// with the signal and its last output, and a new worker takes the next scenario; a worker that gives
// no answer within the scenario's time_limit_s (and a grace) is killed the same way, so a hang inside
// a Vulkan call costs one scenario, not the run. SIGINT and SIGTERM stop the run between answers:
// the finished scenarios stay in the reports and the run says it was interrupted.
#include "shadowbench/harness/runner.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sb::cli {

class WorkerProcess;

class Supervisor {
 public:
  // `workerArgv`: the worker's command line (this binary, `run`, the run's arguments, `--worker`).
  explicit Supervisor(std::vector<std::string> workerArgv);
  ~Supervisor();

  // Starts the first worker and returns its device; nothing when it could not open its engines
  // (it has printed why), with the exit code to stop with in `exitCode`.
  std::optional<EngineDevice> start(int& exitCode);
  // The machine workload, measured in the worker on its device (machine_workload.h).
  std::map<std::string, double> workload(std::string& error);

  // Every selected scenario, one at a time, to the sink as each finishes, as runSuites does.
  RunSummary run(const std::vector<Suite>& suites, const RunOptions& options, ResultSink& sink);

 private:
  // A new worker, greeted: its device, or nothing with why (its last output included) and, when it
  // exited, waitpid's status.
  std::optional<EngineDevice> launch(std::string& why, std::optional<int>& exitStatus);
  ScenarioResult runOne(const Suite& suite, size_t i, size_t j);

  std::vector<std::string> mArgv;
  std::unique_ptr<WorkerProcess> mWorker;
  std::string mRunReport;  // the {"run": ...} request each new worker is given
  int mInterruptedBy = 0;
};

}  // namespace sb::cli
