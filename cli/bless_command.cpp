// `shadowbench bless RUN_DIR`: makes a run's results the baseline, recording who, why and the commit.
// By default only scenarios that failed or have no baseline yet; --all for every measured one.
#include "commands.h"
#include "store_options.h"
#include "suite_input.h"

#include "shadowbench/harness/baseline_store.h"
#include "shadowbench/reports/report_read.h"
#include "shadowbench/store/store.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <fnmatch.h>

#include <cstdlib>
#include <iostream>
#include <memory>

namespace sb::cli {

namespace {

struct BlessOptions {
  std::string runDir;
  std::string baselineDir;  // empty: baselines/ beside each scenario's suite file
  std::string glob = "*";
  std::string why;
  std::string by;
  std::string store;  // empty: SHADOWBENCH_STORE, else none
  bool all = false;
};

std::string whoAmI() {
  for (const char* var : {"SHADOWBENCH_USER", "GITLAB_USER_LOGIN", "GITHUB_ACTOR", "USER"}) {
    if (const char* v = std::getenv(var); v && *v) return v;
  }
  return "unknown";
}

int runBless(const BlessOptions& o) {
  ReadReport report;
  try {
    report = readReport(std::filesystem::path(o.runDir) / "report.json");
  } catch (const InputError& e) {
    printDiagnostics(e.diagnostics());
    return kExitBadInput;
  }
  BlessInfo info{o.by.empty() ? whoAmI() : o.by, o.why, report.run.commit, utcNow(), report.run.id};
  // The store hears of each blessing too, so its history says why a baseline moved; opened first, so
  // a store that cannot be written stops the blessing before any file changes.
  std::unique_ptr<store::Store> resultStore;
  if (!openNamedStore(o.store, resultStore)) return kExitStoreError;
  size_t blessed = 0, skipped = 0;
  for (const ScenarioResult& s : report.scenarios) {
    if (fnmatch(o.glob.c_str(), s.name.c_str(), 0) != 0) continue;
    std::filesystem::path dir = o.baselineDir.empty() ? defaultBaselineDir(s.suiteFile) : std::filesystem::path(o.baselineDir);
    if (s.status == Status::Error) {
      std::cout << "skip  " << s.suite << "/" << s.name << ": errored, nothing was measured\n";
      ++skipped;
      continue;
    }
    bool isNew = !std::filesystem::exists(baselineFile(dir, s.suite, s.name));
    if (!o.all && !isNew && s.status != Status::Fail) {
      ++skipped;
      continue;
    }
    StoredBaseline b;
    b.data.metrics = s.metrics;
    b.data.passes = s.passes;
    b.data.metricSpread = s.metricSpread;
    b.blessed = info;
    saveBaseline(dir, s.suite, s.name, b);
    if (resultStore) {
      try {
        resultStore->recordBlessing({s.suite, s.name, info.runId, info.by, info.why, info.commit, info.at});
      } catch (const std::exception& e) {
        std::cerr << "error: --store: " << e.what() << " (the baseline file is written)\n";
        return kExitStoreError;
      }
    }
    std::cout << "bless " << s.suite << "/" << s.name << " (" << (isNew ? "new" : toString(s.status)) << ") -> "
              << baselineFile(dir, s.suite, s.name).string() << "\n";
    ++blessed;
  }
  std::cout << blessed << " blessed, " << skipped << " left as they were (by " << info.by << ", commit "
            << (info.commit.empty() ? "unknown" : info.commit) << ")\n";
  return kExitOk;
}

}  // namespace

Command addBlessCommand(CLI::App& app) {
  auto o = std::make_shared<BlessOptions>();
  CLI::App* sub = app.add_subcommand("bless", "Make a run's results the baseline (failing or new scenarios by default)");
  sub->add_option("run_dir", o->runDir, "The run's output folder (holding report.json)")->required();
  sub->add_option("--why", o->why, "Why this becomes the baseline (recorded)")->required();
  sub->add_option("--baseline", o->baselineDir, "Baseline folder (default: baselines/ beside each suite file)");
  sub->add_option("--scenario", o->glob, "Only scenarios whose names match this glob");
  sub->add_option("--by", o->by, "Who blesses (default: $USER)");
  sub->add_option("--store", o->store, "Also record each blessing in this results store (default: $SHADOWBENCH_STORE)");
  sub->add_flag("--all", o->all, "Bless every measured scenario, not only failing or new ones");
  return {sub, [o] { return runBless(*o); }};
}

}  // namespace sb::cli
