// `shadowbench store runs|prune|import|bench`: look after a results store (docs/store.md).
#include "commands.h"
#include "run_identity.h"
#include "store_options.h"
#include "suite_input.h"

#include "shadowbench/harness/baseline_store.h"
#include "shadowbench/reports/benchmark_read.h"
#include "shadowbench/reports/report_read.h"
#include "shadowbench/store/store.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace sb::cli {

namespace {

namespace fs = std::filesystem;

struct StoreOptions {
  std::string store;
  size_t limit = 20;
  std::optional<int> keepDays, keepRuns;
  std::string baselineDir;
  std::string branch, device, cpuModel;
  std::string benchDir, withRun;
};

std::unique_ptr<store::Store> openStore(const StoreOptions& o) {
  std::string uri = storeUri(o.store);
  if (uri.empty()) throw store::StoreError("no store: give --store URI or set SHADOWBENCH_STORE");
  return store::Store::open(uri);
}

int listRuns(const StoreOptions& o) {
  auto s = openStore(o);
  for (const store::StoredRun& r : s->runs(o.limit)) {
    std::cout << r.info.id << "  " << (r.complete ? "complete  " : "incomplete") << "  " << r.info.start << "  "
              << (r.info.branch.empty() ? "-" : r.info.branch) << "  " << r.info.commit.substr(0, 12) << "  shard " << r.info.shard << "  "
              << r.scenarios << " scenarios  exit " << (r.complete ? std::to_string(r.info.exitCode) : "-") << "  " << r.info.cpuModel
              << "\n";
  }
  return kExitOk;
}

int prune(const StoreOptions& o) {
  if (!o.keepDays && !o.keepRuns) {
    std::cerr << "error: store prune: give --keep-days N, --keep-runs N or both\n";
    return kExitBadInput;
  }
  auto s = openStore(o);
  size_t gone = s->prune({o.keepDays, o.keepRuns, ""});
  std::cout << gone << " runs pruned from " << s->where() << "\n";
  return kExitOk;
}

// Each baseline file, <dir>/<suite>/<scenario>.json, becomes a scenario of a complete run named for
// the run it was blessed from, and its blessing is recorded. Runs already in the store are left
// alone, so importing twice writes nothing twice.
int importBaselines(const StoreOptions& o) {
  fs::path dir(o.baselineDir);
  if (!fs::is_directory(dir)) throw InputError(o.baselineDir, "", "not a folder of baselines (<suite>/<scenario>.json)");
  auto s = openStore(o);
  struct Entry {
    std::string suite, scenario;
    StoredBaseline b;
  };
  std::map<std::string, std::vector<Entry>> byRun;
  for (const fs::directory_entry& suite : fs::directory_iterator(dir)) {
    if (!suite.is_directory()) continue;
    for (const fs::directory_entry& f : fs::directory_iterator(suite.path())) {
      if (f.path().extension() != ".json") continue;
      std::string suiteName = suite.path().filename().string(), name = f.path().stem().string();
      std::optional<StoredBaseline> b = loadBaseline(dir, suiteName, name);
      if (!b) continue;
      byRun["import-" + (b->blessed.runId.empty() ? suiteName + "-" + name : b->blessed.runId)].push_back({suiteName, name, *b});
    }
  }
  size_t runs = 0, scenarios = 0, skipped = 0;
  for (auto& [id, entries] : byRun) {
    if (s->run(id)) {
      skipped += entries.size();
      continue;
    }
    RunInfo run;
    run.id = run.group = id;
    run.start = run.end = entries.front().b.blessed.at;
    run.commit = entries.front().b.blessed.commit;
    run.branch = o.branch;
    run.device.name = o.device;
    run.cpuModel = o.cpuModel;
    run.host = "imported";
    run.exitCode = kExitOk;
    for (const Entry& e : entries)
      if (std::find(run.suites.begin(), run.suites.end(), e.suite) == run.suites.end()) run.suites.push_back(e.suite);
    s->beginRun(run, fs::absolute(dir).string());
    for (const Entry& e : entries) {
      ScenarioResult r;
      r.suite = e.suite;
      r.name = e.scenario;
      r.status = Status::Pass;  // it was blessed
      r.metrics = e.b.data.metrics;
      r.metricSpread = e.b.data.metricSpread;
      r.passes = e.b.data.passes;
      s->addScenario(id, r);
      s->recordBlessing({e.suite, e.scenario, id, e.b.blessed.by, e.b.blessed.why, e.b.blessed.commit, e.b.blessed.at});
      ++scenarios;
    }
    s->finishRun(run);
    ++runs;
  }
  std::cout << scenarios << " baselines imported as " << runs << " runs into " << s->where() << "; " << skipped
            << " already there\n";
  return kExitOk;
}

// A folder of Google Benchmark JSON (ci/bench) as the run <run>-bench beside the run it ran with
// (--with-run, its folder or report.json), or beside this checkout and machine. Every file is read
// before anything is written, so a malformed one leaves the store as it was.
int recordBenchmarks(const StoreOptions& o) {
  std::vector<BenchmarkFile> files = readBenchmarkFolder(o.benchDir);
  RunInfo with;
  if (!o.withRun.empty()) {
    fs::path report = fs::is_directory(o.withRun) ? fs::path(o.withRun) / "report.json" : fs::path(o.withRun);
    with = readReport(report).run;
    if (with.end.empty() || with.exitCode < 0)
      throw InputError(report.string(), "run.end", "the run did not finish (killed, or still running): record its benchmarks when it has");
  } else {
    IdentityOptions id;
    id.branch = o.branch;
    with = runIdentity({}, id);
    with.end = utcNow();
    // Named for when the benchmarks ran and where, not for this command: the same folder recorded
    // twice is one run.
    const bool lone = with.group == with.id;
    with.id = benchRunOf(with, files).start + "-" + with.host;
    if (lone) with.group.clear();
  }
  if (!o.device.empty()) with.device.name = o.device;
  const RunInfo run = benchRunOf(with, files);
  auto s = openStore(o);
  if (std::optional<store::StoredRun> had = s->run(run.id)) {
    if (!had->complete)
      throw store::StoreError(s->where() + ": run " + run.id + " is there but incomplete (an earlier recording stopped midway), so no history reads it");
    std::cout << "run " << run.id << " is already in " << s->where() << ": a run is stored once\n";
    return kExitOk;
  }
  std::vector<ScenarioResult> scenarios;
  size_t benchmarks = 0;
  for (const BenchmarkFile& f : files) {
    scenarios.push_back(f.scenario);
    benchmarks += f.scenario.passes.size();
    if (f.scenario.status != Status::Pass) std::cerr << "warning: " << f.scenario.suiteFile << ": " << f.scenario.error << "\n";
  }
  std::vector<store::Finding> found = store::recordRun(*s, run, fs::absolute(o.benchDir).string(), scenarios);
  std::cout << "stored: run " << run.id << " in " << s->where() << ", " << benchmarks << " benchmarks of " << files.size() << " binaries\n";
  for (const store::Finding& f : found)
    if (f.isNew) std::cout << newFindingLine(f) << "\n";
  return kExitOk;
}

int guarded(const std::function<int()>& f) {
  try {
    return f();
  } catch (const InputError& e) {
    printDiagnostics(e.diagnostics());
    return kExitBadInput;
  } catch (const store::StoreError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitStoreError;
  }
}

}  // namespace

Command addStoreCommand(CLI::App& app) {
  auto o = std::make_shared<StoreOptions>();
  CLI::App* sub = app.add_subcommand("store", "Look after a results store: list runs, prune, import baseline folders, record benchmarks");
  sub->require_subcommand(1);
  CLI::App* runs = sub->add_subcommand("runs", "The newest runs, complete or not");
  runs->add_option("--limit", o->limit, "How many (default 20)");
  CLI::App* pr = sub->add_subcommand("prune", "Delete old runs and everything they hold");
  pr->add_option("--keep-days", o->keepDays, "Keep runs that started in the last N days")->check(CLI::PositiveNumber);
  pr->add_option("--keep-runs", o->keepRuns, "Keep the newest N runs")->check(CLI::PositiveNumber);
  CLI::App* im = sub->add_subcommand("import", "Bring a baseline folder's blessed scenarios in as complete runs");
  im->add_option("baseline_dir", o->baselineDir, "A baseline folder (<suite>/<scenario>.json)")->required();
  im->add_option("--branch", o->branch, "The branch the baselines are from");
  im->add_option("--device", o->device, "The device they were measured on");
  im->add_option("--cpu-model", o->cpuModel, "The CPU model they were measured on (default: this machine's)");
  CLI::App* be = sub->add_subcommand("bench", "Record a folder of Google Benchmark JSON (ci/bench) as cost series beside a run");
  be->add_option("bench_dir", o->benchDir, "The folder ci/bench wrote (<binary>.json each)")->required();
  CLI::Option* withRun = be->add_option("--with-run", o->withRun, "The run they were measured with: its folder or report.json (its identity is theirs)");
  be->add_option("--branch", o->branch, "Without --with-run: the branch (default: the CI's variables, else git)")->excludes(withRun);
  be->add_option("--device", o->device, "The device the renderer's benchmarks ran on (default: --with-run's)");
  for (CLI::App* c : {runs, pr, im, be}) c->add_option("--store", o->store, "A SQLite file or a postgresql:// URI (default: $SHADOWBENCH_STORE)");
  return {sub, [o, runs, pr, im, be] {
            if (o->cpuModel.empty()) o->cpuModel = cpuModel();
            if (runs->parsed()) return guarded([&] { return listRuns(*o); });
            if (pr->parsed()) return guarded([&] { return prune(*o); });
            if (im->parsed()) return guarded([&] { return importBaselines(*o); });
            if (be->parsed()) return guarded([&] { return recordBenchmarks(*o); });
            return static_cast<int>(kExitBadInput);
          }};
}

}  // namespace sb::cli
