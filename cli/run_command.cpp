// `shadowbench run SUITE...`: every selected scenario through the renderer and the reference,
// metrics, gates and controls; report.json, report.html, benchmark.json and junit.xml after each scenario.
#include "commands.h"
#include "embree_workload.h"
#include "engine_factory.h"
#include "run_identity.h"
#include "run_supervisor.h"
#include "run_worker.h"
#include "store_options.h"
#include "suite_input.h"

#include "shadowbench/harness/baseline_store.h"
#include "shadowbench/harness/machine_workload.h"
#include "shadowbench/harness/runner.h"
#include "shadowbench/reports/report_files.h"
#include "shadowbench/reports/report_json.h"
#include "shadowbench/scene/suite_parser.h"
#include "shadowbench/store/history_baseline.h"
#include "shadowbench/store/store_sink.h"
#include "worker_process.h"

#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>

namespace sb::cli {

namespace {

struct RunCommandOptions {
  std::vector<std::string> suites;
  std::string out = "out/run";
  std::string glob = "*";
  std::string baseline;  // empty: baselines/ beside each suite
  std::string store;  // empty: SHADOWBENCH_STORE, else no store
  bool baselineFromStore = false;
  bool gatesOnly = false;
  bool inProcess = false;  // no worker process: a crash or hang in the renderer ends the run
  bool worker = false;     // this process is a supervised run's worker (run_worker.h)
  size_t baselineRuns = kDefaultBaselineRuns;
  std::optional<size_t> analysisWindow;  // the store's history analysis (docs/history.md)
  std::optional<double> analysisAlpha;
  std::optional<double> analysisDriftAlpha;
  IdentityOptions identity;
  EngineOptions engines;
};

bool parseShard(const std::string& s, uint32_t& k, uint32_t& n) {
  unsigned a = 0, b = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%u/%u%c", &a, &b, &tail) != 2 || b == 0 || a == 0 || a > b) return false;
  k = a - 1;
  n = b;
  return true;
}

// Prints one line per scenario as it finishes, and keeps the report files current. Each result
// gets the values of the baseline its gates compared with, for report.html to show beside the run's.
class ConsoleAndReport : public ResultSink {
 public:
  explicit ConsoleAndReport(ReportFilesSink& report) : mReport(report) {}
  void runBegin(const RunInfo& run) override { mReport.runBegin(run); }
  void runFinish(const RunInfo& run) override { mReport.runFinish(run); }
  void scenarioDone(const ScenarioResult& r) override {
    std::cout << toString(r.status) << "  " << r.suite << "/" << r.name << " (" << static_cast<int>(r.seconds + 0.5) << " s)";
    if (r.status == Status::Error) std::cout << ": " << r.error;
    std::cout << "\n";
    for (const GateResult& g : r.gates)
      if (g.verdict != Verdict::Pass) std::cout << "      gate " << g.name << " " << toString(g.verdict) << ": " << g.reason << "\n";
    for (const ControlResult& c : r.controls)
      if (c.verdict != ControlVerdict::FailsAsExpected) std::cout << "      control " << c.name << " " << toString(c.verdict) << (c.error.empty() ? "" : ": " + c.error) << "\n";
    std::cout.flush();
    mReport.scenarioDone(r);
    // Said when it happens, once per new error: the run goes on, and the next scenario's write tries again.
    const std::string& error = mReport.writeError();
    if (!error.empty() && error != mReported) {
      std::cerr << "error: the report files could not be written: " << error
                << " (they hold the results of the last write that succeeded; each later scenario tries again)\n";
    }
    mReported = error;
  }

 private:
  ReportFilesSink& mReport;
  std::string mReported;
};

// A scenario's blessed baseline: --baseline, else baselines/ beside its suite.
std::optional<StoredBaseline> folderBaseline(const std::string& baselineDir, const Suite& suite, const Scenario& scenario) {
  const std::filesystem::path dir = baselineDir.empty() ? defaultBaselineDir(suite.file) : std::filesystem::path(baselineDir);
  return loadBaseline(dir, suite.name, scenario.name);
}

// A scenario's baseline from the store: its history on this branch, device and CPU model, reading
// only the metrics its baseline gates name.
BaselineScenario historyBaseline(const store::Store& s, const RunInfo& run, size_t runs, const HistoryOptions& history, const Suite& suite,
                                 const Scenario& scenario) {
  store::SeriesKey key{suite.name, scenario.name, run.branch, run.device.name, run.cpuModel, run.device.driverVersion, run.device.mesaVersion};
  const std::vector<std::string> keys = baselineMetricKeys(scenario);
  return store::baselineFromHistory(s.history(key, runs, run.id, true, &keys), history);
}

// What the store could not take, and the exit code that follows: a failed gate stays the headline;
// otherwise the lost history is.
int storeOutcome(const store::StoreSink& sink, const store::Store& s, const RunInfo& run, int exitCode) {
  for (const std::string& e : sink.errors()) std::cerr << "error: --store: " << e << "\n";
  if (exitCode >= kExitSignalBase) {
    std::cerr << "the run stays incomplete in " << s.where() << ", with the scenarios that finished\n";
    return exitCode;
  }
  if (sink.errors().empty()) {
    std::cout << "stored: run " << run.id << " in " << s.where() << "\n";
    for (const store::Finding& f : sink.findings())
      if (f.isNew) std::cout << newFindingLine(f) << "\n";
    return exitCode;
  }
  std::cerr << "error: --store: the run stays incomplete in " << s.where() << " (the report files hold every result)\n";
  return exitCode == kExitGateFailed ? kExitGateFailed : kExitStoreError;
}

// The lookup the gates' baselines come from: the store's history with --baseline-from-store, else
// the baseline folder.
BaselineLookup baselineLookup(const RunCommandOptions& o, const store::Store* resultStore, const RunInfo& run, const HistoryOptions& history) {
  return [&o, resultStore, run, history](const Suite& suite, const Scenario& scenario) -> std::optional<BaselineScenario> {
    if (o.baselineFromStore) return historyBaseline(*resultStore, run, o.baselineRuns, history, suite, scenario);
    std::optional<StoredBaseline> b = folderBaseline(o.baseline, suite, scenario);
    if (!b) return std::nullopt;
    BaselineScenario with = std::move(b->data);
    with.source = b->blessed;
    return with;
  };
}

// This binary with the run's own arguments and --worker: the worker reads the same suites and options.
std::vector<std::string> workerArgv() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::string> argv{ec ? std::string("/proc/self/exe") : self.string()};
  for (const std::string& a : commandLine()) argv.push_back(a);
  argv.push_back("--worker");
  return argv;
}

int runRun(const RunCommandOptions& o) {
  RunOptions ro;
  ro.scenarioGlob = o.glob;
  if (!parseShard(o.identity.shard, ro.shardIndex, ro.shardCount)) {
    std::cerr << "error: --shard: expected K/N with 1 <= K <= N, got \"" << o.identity.shard << "\"\n";
    return kExitBadInput;
  }
  if (o.worker && o.inProcess) {
    std::cerr << "error: --worker: a worker is the process --in-process runs without\n";
    return kExitBadInput;
  }
  std::optional<std::vector<Suite>> read = readSuites(o.suites);
  if (!read) return kExitBadInput;
  std::vector<Suite>& suites = *read;
  std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  ro.outDir = out;

  if ((o.analysisWindow || o.analysisAlpha || o.analysisDriftAlpha) && storeUri(o.store).empty()) {
    std::cerr << "error: --analysis-" << (o.analysisWindow ? "window" : o.analysisAlpha ? "alpha" : "drift-alpha")
              << ": the history analysis runs in a store: give --store URI or set SHADOWBENCH_STORE\n";
    return kExitBadInput;
  }
  if (o.gatesOnly && !storeUri(o.store).empty()) {
    std::cerr << "error: --gates-only: a run without its controls and seed spread is not kept in a store: leave out "
              << (o.store.empty() ? "SHADOWBENCH_STORE" : "--store") << "\n";
    return kExitBadInput;
  }
  ro.gatesOnly = o.gatesOnly;
  if (o.baselineFromStore && storeUri(o.store).empty()) {
    std::cerr << "error: --baseline-from-store: no store: give --store URI or set SHADOWBENCH_STORE\n";
    return kExitBadInput;
  }
  // The suite's cost gates share its family-wise significance level (history_gate.h).
  HistoryOptions history;
  history.alpha = perGateAlpha(kDefaultFamilyAlpha, std::max<size_t>(1, costGateCount(suites)));
  std::unique_ptr<store::Store> resultStore;
  if (o.worker) {
    // The worker reads the store only for its scenarios' baselines; the supervisor writes the run.
    if (o.baselineFromStore && !openNamedStore(o.store, resultStore)) return kExitStoreError;
    return runWorker(o.engines, suites, ro, [&](const RunInfo& run) { return baselineLookup(o, resultStore.get(), run, history); });
  }
  // The store first: a store that cannot be opened (or is newer than this build) stops the run
  // before any work, with nothing written to it.
  if (!openNamedStore(o.store, resultStore)) return kExitStoreError;

  ro.run = runIdentity(o.suites, o.identity);
  std::optional<Engines> engines;
  std::optional<InterruptGuard> interrupts;
  std::optional<Supervisor> supervisor;
  // Before any scenario, on the same device and in the process that renders them: the yardstick cost
  // series are also read against (machine_workload.h). A renderer that cannot draw it will fail the
  // scenarios too, and say why there; the run goes on without the yardstick.
  std::string workloadError;
  if (o.inProcess) {
    engines = makeEngines(o.engines);
    if (!engines) return kExitScenarioError;
    ro.run.device = engines->renderer->device();
    try {
      ro.run.workloadMs = measureMachineWorkload(*engines->renderer, embreeWorkloadLoop());
    } catch (const std::exception& e) {
      workloadError = e.what();
    }
  } else {
    interrupts.emplace();
    supervisor.emplace(workerArgv());
    int code = kExitScenarioError;
    std::optional<EngineDevice> device = supervisor->start(code);
    if (!device) return code;
    ro.run.device = *device;
    ro.run.workloadMs = supervisor->workload(workloadError);
  }
  if (!workloadError.empty()) std::cerr << "warning: the machine workload failed, costs will have no machine ratio: " << workloadError << "\n";
  ReportFilesSink report(out, ro.run, HtmlOptions{o.out, "shadowbench", o.baseline});
  // The runner puts the baseline the gates compared with in each result, so report.html shows that
  // one: with --baseline-from-store the history, not a folder baseline that may also exist.
  ConsoleAndReport console(report);
  std::optional<store::StoreSink> storeSink;
  std::vector<ResultSink*> sinks{&console};
  store::AnalysisOptions analysis;
  if (o.analysisWindow) analysis.window = *o.analysisWindow;
  if (o.analysisAlpha) analysis.series.changePoints.alpha = *o.analysisAlpha;
  if (o.analysisDriftAlpha) analysis.series.drift.alpha = *o.analysisDriftAlpha;
  if (resultStore) sinks.push_back(&storeSink.emplace(*resultStore, std::filesystem::absolute(out).string(), analysis));
  SinkList sink(sinks);
  RunSummary summary;
  try {
    if (supervisor) {
      summary = supervisor->run(suites, ro, sink);
    } else {
      summary = runSuites(suites, *engines->renderer, *engines->reference, baselineLookup(o, resultStore.get(), ro.run, history), ro, sink);
      if (const std::string v = engines->renderer->validationSummary(); !v.empty()) std::cerr << v << "\n";
    }
  } catch (const store::StoreError& e) {  // from runBegin: nothing has run yet
    std::cerr << "error: --store: " << e.what() << "\n";
    return kExitStoreError;
  }
  if (summary.exitCode >= kExitSignalBase) {
    std::cerr << "interrupted by " << interruptSignalName(summary.exitCode - kExitSignalBase) << ": the " << summary.results.size()
              << " finished scenarios are in the reports, the rest did not run\n";
  }
  const bool reportWhole = report.writeError().empty();
  if (reportWhole) {
    std::cout << "report: " << (out / "report.html").string() << " (also report.json, junit.xml, benchmark.json in " << out.string() << ")\n";
  } else {
    std::cerr << "error: the report files in " << out.string() << " lack results: " << report.writeError()
              << "; they hold those of the last write that succeeded\n";
  }
  const int code = storeSink ? storeOutcome(*storeSink, *resultStore, ro.run, summary.exitCode) : summary.exitCode;
  // As with the store, a failed gate (or a signal) stays the headline; otherwise the incomplete record is.
  return reportWhole || code == kExitGateFailed || code >= kExitSignalBase ? code : kExitScenarioError;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* sub = app.add_subcommand("run", "Run suites: render, compare with the reference, gate, report");
  sub->add_option("suites", o->suites, "Suite files")->required();
  sub->add_option("--out", o->out, "Output folder (report.json, junit.xml, images)");
  sub->add_option("--scenario", o->glob, "Only scenarios whose names match this glob");
  sub->add_option("--baseline", o->baseline, "Baseline folder (default: baselines/ beside each suite)");
  sub->add_option("--shard", o->identity.shard, "Run shard K of N (1-based), e.g. 2/4");
  sub->add_option("--store", o->store, "Results store: a SQLite file or a postgresql:// URI (default: $SHADOWBENCH_STORE; none)");
  sub->add_flag("--baseline-from-store", o->baselineFromStore,
                "Gates compare with the last runs of the same suite, scenario, branch, device and CPU model in the store, not a baseline folder");
  sub->add_flag("--gates-only", o->gatesOnly,
                "Render only what the gates read: no known_bad controls, seed offsets or curves (mutation testing; not kept in a store)");
  sub->add_option("--baseline-runs", o->baselineRuns, "How many earlier runs --baseline-from-store reads (default 20)")->check(CLI::Range(1, 1000));
  sub->add_option("--analysis-window", o->analysisWindow, "With a store: runs each series' change points and drift are found over (default 60)")
      ->check(CLI::Range(2, 100000));
  sub->add_option("--analysis-alpha", o->analysisAlpha, "With a store: each change point's significance level (default 0.00002, docs/history.md)")
      ->check(CLI::Range(1e-12, 0.5));
  sub->add_option("--analysis-drift-alpha", o->analysisDriftAlpha, "With a store: each drift's significance level (default 0.0001, docs/history.md)")
      ->check(CLI::Range(1e-12, 0.5));
  sub->add_option("--branch", o->identity.branch, "The branch the run is from (default: the CI's variables, else git)");
  sub->add_option("--run-group", o->identity.group, "Ties the shards of one run together (default: $SHADOWBENCH_RUN_GROUP, the CI's pipeline id, else the run's id)");
  sub->add_flag("--in-process", o->inProcess,
                "Render in this process, not a supervised worker: a crash or hang in the renderer or driver then ends the whole run (for debuggers)");
  // Internal: the supervised run starts its worker processes with the run's arguments and this.
  sub->add_flag("--worker", o->worker)->group("");
  sub->add_option("--device", o->engines.device, "Vulkan device name or index");
  sub->add_option("--cache", o->engines.cache, "Reference cache folder");
  return {sub, [o] { return runRun(*o); }};
}

}  // namespace sb::cli
