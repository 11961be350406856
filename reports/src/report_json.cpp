#include "shadowbench/reports/report_json.h"

#include <chrono>
#include <ctime>
#include <stdexcept>

namespace sb {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

Json valueJson(const MetricValue& v) { return v.value ? Json(*v.value) : Json(nullptr); }

Json gateJson(const GateResult& g) {
  return Json{{"name", g.name},     {"metric", g.metric},       {"comparison", g.comparison}, {"threshold", g.threshold},
              {"value", valueJson(g.value)}, {"status", toString(g.verdict)}, {"reason", g.reason}};
}

// The baseline's values beside the run's (null without a baseline).
Json baselineJson(const std::optional<BaselineValues>& b) {
  if (!b) return nullptr;
  Json metrics = Json::object();
  for (const auto& [k, v] : b->metrics) metrics[k] = valueJson(v);
  return Json{{"metrics", metrics}, {"pass_median_ms", b->passMedianMs}, {"by", b->by}, {"why", b->why}, {"commit", b->commit},
              {"at", b->at}, {"run_id", b->runId}, {"from_history", b->fromHistory}, {"history_runs", b->historyRuns}};
}

}  // namespace

Json scenarioJson(const ScenarioResult& r) {
  Json j{{"name", r.name}, {"suite", r.suite}, {"suite_file", r.suiteFile}, {"description", r.description},
         {"status", toString(r.status)}};
  if (r.status == Status::Error) j["error"] = r.error;
  Json metrics = Json::object(), notes = Json::object();
  for (const auto& [k, v] : r.metrics) {
    metrics[k] = valueJson(v);
    if (!v.value) notes[k] = v.note;
  }
  j["metrics"] = metrics;
  j["notes"] = notes;
  j["metric_spread"] = r.metricSpread;
  Json gates = Json::array();
  for (const GateResult& g : r.gates) gates.push_back(gateJson(g));
  j["gates"] = gates;
  Json passes = Json::object();
  for (const auto& [name, p] : r.passes) passes[name] = Json{{"median_ms", p.medianMs}, {"samples_ms", p.samplesMs}};
  j["passes"] = passes;
  j["counters"] = r.counters;
  Json controls = Json::array();
  for (const ControlResult& c : r.controls) {
    Json cg = Json::array();
    for (const GateResult& g : c.gates) cg.push_back(gateJson(g));
    Json cj{{"name", c.name}, {"description", c.description}, {"expected", "fail"}, {"verdict", toString(c.verdict)}, {"gates", cg}};
    if (!c.error.empty()) cj["error"] = c.error;
    controls.push_back(cj);
  }
  j["controls"] = controls;
  j["images"] = r.images;
  j["image_scales"] = r.imageScales;
  j["baseline"] = baselineJson(r.baseline);
  Json curves = Json::array();
  for (const Curve& c : r.curves) {
    Json series = Json::array();
    for (const CurveSeries& se : c.series) {
      Json points = Json::array();
      for (auto [x, y] : se.points) points.push_back(Json::array({x, y}));
      series.push_back(Json{{"label", se.label}, {"points", points}});
    }
    curves.push_back(Json{{"name", c.name}, {"x_label", c.xLabel}, {"y_label", c.yLabel}, {"series", series}});
  }
  j["curves"] = curves;
  j["seconds"] = r.seconds;
  j["harness_seconds"] = r.harnessSeconds;
  return j;
}

Json runIdentityJson(const RunInfo& run) {
  auto orNull = [](const std::string& s) { return s.empty() ? Json(nullptr) : Json(s); };
  return Json{{"id", run.id},
              {"group", run.groupOrId()},
              {"suites", run.suites},
              {"suite_hash", run.suiteHash},
              {"start", run.start},
              {"end", orNull(run.end)},
              {"commit", orNull(run.commit)},
              {"branch", orNull(run.branch)},
              {"host", run.host},
              {"cpu_model", run.cpuModel},
              {"shard", run.shard},
              {"device", {{"name", run.device.name}, {"driver", run.device.driver}, {"driver_version", run.device.driverVersion},
                          {"mesa_version", run.device.mesaVersion}}}};
}

Json reportJson(const RunInfo& run, const std::vector<ScenarioResult>& results) {
  Json summary{{"pass", 0}, {"fail", 0}, {"inconclusive", 0}, {"error", 0}};
  Json scenarios = Json::array();
  for (const ScenarioResult& r : results) {
    summary[toString(r.status)] = summary[toString(r.status)].get<int>() + 1;
    scenarios.push_back(scenarioJson(r));
  }
  // The harness's own time split over the run: each scenario's render, reference, metrics and io,
  // and the time spent writing these files.
  std::map<std::string, double> seconds{{"reports", run.reportSeconds}};
  for (const ScenarioResult& r : results)
    for (const auto& [part, s] : r.harnessSeconds) seconds[part] += s;
  Json runJ = runIdentityJson(run);
  if (const std::string_view by = interruptSignalName(run.interruptedBy); !by.empty()) runJ["interrupted_by"] = by;
  runJ["machine_workload_ms"] = run.workloadMs;
  runJ["harness_seconds"] = seconds;
  return Json{{"schema_version", kReportSchemaVersion}, {"run", runJ}, {"scenarios", scenarios}, {"summary", summary},
              {"exit_code", runExitCode(run, results)}};
}

}  // namespace sb
