#include "shadowbench/reports/report_read.h"

#include "json_reader.h"

#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/files.h"

#include <csignal>

namespace sb {

namespace {

Status statusFrom(const std::string& s, const Reader& r, const std::string& path) {
  if (std::optional<Status> st = parseStatus(s)) return *st;
  throw InputError(r.file, path, "expected pass, fail, inconclusive or error, got \"" + s + "\"");
}

Verdict verdictFrom(const std::string& s, const Reader& r, const std::string& path) {
  for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::Inconclusive, Verdict::Skipped})
    if (s == toString(v)) return v;
  throw InputError(r.file, path, "expected pass, fail, inconclusive or skipped, got \"" + s + "\"");
}

std::vector<GateResult> gatesFrom(const Json& list, const Reader& r, const std::string& path) {
  std::vector<GateResult> out;
  for (size_t i = 0; i < list.size(); ++i) {
    std::string at = path + "[" + std::to_string(i) + "]";
    const Json& g = list[i];
    if (!g.is_object()) throw InputError(r.file, at, "expected a gate object");
    GateResult gr;
    gr.name = r.str(g, "name", at);
    gr.metric = r.str(g, "metric", at);
    gr.comparison = r.str(g, "comparison", at);
    gr.threshold = r.num(g, "threshold", at);
    gr.verdict = verdictFrom(r.str(g, "status", at), r, at + ".status");
    gr.reason = r.str(g, "reason", at);
    auto v = g.find("value");
    // report.json keeps no note for a gate's null value; its reason says why there is none.
    gr.value = r.value(v == g.end() ? Json(nullptr) : *v, gr.reason, at + ".value");
    out.push_back(std::move(gr));
  }
  return out;
}

ScenarioResult scenarioFrom(const Json& s, const Reader& r, const std::string& at) {
  if (!s.is_object()) throw InputError(r.file, at, "expected a scenario object");
  ScenarioResult res;
  res.name = r.str(s, "name", at);
  res.suite = r.str(s, "suite", at);
  res.suiteFile = r.str(s, "suite_file", at);
  res.description = r.optStr(s, "description");
  res.status = statusFrom(r.str(s, "status", at), r, at + ".status");
  res.error = r.optStr(s, "error");
  const Json notes = s.contains("notes") && s["notes"].is_object() ? s["notes"] : Json::object();
  for (const auto& [k, v] : r.obj(s, "metrics", at).items()) {
    std::string note = notes.contains(k) && notes[k].is_string() ? notes[k].get<std::string>() : "";
    res.metrics[k] = r.value(v, note, at + ".metrics." + k);
  }
  res.metricSpread = r.numbers(s, "metric_spread", at);
  for (const auto& [k, v] : r.obj(s, "passes", at).items()) {
    std::string pat = at + ".passes." + k;
    if (!v.is_object()) throw InputError(r.file, pat, "expected an object");
    PassStats p;
    p.medianMs = r.num(v, "median_ms", pat);
    for (const Json& x : r.arr(v, "samples_ms", pat)) {
      if (!x.is_number()) throw InputError(r.file, pat + ".samples_ms", "expected numbers");
      p.samplesMs.push_back(x.get<double>());
    }
    res.passes[k] = std::move(p);
  }
  if (s.contains("gates")) res.gates = gatesFrom(r.arr(s, "gates", at), r, at + ".gates");
  res.counters = r.numbers(s, "counters", at);
  if (s.contains("controls")) {
    const Json& controls = r.arr(s, "controls", at);
    for (size_t i = 0; i < controls.size(); ++i) {
      std::string cat = at + ".controls[" + std::to_string(i) + "]";
      const Json& c = controls[i];
      if (!c.is_object()) throw InputError(r.file, cat, "expected a control object");
      ControlResult cr;
      cr.name = r.str(c, "name", cat);
      cr.description = r.optStr(c, "description");
      std::string verdict = r.str(c, "verdict", cat);
      std::optional<ControlVerdict> v = parseControlVerdict(verdict);
      if (!v) throw InputError(r.file, cat + ".verdict", "unknown control verdict \"" + verdict + "\"");
      cr.verdict = *v;
      cr.error = r.optStr(c, "error");
      cr.gates = gatesFrom(r.arr(c, "gates", cat), r, cat + ".gates");
      res.controls.push_back(std::move(cr));
    }
  }
  if (auto it = s.find("images"); it != s.end() && it->is_object())
    for (const auto& [role, p] : it->items())
      if (p.is_string()) res.images[role] = p.get<std::string>();
  res.imageScales = r.numbers(s, "image_scales", at);
  if (auto b = s.find("baseline"); b != s.end() && b->is_object()) {
    BaselineValues bv;
    for (const auto& [k, v] : r.obj(*b, "metrics", at + ".baseline").items()) bv.metrics[k] = r.value(v, "", at + ".baseline.metrics." + k);
    bv.passMedianMs = r.numbers(*b, "pass_median_ms", at + ".baseline");
    bv.by = r.optStr(*b, "by");
    bv.why = r.optStr(*b, "why");
    bv.commit = r.optStr(*b, "commit");
    bv.at = r.optStr(*b, "at");
    bv.runId = r.optStr(*b, "run_id");
    bv.fromHistory = b->value("from_history", false);
    bv.historyRuns = b->value("history_runs", size_t{0});
    res.baseline = std::move(bv);
  }
  if (auto cs = s.find("curves"); cs != s.end() && cs->is_array()) {
    for (const Json& c : *cs) {
      Curve curve{r.optStr(c, "name"), r.optStr(c, "x_label"), r.optStr(c, "y_label"), {}};
      if (auto se = c.find("series"); se != c.end() && se->is_array())
        for (const Json& series : *se) {
          CurveSeries out{r.optStr(series, "label"), {}};
          if (auto pts = series.find("points"); pts != series.end() && pts->is_array())
            for (const Json& p : *pts)
              if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number()) out.points.emplace_back(p[0].get<double>(), p[1].get<double>());
          curve.series.push_back(std::move(out));
        }
      res.curves.push_back(std::move(curve));
    }
  }
  if (auto sec = s.find("seconds"); sec != s.end() && sec->is_number()) res.seconds = sec->get<double>();
  res.harnessSeconds = r.numbers(s, "harness_seconds", at);
  return res;
}

}  // namespace

ReadReport readReport(const std::filesystem::path& path) { return readReportJson(readJsonObjectFile(path, "a report"), path.string()); }

ReadReport readReportText(const std::string& text, const std::string& name) {
  return readReportJson(parseJsonObject(text, name, "a report"), name);
}

ReadReport readReportJson(const nlohmann::ordered_json& j, const std::string& name) {
  Reader r{name};
  const Json& version = r.get(j, "schema_version", "", Json::value_t::number_unsigned, "an integer");
  if (version.get<int>() != kReportSchemaVersion) throw InputError(r.file, "schema_version", "unsupported version " + version.dump());
  ReadReport out;
  const Json& run = r.obj(j, "run", "");
  out.run.id = r.str(run, "id", "run");
  out.run.start = r.str(run, "start", "run");
  out.run.host = r.str(run, "host", "run");
  // Reports written before the run's identity grew (group, branch, ...) lack these: read what is there.
  out.run.commit = r.optStr(run, "commit");
  out.run.group = r.optStr(run, "group");
  out.run.suiteHash = r.optStr(run, "suite_hash");
  out.run.branch = r.optStr(run, "branch");
  out.run.cpuModel = r.optStr(run, "cpu_model");
  if (std::string shard = r.optStr(run, "shard"); !shard.empty()) out.run.shard = shard;
  out.run.end = r.optStr(run, "end");
  if (const std::string by = r.optStr(run, "interrupted_by"); !by.empty()) {
    for (int sig : {SIGINT, SIGTERM})
      if (by == interruptSignalName(sig)) out.run.interruptedBy = sig;
    if (out.run.interruptedBy == 0) throw InputError(name, "run.interrupted_by", "expected SIGINT or SIGTERM, got \"" + by + "\"");
  }
  if (run.contains("suites") && run["suites"].is_array())
    for (const Json& s : run["suites"])
      if (s.is_string()) out.run.suites.push_back(s.get<std::string>());
  if (const auto d = run.find("device"); d != run.end() && d->is_object())
    out.run.device = {r.optStr(*d, "name"), r.optStr(*d, "driver"), r.optStr(*d, "driver_version"), r.optStr(*d, "mesa_version")};
  if (const auto w = run.find("machine_workload_ms"); w != run.end() && w->is_object())
    for (const auto& [name, ms] : w->items())
      if (ms.is_number()) out.run.workloadMs[name] = ms.get<double>();
  if (const auto hs = run.find("harness_seconds"); hs != run.end() && hs->is_object() && hs->contains("reports") && (*hs)["reports"].is_number())
    out.run.reportSeconds = (*hs)["reports"].get<double>();
  if (const auto e = j.find("exit_code"); e != j.end() && e->is_number_integer()) out.run.exitCode = e->get<int>();
  const Json& scenarios = r.arr(j, "scenarios", "");
  for (size_t i = 0; i < scenarios.size(); ++i) out.scenarios.push_back(scenarioFrom(scenarios[i], r, "scenarios[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace sb
