#include "shadowbench/reports/report_read.h"

#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/files.h"


namespace sb {

namespace {

using Json = nlohmann::ordered_json;

struct Reader {
  std::string file;

  const Json& get(const Json& j, const std::string& key, const std::string& path, Json::value_t type, const char* expected) const {
    std::string at = path.empty() ? key : path + "." + key;
    auto it = j.find(key);
    if (it == j.end()) throw InputError(file, at, std::string("missing required ") + expected);
    bool ok = it->type() == type || (type == Json::value_t::number_float && it->is_number());
    if (!ok) throw InputError(file, at, std::string("expected ") + expected);
    return *it;
  }
  std::string str(const Json& j, const std::string& key, const std::string& path) const {
    return get(j, key, path, Json::value_t::string, "a string").get<std::string>();
  }
};

Status statusFrom(const std::string& s, const Reader& r, const std::string& path) {
  if (std::optional<Status> st = parseStatus(s)) return *st;
  throw InputError(r.file, path, "expected pass, fail, inconclusive or error, got \"" + s + "\"");
}

}  // namespace

ReadReport readReport(const std::filesystem::path& path) {
  Reader r{path.string()};
  const Json j = readJsonObjectFile(path, "a report");
  const Json& version = r.get(j, "schema_version", "", Json::value_t::number_unsigned, "an integer");
  if (version.get<int>() != kReportSchemaVersion) throw InputError(r.file, "schema_version", "unsupported version " + version.dump());
  ReadReport out;
  const Json& run = r.get(j, "run", "", Json::value_t::object, "an object");
  out.run.id = r.str(run, "id", "run");
  out.run.start = r.str(run, "start", "run");
  out.run.host = r.str(run, "host", "run");
  // Reports written before the run's identity grew (group, branch, ...) lack these: read what is there.
  auto optional = [&](const char* key, std::string& into) {
    if (run.contains(key) && run[key].is_string()) into = run[key].get<std::string>();
  };
  optional("commit", out.run.commit);
  optional("group", out.run.group);
  optional("suite_hash", out.run.suiteHash);
  optional("branch", out.run.branch);
  optional("cpu_model", out.run.cpuModel);
  optional("shard", out.run.shard);
  optional("end", out.run.end);
  if (run.contains("suites") && run["suites"].is_array())
    for (const Json& s : run["suites"])
      if (s.is_string()) out.run.suites.push_back(s.get<std::string>());
  if (const auto d = run.find("device"); d != run.end() && d->is_object()) {
    auto field = [&](const char* key) { return d->contains(key) && (*d)[key].is_string() ? (*d)[key].get<std::string>() : std::string(); };
    out.run.device = {field("name"), field("driver"), field("driver_version"), field("mesa_version")};
  }
  if (const auto e = j.find("exit_code"); e != j.end() && e->is_number_integer()) out.run.exitCode = e->get<int>();
  const Json& scenarios = r.get(j, "scenarios", "", Json::value_t::array, "an array");
  for (size_t i = 0; i < scenarios.size(); ++i) {
    std::string at = "scenarios[" + std::to_string(i) + "]";
    const Json& s = scenarios[i];
    if (!s.is_object()) throw InputError(r.file, at, "expected a scenario object");
    ScenarioResult res;
    res.name = r.str(s, "name", at);
    res.suite = r.str(s, "suite", at);
    res.suiteFile = r.str(s, "suite_file", at);
    res.status = statusFrom(r.str(s, "status", at), r, at + ".status");
    for (const auto& [k, v] : r.get(s, "metrics", at, Json::value_t::object, "an object").items()) {
      if (v.is_null()) res.metrics[k] = MetricValue::none("null in the report");
      else if (v.is_number()) res.metrics[k] = MetricValue::of(v.get<double>());
      else throw InputError(r.file, at + ".metrics." + k, "expected a number or null");
    }
    for (const auto& [k, v] : r.get(s, "metric_spread", at, Json::value_t::object, "an object").items()) {
      if (!v.is_number()) throw InputError(r.file, at + ".metric_spread." + k, "expected a number");
      res.metricSpread[k] = v.get<double>();
    }
    for (const auto& [k, v] : r.get(s, "passes", at, Json::value_t::object, "an object").items()) {
      std::string pat = at + ".passes." + k;
      if (!v.is_object()) throw InputError(r.file, pat, "expected an object");
      PassStats p;
      p.medianMs = r.get(v, "median_ms", pat, Json::value_t::number_float, "a number").get<double>();
      for (const Json& x : r.get(v, "samples_ms", pat, Json::value_t::array, "an array")) {
        if (!x.is_number()) throw InputError(r.file, pat + ".samples_ms", "expected numbers");
        p.samplesMs.push_back(x.get<double>());
      }
      res.passes[k] = std::move(p);
    }
    out.scenarios.push_back(std::move(res));
  }
  return out;
}

}  // namespace sb
