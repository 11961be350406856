#pragma once
// The runner: suites → scenarios → frames. Per scenario: warm-up frames, timed frames, references,
// metrics, gates, then each known_bad control the same way. One scenario's failure (an exception:
// device lost, bad asset, time limit) marks it `error` with the reason and the rest go on; each
// finished scenario goes to the sink at once, so a crash loses only the scenario in flight.
#include "shadowbench/harness/engines.h"
#include "shadowbench/harness/gates.h"
#include "shadowbench/harness/measure.h"
#include "shadowbench/harness/run_info.h"
#include "shadowbench/harness/scenario_result.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sb {

struct RunOptions {
  std::string scenarioGlob = "*";  // fnmatch pattern on scenario names
  uint32_t shardIndex = 0;         // 0-based; scenario i runs on shard i mod shardCount
  uint32_t shardCount = 1;
  std::filesystem::path outDir;    // images go under outDir/<suite>/<scenario>/; empty: none
  uint32_t maxReruns = 1;          // an inconclusive scenario is rerun with twice the frames, this often
  // Only what the gates read: no known_bad controls, no further seed offsets, no curves, and without a
  // baseline no timing-only frames (no cost gate can decide without one). For mutation
  // testing (ci/mutants), where the question is only whether a gate fails; such a run cannot show
  // that its gates have power, so it is never kept in a store.
  bool gatesOnly = false;
  MeasureOptions measure;
  RunInfo run;  // handed to the sinks; the runner fills in its end and exit code
};

// Where results go as the run makes them: the report files, the results store. A sink that cannot
// take the run at all (a store it cannot write) throws from runBegin, before any work is done.
class ResultSink {
 public:
  virtual ~ResultSink() = default;
  virtual void runBegin(const RunInfo&) {}
  virtual void scenarioDone(const ScenarioResult& result) = 0;
  // After the last scenario, with the run's end and exit code.
  virtual void runFinish(const RunInfo&) {}
};

// Hands every event to each sink in turn.
class SinkList : public ResultSink {
 public:
  explicit SinkList(std::vector<ResultSink*> sinks) : mSinks(std::move(sinks)) {}
  void runBegin(const RunInfo& run) override {
    for (ResultSink* s : mSinks) s->runBegin(run);
  }
  void scenarioDone(const ScenarioResult& r) override {
    for (ResultSink* s : mSinks) s->scenarioDone(r);
  }
  void runFinish(const RunInfo& run) override {
    for (ResultSink* s : mSinks) s->runFinish(run);
  }

 private:
  std::vector<ResultSink*> mSinks;
};

// Where baselines come from; returns nothing for a scenario without one.
using BaselineLookup = std::function<std::optional<BaselineScenario>(const Suite& suite, const Scenario& scenario)>;

struct RunSummary {
  std::vector<ScenarioResult> results;
  int exitCode = 0;
};

// Scenarios the options select, in suite order: (suite index, scenario index).
std::vector<std::pair<size_t, size_t>> selectScenarios(const std::vector<Suite>& suites, const RunOptions& o);

// A result that names the scenario (suite, file, name, description) and holds nothing measured yet.
ScenarioResult resultOf(const Suite& suite, const Scenario& scenario);

// One scenario of a suite, whatever happens in it: an exception makes it `error` with the reason.
// What runSuites does for each selected scenario, and what a worker process does for its supervisor.
ScenarioResult runScenario(const Suite& suite, const Scenario& scenario, RendererEngine& renderer, ReferenceEngine& reference,
                           const BaselineLookup& baselines, const RunOptions& options);

RunSummary runSuites(const std::vector<Suite>& suites, RendererEngine& renderer, ReferenceEngine& reference,
                     const BaselineLookup& baselines, const RunOptions& options, ResultSink& sink);

// 0 all pass, 1 a gate failed or a control passed, 3 an error and no failure, 4 only inconclusive
// results remained (docs/exit-codes.md).
int exitCodeFor(const std::vector<ScenarioResult>& results);
// A run a signal stopped exits as a shell reports a process that signal ended: 128 + its number
// (130 for SIGINT, 143 for SIGTERM), whatever the finished scenarios' verdicts.
int interruptedExitCode(int signal);
// A run's exit code as its reports give it: the signal's when one stopped it, else exitCodeFor.
int runExitCode(const RunInfo& run, const std::vector<ScenarioResult>& results);
// "SIGINT" or "SIGTERM", the signals that stop a run (report.json's run.interrupted_by); empty for
// any other number.
std::string_view interruptSignalName(int signal);

}  // namespace sb
