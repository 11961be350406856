#pragma once
// The results store (docs/store.md): every run, each scenario's status, metrics, gate and control
// verdicts, pass timings and counters, in a SQLite file or a PostgreSQL database, behind one
// interface. A run is `incomplete` from begin() until finish(); only complete runs make a history.
#include "shadowbench/harness/run_info.h"
#include "shadowbench/harness/scenario_result.h"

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
constexpr int kStoreSchemaVersion = 1;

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

// Which series a history reads: one scenario on one branch, device and CPU model. An empty branch,
// device or cpuModel matches any.
struct SeriesKey {
  std::string suite;
  std::string scenario;
  std::string branch;
  std::string device;
  std::string cpuModel;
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
  // The statuses of the scenarios stored for a run, "suite/scenario" -> status.
  std::map<std::string, Status> scenarioStatuses(const std::string& runId) const;

  // Deletes runs (and all they hold) that neither bound keeps; returns how many went.
  size_t prune(const PruneOptions& o);
  void recordBlessing(const Blessing& b);
  std::vector<Blessing> blessings(const std::string& suite, const std::string& scenario) const;

 private:
  explicit Store(std::unique_ptr<Database> db);
  std::unique_ptr<Database> mDb;
};

}  // namespace sb::store
