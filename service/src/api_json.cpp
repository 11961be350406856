#include "shadowbench/service/api_json.h"

#include "shadowbench/reports/report_json.h"

namespace sb::service {

namespace {

Json orNull(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json keyJson(const store::SeriesKey& k) {
  return {{"suite", k.suite},           {"scenario", k.scenario},        {"branch", k.branch}, {"device", k.device},
          {"driver_version", k.driverVersion}, {"mesa_version", k.mesaVersion}, {"cpu_model", k.cpuModel}};
}

}  // namespace

Json runJson(const store::StoredRun& r) {
  Json j = runIdentityJson(r.info);
  j["complete"] = r.complete;
  j["exit_code"] = r.complete ? Json(r.info.exitCode) : Json(nullptr);
  j["scenarios"] = r.scenarios;
  return j;
}

Json findingJson(const store::Finding& f) {
  Json j = keyJson(f.key);
  j.update(Json{{"series", f.series},
                {"kind", toString(f.kind)},
                {"run", f.runId},
                {"run_start", f.runStart},
                {"run_commit", f.runCommit},
                {"first_run", f.firstRunId},
                {"last_run", f.lastRunId},
                {"before", f.before},
                {"after", f.after},
                {"absolute", f.absolute},
                {"relative", orNull(f.relative)},
                {"p_value", f.pValue},
                {"slope_per_run", orNull(f.slopePerRun)},
                {"relative_slope_per_run", orNull(f.relativeSlopePerRun)},
                {"found_by", f.foundBy}});
  return j;
}

Json findingsJson(const std::vector<store::Finding>& findings) {
  Json out = Json::array();
  for (const store::Finding& f : findings) out.push_back(findingJson(f));
  return out;
}

Json seriesJson(const store::KeyedSeries& s, const std::vector<store::Finding>& findings) {
  Json j = keyJson(s.key);
  j["series"] = s.name;
  Json values = Json::array();
  for (const store::SeriesPoint& p : s.points) {
    Json v{{"run", p.runId}, {"start", p.start}, {"value", p.value}};
    if (p.spread) v["spread"] = *p.spread;
    values.push_back(std::move(v));
  }
  j["points"] = values;
  Json gates = Json::array();
  for (const store::GateThreshold& g : s.gates) gates.push_back({{"name", g.name}, {"comparison", g.comparison}, {"threshold", g.threshold}});
  j["gates"] = gates;
  j["findings"] = findingsJson(findings);
  return j;
}

}  // namespace sb::service
