#include "migrations.h"

#include "shadowbench/store/store.h"

#include <regex>

namespace sb::store {

namespace {

// Column names avoid SQL keywords (commit, by, pass, ...) that either backend reserves.
const char* const kMigrations[] = {
    // 1: runs, their scenarios and everything a scenario measured; blessings.
    R"(
CREATE TABLE runs (
  id TEXT PRIMARY KEY,
  run_group TEXT NOT NULL,
  complete INTEGER NOT NULL DEFAULT 0,
  suites TEXT NOT NULL,
  suite_hash TEXT NOT NULL,
  commit_sha TEXT NOT NULL,
  branch TEXT NOT NULL,
  device TEXT NOT NULL,
  driver TEXT NOT NULL,
  driver_version TEXT NOT NULL,
  mesa_version TEXT NOT NULL,
  host TEXT NOT NULL,
  cpu_model TEXT NOT NULL,
  shard TEXT NOT NULL,
  started_at TEXT NOT NULL,
  ended_at TEXT,
  exit_code INTEGER,
  run_dir TEXT NOT NULL,
  shadowbench_version TEXT NOT NULL
);
CREATE INDEX runs_series ON runs (complete, branch, device, cpu_model, started_at);
CREATE INDEX runs_group ON runs (run_group);
CREATE TABLE scenarios (
  id {id},
  run_id TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  suite TEXT NOT NULL,
  name TEXT NOT NULL,
  status TEXT NOT NULL,
  error TEXT NOT NULL,
  seconds {real} NOT NULL,
  load_1m {real},
  UNIQUE (run_id, suite, name)
);
CREATE INDEX scenarios_series ON scenarios (suite, name);
CREATE TABLE metrics (
  scenario_id BIGINT NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,
  metric TEXT NOT NULL,
  value {real},
  note TEXT NOT NULL,
  spread {real},
  PRIMARY KEY (scenario_id, metric)
);
CREATE TABLE passes (
  scenario_id BIGINT NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,
  pass_name TEXT NOT NULL,
  median_ms {real} NOT NULL,
  samples_ms TEXT NOT NULL,
  PRIMARY KEY (scenario_id, pass_name)
);
CREATE TABLE counters (
  scenario_id BIGINT NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,
  counter TEXT NOT NULL,
  value {real} NOT NULL,
  PRIMARY KEY (scenario_id, counter)
);
CREATE TABLE gates (
  scenario_id BIGINT NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,
  control TEXT NOT NULL,
  gate TEXT NOT NULL,
  metric TEXT NOT NULL,
  comparison TEXT NOT NULL,
  threshold {real} NOT NULL,
  value {real},
  note TEXT NOT NULL,
  verdict TEXT NOT NULL,
  reason TEXT NOT NULL,
  PRIMARY KEY (scenario_id, control, gate)
);
CREATE TABLE controls (
  scenario_id BIGINT NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,
  control TEXT NOT NULL,
  verdict TEXT NOT NULL,
  error TEXT NOT NULL,
  PRIMARY KEY (scenario_id, control)
);
CREATE TABLE artefacts (
  run_id TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  path TEXT NOT NULL,
  content {blob},
  PRIMARY KEY (run_id, path)
);
CREATE TABLE blessings (
  id {id},
  suite TEXT NOT NULL,
  scenario TEXT NOT NULL,
  run_id TEXT NOT NULL,
  blessed_by TEXT NOT NULL,
  why TEXT NOT NULL,
  commit_sha TEXT NOT NULL,
  blessed_at TEXT NOT NULL
);
CREATE INDEX blessings_scenario ON blessings (suite, scenario);
)",
    // 2: each run's machine workload, and the history analysis's findings (docs/history.md): the
    // steps and drifts of each series, found as each run is recorded. A series is a scenario's
    // metric or pass cost on one branch, device, driver, Mesa version and CPU model.
    R"(
CREATE TABLE workloads (
  run_id TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  workload TEXT NOT NULL,
  ms {real} NOT NULL,
  PRIMARY KEY (run_id, workload)
);
CREATE TABLE findings (
  id {id},
  suite TEXT NOT NULL,
  scenario TEXT NOT NULL,
  branch TEXT NOT NULL,
  device TEXT NOT NULL,
  driver_version TEXT NOT NULL,
  mesa_version TEXT NOT NULL,
  cpu_model TEXT NOT NULL,
  series TEXT NOT NULL,
  kind TEXT NOT NULL,
  run_id TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  first_run_id TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  last_run_id TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  before_value {real} NOT NULL,
  after_value {real} NOT NULL,
  absolute_change {real} NOT NULL,
  relative_change {real},
  p_value {real} NOT NULL,
  slope {real},
  relative_slope {real},
  found_by TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE
);
CREATE INDEX findings_series ON findings (suite, scenario, series);
CREATE INDEX findings_run ON findings (run_id);
CREATE INDEX runs_machine ON runs (complete, branch, device, driver_version, mesa_version, cpu_model, started_at);
)",
};

constexpr int kKnown = static_cast<int>(sizeof kMigrations / sizeof kMigrations[0]);

std::string forDialect(std::string sql, Dialect d) {
  const bool pg = d == Dialect::Postgres;
  sql = std::regex_replace(sql, std::regex(R"(\{id\})"), pg ? "BIGSERIAL PRIMARY KEY" : "INTEGER PRIMARY KEY");
  sql = std::regex_replace(sql, std::regex(R"(\{real\})"), pg ? "DOUBLE PRECISION" : "REAL");
  return std::regex_replace(sql, std::regex(R"(\{blob\})"), pg ? "BYTEA" : "BLOB");
}

bool hasSchemaTable(Database& db) {
  const char* sql = db.dialect() == Dialect::Sqlite
                        ? "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'shadowbench_schema'"
                        : "SELECT 1 FROM information_schema.tables WHERE table_schema = current_schema() AND table_name = 'shadowbench_schema'";
  return !db.query(sql).empty();
}

StoreError newerStore(const Database& db, int found, int target, const std::string& byVersion) {
  return StoreError(db.where() + ": the store has schema " + std::to_string(found) + ", written by a newer shadowbench; this one (" +
                    byVersion + ") knows schemas up to " + std::to_string(target) + " and leaves the store as it is");
}

int versionIn(Database& db) {
  if (!hasSchemaTable(db)) return 0;
  std::vector<Row> rows = db.query("SELECT MAX(version) FROM shadowbench_schema");
  return rows.empty() || rows[0].isNull(0) ? 0 : static_cast<int>(rows[0].integer(0));
}

}  // namespace

int storedSchemaVersion(Database& db) { return versionIn(db); }

void migrate(Database& db, int target, const std::string& byVersion) {
  if (target > kKnown) throw StoreError(db.where() + ": no migration to schema " + std::to_string(target));
  // Checked before any write, so a newer store is not even locked for writing.
  if (int v = versionIn(db); v > target) {
    throw newerStore(db, v, target, byVersion);
  } else if (v == target) {
    return;
  }
  Transaction t(db);
  // Several shards may open a new store at once: one migrates, the others wait and then find it done.
  // SQLite's BEGIN IMMEDIATE already serialises writers; PostgreSQL needs a lock, and a table to lock
  // does not exist yet, so an advisory lock for this transaction.
  if (db.dialect() == Dialect::Postgres) db.exec("SELECT pg_advisory_xact_lock(7262050414)");
  db.exec("CREATE TABLE IF NOT EXISTS shadowbench_schema (version INTEGER PRIMARY KEY, applied_at TEXT NOT NULL, by_version TEXT NOT NULL)");
  int v = versionIn(db);
  if (v > target) throw newerStore(db, v, target, byVersion);
  for (; v < target; ++v) {
    db.script(forDialect(kMigrations[v], db.dialect()));
    db.exec("INSERT INTO shadowbench_schema (version, applied_at, by_version) VALUES ($1, $2, $3)",
            {static_cast<int64_t>(v + 1), utcNow(), byVersion});
  }
  t.done();
}

}  // namespace sb::store
