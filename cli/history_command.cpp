// `shadowbench history`: the series a results store holds, with the steps and drifts the history
// analysis found in them (docs/history.md); exit 1 when one is newer than a given run, so a CI step
// can gate on it.
#include "commands.h"
#include "store_options.h"

#include "shadowbench/service/api_json.h"
#include "shadowbench/store/series.h"
#include "shadowbench/store/store.h"

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace sb::cli {

namespace {

struct HistoryOptions {
  std::string store;
  store::FindingFilter filter;
  size_t runs = 20;
  bool findingsOnly = false;
  bool json = false;
  bool reanalyse = false;
  size_t window = store::AnalysisOptions{}.window;
  double alpha = store::AnalysisOptions{}.series.changePoints.alpha;
  double driftAlpha = store::AnalysisOptions{}.series.drift.alpha;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string percent(const std::optional<double>& v) {
  if (!v) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, " (%+.1f%%)", *v * 100.0);
  return buf;
}

std::string describe(const store::Finding& f) {
  char p[32];
  std::snprintf(p, sizeof p, "%.2g", f.pValue);
  if (f.kind == store::FindingKind::Step)
    return "step at run " + f.runId + " (" + f.runStart + (f.runCommit.empty() ? "" : ", commit " + f.runCommit.substr(0, 12)) + "): " + number(f.before) + " -> " + number(f.after) + percent(f.relative) +
           ", p = " + p + ", runs " + f.firstRunId + " .. " + f.lastRunId;
  return "drift over runs " + f.runId + " .. " + f.lastRunId + ": " + number(*f.slopePerRun) + " per run" +
         percent(f.relativeSlopePerRun) + ", " + number(f.before) + " -> " + number(f.after) + ", p = " + p;
}

std::string keyText(const store::SeriesKey& k) {
  return k.suite + "/" + k.scenario + "  [" + (k.branch.empty() ? "-" : k.branch) + ", " + k.device + ", Mesa " +
         (k.mesaVersion.empty() ? "-" : k.mesaVersion) + ", driver " + (k.driverVersion.empty() ? "-" : k.driverVersion) + ", " +
         k.cpuModel + "]";
}

// Every complete run analysed again, oldest first, with these settings (after an import, or to
// try another window or level); the findings are rewritten.
void reanalyse(store::Store& s, const store::AnalysisOptions& a) {
  std::vector<store::StoredRun> runs = s.runs(1000000);
  size_t n = 0;
  for (auto it = runs.rbegin(); it != runs.rend(); ++it)
    if (it->complete) s.analyseRun(it->info.id, a), ++n;
  std::cout << "analysed " << n << " runs again\n";
}

// --after and --group ask whether a run made something new: exit 1 if so.
bool gating(const HistoryOptions& o) { return !o.filter.after.empty() || !o.filter.group.empty(); }

int history(const HistoryOptions& o) {
  std::unique_ptr<store::Store> s;
  if (storeUri(o.store).empty()) {
    std::cerr << "error: history: no store: give --store URI or set SHADOWBENCH_STORE\n";
    return kExitBadInput;
  }
  if (!openNamedStore(o.store, s)) return kExitStoreError;
  try {
    if (o.reanalyse) {
      store::AnalysisOptions a;
      a.window = o.window;
      a.series.changePoints.alpha = o.alpha;
      a.series.drift.alpha = o.driftAlpha;
      reanalyse(*s, a);
    }
    std::vector<store::Finding> findings = s->findings(o.filter);
    if (o.json) {
      std::cout << service::findingsJson(findings).dump(2) << "\n";
      return gating(o) && !findings.empty() ? kExitGateFailed : kExitOk;
    }
    std::map<std::string, std::vector<const store::Finding*>> byKey;
    for (const store::Finding& f : findings) byKey[keyText(f.key) + "\t" + f.series].push_back(&f);
    if (!o.findingsOnly) {
      const store::SeriesKey* last = nullptr;
      const std::vector<store::KeyedSeries> all = store::listSeries(*s, o.filter, o.runs);
      for (const store::KeyedSeries& series : all) {
        if (!last || !(*last == series.key)) std::cout << keyText(series.key) << "\n";
        last = &series.key;
        std::cout << "  " << series.name << ":";
        for (const store::SeriesPoint& p : series.points) std::cout << " " << number(p.value);
        std::cout << "\n";
        for (const store::Finding* f : byKey[keyText(series.key) + "\t" + series.name]) std::cout << "    " << describe(*f) << "\n";
      }
    } else {
      for (const auto& [key, fs] : byKey)
        for (const store::Finding* f : fs) std::cout << key.substr(0, key.find('\t')) << "  " << fs.front()->series << "  " << describe(*f) << "\n";
    }
    std::cout << findings.size() << (findings.size() == 1 ? " finding" : " findings")
              << (o.filter.after.empty() ? "" : " newer than run " + o.filter.after)
              << (o.filter.group.empty() ? "" : " made by run group " + o.filter.group) << "\n";
    return gating(o) && !findings.empty() ? kExitGateFailed : kExitOk;
  } catch (const store::StoreError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitStoreError;
  }
}

}  // namespace

Command addHistoryCommand(CLI::App& app) {
  auto o = std::make_shared<HistoryOptions>();
  CLI::App* sub = app.add_subcommand("history", "The store's series with their change points and drifts; exit 1 with --after when one is newer");
  sub->add_option("--store", o->store, "A SQLite file or a postgresql:// URI (default: $SHADOWBENCH_STORE)");
  sub->add_option("--suite", o->filter.suite, "Only this suite");
  sub->add_option("--scenario", o->filter.scenarioGlob, "Only scenarios whose names match this glob");
  sub->add_option("--metric", o->filter.seriesGlob, "Only series matching this glob (a metric key, pass_ms/<pass>, pass_ratio/<pass>)");
  sub->add_option("--branch", o->filter.branch, "Only this branch");
  sub->add_option("--after", o->filter.after, "Only findings newer than this run; exit 1 if there is one");
  sub->add_option("--group", o->filter.group, "Only findings the runs of this run group made (its shards); exit 1 if there is one");
  sub->add_option("--runs", o->runs, "How many of each series' latest values to print (default 20)")->check(CLI::Range(1, 100000));
  sub->add_flag("--findings-only", o->findingsOnly, "Print the findings, not the series");
  sub->add_flag("--json", o->json, "Print the findings as a JSON array (docs/history.md), not the series");
  CLI::Option* reanalyse =
      sub->add_flag("--reanalyse", o->reanalyse, "Analyse every complete run again first, oldest first, with --window, --alpha and --drift-alpha");
  // Each needs --reanalyse: without it nothing is analysed, and a setting must not be taken and ignored.
  sub->add_option("--window", o->window, "With --reanalyse: runs per analysis window (default 60)")->check(CLI::Range(2, 100000))->needs(reanalyse);
  sub->add_option("--alpha", o->alpha, "With --reanalyse: each change point's significance level (default 0.00002)")
      ->check(CLI::Range(1e-12, 0.5))
      ->needs(reanalyse);
  sub->add_option("--drift-alpha", o->driftAlpha, "With --reanalyse: each drift's significance level (default 0.0001)")
      ->check(CLI::Range(1e-12, 0.5))
      ->needs(reanalyse);
  return {sub, [o] { return history(*o); }};
}

}  // namespace sb::cli
