#include "shadowbench/store/store.h"

#include "database.h"
#include "migrations.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <ctime>

namespace sb::store {

namespace {

using Json = nlohmann::json;

Value text(const std::string& s) { return s; }
Value real(const std::optional<double>& v) { return v ? Value(*v) : Value(std::monostate{}); }

std::string samplesText(const std::vector<double>& samples) { return Json(samples).dump(); }

// The samples are a JSON array of numbers as samplesText wrote them; a history of 1,000 runs reads
// thousands, and from_chars reads them several times faster than a general JSON parser.
std::vector<double> samplesFrom(const std::string& s) {
  std::vector<double> out;
  const char* p = s.data();
  const char* end = p + s.size();
  while (p < end) {
    if (*p == '[' || *p == ']' || *p == ',' || *p == ' ') {
      ++p;
      continue;
    }
    double v = 0.0;
    auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc()) break;
    out.push_back(v);
    p = next;
  }
  return out;
}

bool isPostgresUri(const std::string& uri) { return uri.rfind("postgresql://", 0) == 0 || uri.rfind("postgres://", 0) == 0; }

std::unique_ptr<Database> openDatabase(const std::string& uri) {
  if (isPostgresUri(uri)) return openPostgres(uri);
  std::string path = uri.rfind("sqlite:", 0) == 0 ? uri.substr(7) : uri;
  if (path.empty()) throw StoreError("the store's URI is empty: give a SQLite file path or a postgresql:// URI");
  return openSqlite(path);
}

// ISO 8601 (UTC, seconds) of `iso` minus `days` days; `iso` empty: now.
std::string daysBefore(const std::string& iso, int days) {
  std::tm tm{};
  if (iso.empty()) return daysBefore(utcNow(), days);
  if (!strptime(iso.c_str(), "%Y-%m-%dT%H:%M:%S", &tm)) {
    throw StoreError("not an ISO 8601 time: \"" + iso + "\"");
  }
  return utcIso(timegm(&tm) - static_cast<std::time_t>(days) * 86400);
}

constexpr const char* kRunColumns =
    "r.id, r.run_group, r.complete, r.suites, r.suite_hash, r.commit_sha, r.branch, r.device, r.driver, r.driver_version, "
    "r.mesa_version, r.host, r.cpu_model, r.shard, r.started_at, r.ended_at, r.exit_code, r.run_dir, "
    "(SELECT COUNT(*) FROM scenarios s WHERE s.run_id = r.id)";

StoredRun runFrom(const Row& row) {
  StoredRun out;
  RunInfo& i = out.info;
  i.id = row.text(0);
  i.group = row.text(1);
  out.complete = row.integer(2) != 0;
  Json suites = Json::parse(row.text(3), nullptr, false);
  if (suites.is_array())
    for (const Json& s : suites)
      if (s.is_string()) i.suites.push_back(s.get<std::string>());
  i.suiteHash = row.text(4);
  i.commit = row.text(5);
  i.branch = row.text(6);
  i.device = {row.text(7), row.text(8), row.text(9), row.text(10)};
  i.host = row.text(11);
  i.cpuModel = row.text(12);
  i.shard = row.text(13);
  i.start = row.text(14);
  i.end = row.text(15);
  i.exitCode = row.isNull(16) ? -1 : static_cast<int>(row.integer(16));
  out.runDir = row.text(17);
  out.scenarios = row.integer(18);
  return out;
}


}  // namespace

Store::Store(std::unique_ptr<Database> db) : mDb(std::move(db)) {}
Store::~Store() = default;

std::unique_ptr<Store> Store::open(const std::string& uri) {
  try {
    std::unique_ptr<Database> db = openDatabase(uri);
    migrate(*db, kStoreSchemaVersion, SHADOWBENCH_VERSION);
    return std::unique_ptr<Store>(new Store(std::move(db)));
  } catch (const DatabaseError& e) {
    throw StoreError(e.what());
  }
}

int Store::schemaVersion() const { return storedSchemaVersion(*mDb); }
std::string Store::where() const { return mDb->where(); }

void Store::beginRun(const RunInfo& run, const std::string& runDir) {
  if (!mDb->query("SELECT 1 FROM runs WHERE id = $1", {run.id}).empty())
    throw StoreError(where() + ": run " + run.id + " is already in the store");
  try {
    Transaction t(*mDb);
    mDb->exec(
        "INSERT INTO runs (id, run_group, complete, suites, suite_hash, commit_sha, branch, device, driver, driver_version, mesa_version, host, "
        "cpu_model, shard, started_at, run_dir, shadowbench_version) VALUES ($1, $2, 0, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16)",
        {run.id, run.groupOrId(), Json(run.suites).dump(), run.suiteHash, run.commit, run.branch, run.device.name,
         run.device.driver, run.device.driverVersion, run.device.mesaVersion, run.host, run.cpuModel, run.shard, run.start, runDir,
         text(SHADOWBENCH_VERSION)});
    for (const auto& [workload, ms] : run.workloadMs)
      mDb->exec("INSERT INTO workloads (run_id, workload, ms) VALUES ($1, $2, $3)", {run.id, workload, ms});
    t.done();
  } catch (const DatabaseError& e) {
    throw StoreError(std::string("recording run ") + run.id + ": " + e.what());
  }
}

void Store::addScenario(const std::string& runId, const ScenarioResult& r) {
  try {
    Transaction t(*mDb);
    std::vector<Row> runRow = mDb->query("SELECT complete FROM runs WHERE id = $1", {runId});
    if (runRow.empty()) throw StoreError(where() + ": no run " + runId + " to add " + r.suite + "/" + r.name + " to");
    if (runRow[0].integer(0) != 0) throw StoreError(where() + ": run " + runId + " is complete; " + r.suite + "/" + r.name + " comes too late");
    if (!mDb->query("SELECT 1 FROM scenarios WHERE run_id = $1 AND suite = $2 AND name = $3", {runId, r.suite, r.name}).empty())
      throw StoreError(where() + ": run " + runId + " already holds " + r.suite + "/" + r.name);
    double load[1] = {0.0};
    Value load1 = ::getloadavg(load, 1) == 1 ? Value(load[0]) : Value(std::monostate{});
    int64_t id = mDb->query("INSERT INTO scenarios (run_id, suite, name, status, error, seconds, load_1m) VALUES ($1, $2, $3, $4, $5, $6, $7) RETURNING id",
                            {runId, r.suite, r.name, text(toString(r.status)), r.error, r.seconds, load1})
                     .at(0)
                     .integer(0);
    for (const auto& [key, v] : r.metrics) {
      auto spread = r.metricSpread.find(key);
      mDb->exec("INSERT INTO metrics (scenario_id, metric, value, note, spread) VALUES ($1, $2, $3, $4, $5)",
                {id, key, real(v.value), v.note, real(spread == r.metricSpread.end() ? std::nullopt : std::optional<double>(spread->second))});
    }
    for (const auto& [pass, p] : r.passes)
      mDb->exec("INSERT INTO passes (scenario_id, pass_name, median_ms, samples_ms) VALUES ($1, $2, $3, $4)", {id, pass, p.medianMs, samplesText(p.samplesMs)});
    for (const auto& [counter, v] : r.counters)
      mDb->exec("INSERT INTO counters (scenario_id, counter, value) VALUES ($1, $2, $3)", {id, counter, v});
    auto gates = [&](const std::string& control, const std::vector<GateResult>& gs) {
      for (const GateResult& g : gs)
        mDb->exec("INSERT INTO gates (scenario_id, control, gate, metric, comparison, threshold, value, note, verdict, reason) "
                  "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
                  {id, control, g.name, g.metric, g.comparison, g.threshold, real(g.value.value), g.value.note, text(toString(g.verdict)), g.reason});
    };
    gates("", r.gates);
    for (const ControlResult& c : r.controls) {
      mDb->exec("INSERT INTO controls (scenario_id, control, verdict, error) VALUES ($1, $2, $3, $4)", {id, c.name, text(toString(c.verdict)), c.error});
      gates(c.name, c.gates);
    }
    t.done();
  } catch (const DatabaseError& e) {
    throw StoreError(std::string("recording ") + r.suite + "/" + r.name + " of run " + runId + ": " + e.what());
  }
}

void Store::finishRun(const RunInfo& run) {
  try {
    mDb->exec("UPDATE runs SET complete = 1, ended_at = $2, exit_code = $3 WHERE id = $1", {run.id, run.end, static_cast<int64_t>(run.exitCode)});
  } catch (const DatabaseError& e) {
    throw StoreError(std::string("finishing run ") + run.id + ": " + e.what());
  }
}

std::vector<StoredRun> Store::runs(size_t limit) const {
  std::vector<StoredRun> out;
  for (const Row& row : mDb->query(std::string("SELECT ") + kRunColumns + " FROM runs r ORDER BY r.started_at DESC, r.id DESC LIMIT $1",
                                   {static_cast<int64_t>(limit)}))
    out.push_back(runFrom(row));
  return out;
}

std::optional<StoredRun> Store::run(const std::string& id) const {
  std::vector<Row> rows = mDb->query(std::string("SELECT ") + kRunColumns + " FROM runs r WHERE r.id = $1", {id});
  if (rows.empty()) return std::nullopt;
  return runFrom(rows[0]);
}

std::vector<HistoryEntry> Store::history(const SeriesKey& k, size_t lastRuns, const std::string& excludeRun, bool baselinesOnly,
                                         const std::vector<std::string>* metrics) const {
  const std::string picked =
      "SELECT s.id AS sid, r.id AS rid, r.commit_sha, r.started_at, s.status FROM scenarios s JOIN runs r ON r.id = s.run_id "
      "WHERE r.complete = 1 AND s.suite = $1 AND s.name = $2 AND ((CAST($3 AS TEXT) = '' AND $11 = 0) OR r.branch = $3) "
      "AND ((CAST($4 AS TEXT) = '' AND $11 = 0) OR r.device = $4) AND ((CAST($5 AS TEXT) = '' AND $11 = 0) OR r.cpu_model = $5) AND r.id <> $6 "
      "AND ((CAST($9 AS TEXT) = '' AND $11 = 0) OR r.driver_version = $9) AND ((CAST($10 AS TEXT) = '' AND $11 = 0) OR r.mesa_version = $10) "
      "AND ($8 = 0 OR s.status = 'pass' OR EXISTS (SELECT 1 FROM blessings b WHERE b.run_id = r.id AND b.suite = s.suite AND b.scenario = s.name)) "
      "ORDER BY r.started_at DESC, r.id DESC LIMIT $7";
  std::vector<Value> params{k.suite, k.scenario, k.branch, k.device, k.cpuModel, excludeRun, static_cast<int64_t>(lastRuns),
                            int64_t{baselinesOnly ? 1 : 0}, k.driverVersion, k.mesaVersion,
                            int64_t{k.exact ? 1 : 0}};
  std::vector<Row> rows = mDb->query(picked, params);
  std::vector<HistoryEntry> out(rows.size());
  std::map<int64_t, HistoryEntry*> byId;
  std::map<std::string, HistoryEntry*> byRun;
  for (size_t i = 0; i < rows.size(); ++i) {
    HistoryEntry& e = out[rows.size() - 1 - i];  // oldest first
    e.runId = rows[i].text(1);
    e.commit = rows[i].text(2);
    e.start = rows[i].text(3);
    e.status = parseStatus(rows[i].text(4)).value_or(Status::Error);
    byId[rows[i].integer(0)] = &e;
    byRun[e.runId] = &e;
  }
  if (rows.empty()) return out;
  // A run another shard completes between these reads may join the pick: its rows are left out.
  auto entry = [&](int64_t id) -> HistoryEntry* {
    auto it = byId.find(id);
    return it == byId.end() ? nullptr : it->second;
  };
  // The picked scenarios' rows: by their ids on SQLite, where the pick costs more than a long IN
  // list; by the pick itself again on PostgreSQL, which plans a list of a thousand ids slowly
  // (store_bench: 120 ms against 46 ms for 1,000 runs).
  std::vector<Value> scopeParams, runParams;
  std::string scope, runScope;
  if (mDb->dialect() == Dialect::Postgres) {
    scope = " IN (SELECT sid FROM (" + picked + ") AS picked)";
    runScope = " IN (SELECT rid FROM (" + picked + ") AS picked)";
    scopeParams = runParams = params;
  } else {
    for (const auto& [id, e] : byId) scopeParams.emplace_back(std::in_place_type<int64_t>, id);
    scope = " IN (" + placeholders(1, scopeParams.size()) + ")";
    for (const auto& [id, e] : byRun) runParams.emplace_back(id);
    runScope = " IN (" + placeholders(1, runParams.size()) + ")";
  }
  std::string metricSql = "SELECT scenario_id, metric, value, note, spread FROM metrics WHERE scenario_id" + scope;
  std::vector<Value> metricParams = scopeParams;
  if (metrics) {
    metricSql += metrics->empty() ? " AND 1 = 0" : " AND metric IN (" + placeholders(scopeParams.size() + 1, metrics->size()) + ")";
    for (const std::string& m : *metrics) metricParams.emplace_back(m);
  }
  for (const Row& m : mDb->query(metricSql, metricParams)) {
    HistoryEntry* e = entry(m.integer(0));
    if (!e) continue;
    std::optional<double> v = m.optionalReal(2);
    e->metrics[m.text(1)] = v ? MetricValue::of(*v) : MetricValue::none(m.text(3));
    if (std::optional<double> s = m.optionalReal(4)) e->metricSpread[m.text(1)] = *s;
  }
  for (const Row& p : mDb->query("SELECT scenario_id, pass_name, median_ms, samples_ms FROM passes WHERE scenario_id" + scope, scopeParams))
    if (HistoryEntry* e = entry(p.integer(0))) e->passes[p.text(1)] = PassStats{p.real(2), samplesFrom(p.text(3))};
  for (const Row& w : mDb->query("SELECT run_id, workload, ms FROM workloads WHERE run_id" + runScope, runParams))
    if (auto it = byRun.find(w.text(0)); it != byRun.end()) it->second->workloadMs[w.text(1)] = w.real(2);
  return out;
}

std::map<std::string, Status> Store::scenarioStatuses(const std::string& runId) const {
  std::map<std::string, Status> out;
  for (const Row& row : mDb->query("SELECT suite, name, status FROM scenarios WHERE run_id = $1", {runId}))
    out[row.text(0) + "/" + row.text(1)] = parseStatus(row.text(2)).value_or(Status::Error);
  return out;
}

void Store::addArtefact(const std::string& runId, const std::string& path, const std::string& bytes) {
  try {
    mDb->exec("INSERT INTO artefacts (run_id, path, content) VALUES ($1, $2, $3)", {runId, path, Blob{{bytes.begin(), bytes.end()}}});
  } catch (const DatabaseError& e) {
    throw StoreError("keeping " + path + " of run " + runId + ": " + e.what());
  }
}

std::optional<std::string> Store::artefact(const std::string& runId, const std::string& path) const {
  std::vector<Row> rows = mDb->query("SELECT content FROM artefacts WHERE run_id = $1 AND path = $2", {runId, path});
  if (rows.empty() || rows[0].isNull(0)) return std::nullopt;
  const Blob& b = rows[0].blob(0);
  return std::string(b.bytes.begin(), b.bytes.end());
}

std::vector<std::string> Store::artefactPaths(const std::string& runId) const {
  std::vector<std::string> out;
  for (const Row& r : mDb->query("SELECT path FROM artefacts WHERE run_id = $1 ORDER BY path", {runId})) out.push_back(r.text(0));
  return out;
}

size_t Store::prune(const PruneOptions& o) {
  try {
    Transaction t(*mDb);
    size_t gone = 0;
    if (o.keepDays) gone += mDb->query("DELETE FROM runs WHERE started_at < $1 RETURNING id", {daysBefore(o.now, *o.keepDays)}).size();
    if (o.keepRuns)
      gone += mDb->query("DELETE FROM runs WHERE id NOT IN (SELECT id FROM runs ORDER BY started_at DESC, id DESC LIMIT $1) RETURNING id",
                         {static_cast<int64_t>(*o.keepRuns)})
                  .size();
    t.done();
    return gone;
  } catch (const DatabaseError& e) {
    throw StoreError(std::string("pruning: ") + e.what());
  }
}

void Store::recordBlessing(const Blessing& b) {
  try {
    mDb->exec("INSERT INTO blessings (suite, scenario, run_id, blessed_by, why, commit_sha, blessed_at) VALUES ($1, $2, $3, $4, $5, $6, $7)",
              {b.suite, b.scenario, b.runId, b.by, b.why, b.commit, b.at});
  } catch (const DatabaseError& e) {
    throw StoreError(std::string("recording the blessing of ") + b.suite + "/" + b.scenario + ": " + e.what());
  }
}

std::vector<Blessing> Store::blessings(const std::string& suite, const std::string& scenario) const {
  std::vector<Blessing> out;
  for (const Row& row : mDb->query("SELECT suite, scenario, run_id, blessed_by, why, commit_sha, blessed_at FROM blessings WHERE suite = $1 AND "
                                   "scenario = $2 ORDER BY id",
                                   {suite, scenario}))
    out.push_back({row.text(0), row.text(1), row.text(2), row.text(3), row.text(4), row.text(5), row.text(6)});
  return out;
}

std::vector<Finding> recordRun(Store& store, const RunInfo& run, const std::string& runDir, const std::vector<ScenarioResult>& scenarios,
                               const AnalysisOptions& o) {
  store.beginRun(run, runDir);
  for (const ScenarioResult& r : scenarios) store.addScenario(run.id, r);
  store.finishRun(run);
  return store.analyseRun(run.id, o);
}

}  // namespace sb::store
