#pragma once
// The results store (docs/store.md): every run, each scenario's status, metrics, gate and control
// verdicts, pass timings and counters, in a SQLite file or a PostgreSQL database, behind one
// interface. A run is `incomplete` from begin() until finish(); only complete runs make a history.
#include "shadowbench/harness/run_info.h"
#include "shadowbench/harness/scenario_result.h"
#include "shadowbench/store/series_analysis.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb::store {

class Database;

// The store's schema version this build writes. A store with a higher one was written by a newer
// shadowbench and is refused, never altered.
constexpr int kStoreSchemaVersion = 2;

// Anything the store cannot do (open, migrate, write), naming the store ("where") and what failed.
struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A stored run as listings show it.
struct StoredRun {
  RunInfo info;
  bool complete = false;
  std::string runDir;  // the run folder as the writer saw it (a local store's artefacts)
  int64_t scenarios = 0;
};

// Which series a history reads: one scenario on one branch, device and CPU model, and for the
// history analysis also one driver and Mesa version (a new one starts a new series rather than a
// change point). An empty field other than suite and scenario matches any, unless `exact`.
struct SeriesKey {
  std::string suite;
  std::string scenario;
  std::string branch;
  std::string device;
  std::string cpuModel;
  std::string driverVersion;
  std::string mesaVersion;
  bool exact = false;  // empty fields match only empty ones: a run with no branch is a series of its own
  bool operator==(const SeriesKey&) const = default;
};

// One complete run's values of a scenario, oldest first in a history.
struct HistoryEntry {
  std::string runId;
  std::string commit;
  std::string start;
  Status status = Status::Error;
  MetricMap metrics;
  std::map<std::string, double> metricSpread;
  std::map<std::string, PassStats> passes;
  std::map<std::string, double> workloadMs;  // the run's machine workload (harness/machine_workload.h)
};

struct GateThreshold {
  std::string name, metric, comparison;
  double threshold = 0.0;
};

// What the history analysis found in one series (docs/history.md).
enum class FindingKind { Step, Drift };
const char* toString(FindingKind k);

struct Finding {
  SeriesKey key;       // every field set
  std::string series;  // a gated metric's key, pass_ms/<pass> or pass_ratio/<pass> (series.h)
  FindingKind kind = FindingKind::Step;
  std::string runId;       // a step: the first run after it; a drift: the first run it spans
  std::string runStart;    // that run's start
  std::string runCommit;   // and its commit (read with the finding; not stored with it)
  std::string firstRunId;  // the runs the test compared, first and last
  std::string lastRunId;
  double before = 0.0, after = 0.0;  // a step: the means on either side; a drift: the line at its ends
  double absolute = 0.0;             // after - before
  std::optional<double> relative;    // absolute / |before|; none where before is 0
  double pValue = 1.0;
  std::optional<double> slopePerRun, relativeSlopePerRun;  // drifts only
  std::string foundBy;  // the run whose recording found it
  bool isNew = false;   // from analyseRun: no earlier analysis had found it (not stored)
};

// The history analysis's settings (docs/history.md): how many of a series' latest runs each
// recorded run re-analyses, and the tests' own (series_analysis.h). The store's change-point level
// is stricter than the library's per-series default: a nightly run adds a value to about 200
// series, and at 0.00002 they raise about 0.04 false change points a run between them (0.0005
// would raise one every other run), while a 20% step is still found within 5 runs in 96% of cases.
// Its drift level likewise: at the library's 0.001, 0.06% of flat 30-run windows show a false drift,
// about 0.1 a run over 200 series; at 0.0001 none did in 20,000 windows, and a drift of 1% a run
// over 30 runs in 5% noise is still found in 99% (store/tests/test_drift.cpp).
constexpr double kStoreChangePointAlpha = 0.00002;
constexpr double kStoreDriftAlpha = 0.0001;
struct AnalysisOptions {
  AnalysisOptions() {
    series.changePoints.alpha = kStoreChangePointAlpha;
    series.drift.alpha = kStoreDriftAlpha;
  }
  size_t window = 60;
  SeriesAnalysisOptions series;
};

struct FindingFilter {
  std::string suite;         // empty: any
  std::string scenarioGlob;  // fnmatch; empty: any
  std::string seriesGlob;    // fnmatch; empty: any
  std::string branch;        // empty: any
  std::string after;         // a run id: only findings whose run started after that run's start
  std::string group;         // a run group: only findings its runs made (a step's first run after it, a drift's last run)
};

struct PruneOptions {
  std::optional<int> keepDays;  // runs that started longer ago go
  std::optional<int> keepRuns;  // the newest this many runs stay
  std::string now;              // ISO 8601; empty: the clock
};

struct Blessing {
  std::string suite, scenario, runId, by, why, commit, at;
};

class Store {
 public:
  // A postgresql:// or postgres:// URI, or a SQLite file path (created if absent; `sqlite:` may
  // prefix it). Applies the missing migrations; refuses a newer schema.
  static std::unique_ptr<Store> open(const std::string& uri);
  ~Store();

  int schemaVersion() const;
  std::string where() const;

  // The run, incomplete. The same id twice is refused: a run is written once.
  void beginRun(const RunInfo& run, const std::string& runDir);
  // One scenario, with everything it measured, in one transaction. A scenario already stored for
  // this run (a retried write) is refused, so nothing is written twice.
  void addScenario(const std::string& runId, const ScenarioResult& r);
  // Marks the run complete with its end and exit code.
  void finishRun(const RunInfo& run);

  std::vector<StoredRun> runs(size_t limit = 100) const;  // newest first, complete or not
  std::optional<StoredRun> run(const std::string& id) const;
  // The scenario's values in the last `lastRuns` complete runs of its series, oldest first;
  // `excludeRun` (this run) is left out. With `baselinesOnly`, only runs in which the scenario
  // passed or whose result of it was blessed: a regression is no baseline until someone accepts it.
  // With `metrics`, only those metric keys are read (a gate's baseline needs a few of a scenario's
  // hundred and more; reading them all from 1,000 runs takes a second); null reads every metric.
  std::vector<HistoryEntry> history(const SeriesKey& key, size_t lastRuns, const std::string& excludeRun = "",
                                    bool baselinesOnly = false, const std::vector<std::string>* metrics = nullptr) const;
  // Analyses every series of every scenario of a complete run over the last `window` runs of the
  // series (the run among them), and replaces what earlier analyses found inside that window: a
  // step or drift is revised while it is recent and kept as found once it has left the window. One
  // transaction per scenario. Returns what this analysis found.
  std::vector<Finding> analyseRun(const std::string& runId, const AnalysisOptions& o = {});
  // Stored findings, oldest run first.
  std::vector<Finding> findings(const FindingFilter& f = {}) const;
  // The metrics the scenario's own gates (not its controls') read in that run.
  std::vector<std::string> gatedMetrics(const std::string& runId, const std::string& suite, const std::string& scenario) const;
  // Those gates themselves (name, metric, comparison, threshold), for charts that draw them.
  std::vector<GateThreshold> gateThresholds(const std::string& runId, const std::string& suite, const std::string& scenario) const;
  // The series keys (exact) complete runs hold, matching the filter's suite, scenario and branch.
  std::vector<SeriesKey> seriesKeys(const FindingFilter& f = {}) const;

  // The statuses of the scenarios stored for a run, "suite/scenario" -> status.
  std::map<std::string, Status> scenarioStatuses(const std::string& runId) const;

  // A file of the run's folder kept in the store (a run fed over the network: report.html, previews),
  // by its path relative to the folder. The same path twice is refused.
  void addArtefact(const std::string& runId, const std::string& path, const std::string& bytes);
  std::optional<std::string> artefact(const std::string& runId, const std::string& path) const;
  std::vector<std::string> artefactPaths(const std::string& runId) const;

  // Deletes runs (and all they hold) that neither bound keeps; returns how many went.
  size_t prune(const PruneOptions& o);
  void recordBlessing(const Blessing& b);
  std::vector<Blessing> blessings(const std::string& suite, const std::string& scenario) const;

 private:
  explicit Store(std::unique_ptr<Database> db);
  std::unique_ptr<Database> mDb;
};

// A run recorded whole (a folder of benchmarks): begun, its scenarios, finished, analysed; returns
// what the analysis found. A failure leaves the run incomplete, which no history reads.
std::vector<Finding> recordRun(Store& store, const RunInfo& run, const std::string& runDir, const std::vector<ScenarioResult>& scenarios,
                               const AnalysisOptions& o = {});

}  // namespace sb::store
