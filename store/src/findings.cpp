// The history analysis over the store (docs/history.md): each recorded run re-analyses the latest
// window of every series it belongs to, and the findings are kept, so reading them costs a query.
#include "shadowbench/store/store.h"

#include "database.h"

#include "shadowbench/store/series.h"

#include <fnmatch.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace sb::store {

namespace {

Value optionalValue(const std::optional<double>& v) { return v && std::isfinite(*v) ? Value(*v) : Value(std::monostate{}); }

std::optional<double> finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

bool matches(const std::string& glob, const std::string& s) { return glob.empty() || fnmatch(glob.c_str(), s.c_str(), 0) == 0; }

std::vector<Value> keyValues(const SeriesKey& k, const std::string& series) {
  return {k.suite, k.scenario, k.branch, k.device, k.driverVersion, k.mesaVersion, k.cpuModel, series};
}

constexpr const char* kSeriesWhere =
    "suite = $1 AND scenario = $2 AND branch = $3 AND device = $4 AND driver_version = $5 AND mesa_version = $6 AND cpu_model = $7 "
    "AND series = $8";

}  // namespace

const char* toString(FindingKind k) { return k == FindingKind::Step ? "step" : "drift"; }

std::vector<Finding> Store::analyseRun(const std::string& runId, const AnalysisOptions& o) {
  std::optional<StoredRun> run = this->run(runId);
  if (!run) throw StoreError(where() + ": no run " + runId + " to analyse");
  if (!run->complete) throw StoreError(where() + ": run " + runId + " is incomplete, and only complete runs make a history");
  if (o.window < 2) throw StoreError("the analysis window must hold at least 2 runs, got " + std::to_string(o.window));
  const RunInfo& info = run->info;
  std::vector<Finding> found;
  try {
    for (const Row& sc : mDb->query("SELECT suite, name FROM scenarios WHERE run_id = $1 ORDER BY id", {runId})) {
      const std::vector<std::string> gated = gatedMetrics(runId, sc.text(0), sc.text(1));
      SeriesKey key{sc.text(0), sc.text(1), info.branch, info.device.name, info.cpuModel, info.device.driverVersion, info.device.mesaVersion, true};
      const std::vector<HistoryEntry> history = this->history(key, o.window, "", false, &gated);
      // What this window can revise: a step needs minSegment runs before it, so one at the
      // window's first runs stays as an earlier window found it; a drift that ends in the window.
      std::vector<Value> stepRuns, windowRuns;
      for (size_t i = 0; i < history.size(); ++i) {
        windowRuns.emplace_back(history[i].runId);
        if (i >= o.series.changePoints.minSegment) stepRuns.emplace_back(history[i].runId);
      }
      Transaction t(*mDb);
      for (const auto& [series, points] : seriesFrom(history, gated)) {
        std::set<std::pair<std::string, std::string>> before;  // (kind, run) found earlier
        for (const Row& r : mDb->query(std::string("SELECT kind, run_id FROM findings WHERE ") + kSeriesWhere, keyValues(key, series)))
          before.emplace(r.text(0), r.text(0) == "drift" ? "" : r.text(1));  // a drift's first run moves with the window
        std::vector<Value> del = keyValues(key, series);
        const std::string steps = placeholders(del.size() + 1, stepRuns.size());
        const std::string ends = placeholders(del.size() + 1 + stepRuns.size(), windowRuns.size());
        del.insert(del.end(), stepRuns.begin(), stepRuns.end());
        del.insert(del.end(), windowRuns.begin(), windowRuns.end());
        mDb->exec(std::string("DELETE FROM findings WHERE ") + kSeriesWhere + " AND ((kind = 'step' AND run_id IN (" +
                      (stepRuns.empty() ? std::string("NULL") : steps) + ")) OR (kind = 'drift' AND last_run_id IN (" + ends + ")))",
                  del);
        std::vector<double> values;
        for (const SeriesPoint& p : points) values.push_back(p.value);
        SeriesAnalysis a;
        try {
          a = analyseSeries(values, o.series);
        } catch (const std::invalid_argument&) {
          continue;  // a value the tests cannot take (infinite): the series says nothing this time
        }
        auto record = [&](Finding f) {
          f.key = key;
          f.series = series;
          f.foundBy = runId;
          f.isNew = !before.count({toString(f.kind), f.kind == FindingKind::Drift ? "" : f.runId});
          mDb->exec("INSERT INTO findings (suite, scenario, branch, device, driver_version, mesa_version, cpu_model, series, kind, run_id, "
                    "first_run_id, last_run_id, before_value, after_value, absolute_change, relative_change, p_value, slope, relative_slope, "
                    "found_by) VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16, $17, $18, $19, $20)",
                    {key.suite, key.scenario, key.branch, key.device, key.driverVersion, key.mesaVersion, key.cpuModel, series,
                     std::string(toString(f.kind)), f.runId, f.firstRunId, f.lastRunId, f.before, f.after, f.absolute, optionalValue(f.relative),
                     f.pValue, optionalValue(f.slopePerRun), optionalValue(f.relativeSlopePerRun), runId});
          found.push_back(std::move(f));
        };
        for (const ChangePoint& c : a.changePoints) {
          Finding f;
          f.kind = FindingKind::Step;
          f.runId = points[c.index].runId;
          f.runStart = points[c.index].start;
          f.firstRunId = points[c.windowBegin].runId;
          f.lastRunId = points[c.windowEnd - 1].runId;
          f.before = c.before;
          f.after = c.after;
          f.absolute = c.absolute;
          f.relative = finite(c.relative);
          f.pValue = c.pValue;
          record(std::move(f));
        }
        if (const std::optional<Drift>& d = a.drift) {
          Finding f;
          f.kind = FindingKind::Drift;
          f.runId = f.firstRunId = points[d->begin].runId;
          f.runStart = points[d->begin].start;
          f.lastRunId = points[d->end - 1].runId;
          f.before = d->intercept;
          f.after = d->intercept + d->slopePerRun * static_cast<double>(d->end - 1 - d->begin);
          f.absolute = f.after - f.before;
          f.relative = f.before != 0.0 ? std::optional<double>(f.absolute / std::abs(f.before)) : std::nullopt;
          f.pValue = d->pValue;
          f.slopePerRun = d->slopePerRun;
          f.relativeSlopePerRun = finite(d->relativeSlopePerRun);
          record(std::move(f));
        }
      }
      t.done();
    }
  } catch (const DatabaseError& e) {
    throw StoreError(std::string("analysing run ") + runId + ": " + e.what());
  }
  return found;
}

std::vector<Finding> Store::findings(const FindingFilter& f) const {
  std::string after;
  if (!f.after.empty()) {
    std::optional<StoredRun> r = run(f.after);
    if (!r) throw StoreError(where() + ": no run " + f.after + " (the run findings must be newer than)");
    after = r->info.start;
  }
  // A step is as new as its first run after it; a drift as new as the last run it spans.
  const std::vector<Row> rows = mDb->query(
      "SELECT f.suite, f.scenario, f.branch, f.device, f.driver_version, f.mesa_version, f.cpu_model, f.series, f.kind, f.run_id, "
      "r.started_at, f.first_run_id, f.last_run_id, f.before_value, f.after_value, f.absolute_change, f.relative_change, f.p_value, f.slope, "
      "f.relative_slope, f.found_by, r.commit_sha FROM findings f JOIN runs r ON r.id = f.run_id JOIN runs l ON l.id = f.last_run_id "
      "WHERE (CAST($1 AS TEXT) = '' OR f.suite = $1) AND (CAST($2 AS TEXT) = '' OR f.branch = $2) "
      "AND (CAST($3 AS TEXT) = '' OR (f.kind = 'step' AND r.started_at > $3) OR (f.kind = 'drift' AND l.started_at > $3)) "
      "AND (CAST($4 AS TEXT) = '' OR (f.kind = 'step' AND r.run_group = $4) OR (f.kind = 'drift' AND l.run_group = $4)) "
      "ORDER BY r.started_at, f.id",
      {f.suite, f.branch, after, f.group});
  std::vector<Finding> out;
  for (const Row& row : rows) {
    Finding x;
    x.key = {row.text(0), row.text(1), row.text(2), row.text(3), row.text(6), row.text(4), row.text(5), true};
    x.series = row.text(7);
    if (!matches(f.scenarioGlob, x.key.scenario) || !matches(f.seriesGlob, x.series)) continue;
    x.kind = row.text(8) == "drift" ? FindingKind::Drift : FindingKind::Step;
    x.runId = row.text(9);
    x.runStart = row.text(10);
    x.firstRunId = row.text(11);
    x.lastRunId = row.text(12);
    x.before = row.real(13);
    x.after = row.real(14);
    x.absolute = row.real(15);
    x.relative = row.optionalReal(16);
    x.pValue = row.real(17);
    x.slopePerRun = row.optionalReal(18);
    x.relativeSlopePerRun = row.optionalReal(19);
    x.foundBy = row.text(20);
    x.runCommit = row.text(21);
    out.push_back(std::move(x));
  }
  return out;
}

std::vector<GateThreshold> Store::gateThresholds(const std::string& runId, const std::string& suite, const std::string& scenario) const {
  std::vector<GateThreshold> out;
  for (const Row& g : mDb->query("SELECT g.gate, g.metric, g.comparison, g.threshold FROM gates g JOIN scenarios s ON s.id = g.scenario_id "
                                 "WHERE s.run_id = $1 AND s.suite = $2 AND s.name = $3 AND g.control = '' ORDER BY g.gate",
                                 {runId, suite, scenario}))
    out.push_back({g.text(0), g.text(1), g.text(2), g.real(3)});
  return out;
}

std::vector<std::string> Store::gatedMetrics(const std::string& runId, const std::string& suite, const std::string& scenario) const {
  std::vector<std::string> out;
  for (const Row& g : mDb->query("SELECT DISTINCT g.metric FROM gates g JOIN scenarios s ON s.id = g.scenario_id WHERE s.run_id = $1 "
                                 "AND s.suite = $2 AND s.name = $3 AND g.control = '' ORDER BY g.metric",
                                 {runId, suite, scenario}))
    out.push_back(g.text(0));
  return out;
}

std::vector<SeriesKey> Store::seriesKeys(const FindingFilter& f) const {
  std::vector<SeriesKey> out;
  for (const Row& row : mDb->query("SELECT DISTINCT s.suite, s.name, r.branch, r.device, r.cpu_model, r.driver_version, r.mesa_version "
                                   "FROM scenarios s JOIN runs r ON r.id = s.run_id WHERE r.complete = 1 "
                                   "AND (CAST($1 AS TEXT) = '' OR s.suite = $1) AND (CAST($2 AS TEXT) = '' OR r.branch = $2) "
                                   "ORDER BY s.suite, s.name, r.branch, r.device, r.cpu_model, r.driver_version, r.mesa_version",
                                   {f.suite, f.branch})) {
    SeriesKey k{row.text(0), row.text(1), row.text(2), row.text(3), row.text(4), row.text(5), row.text(6), true};
    if (matches(f.scenarioGlob, k.scenario)) out.push_back(std::move(k));
  }
  return out;
}

}  // namespace sb::store
