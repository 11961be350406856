#include "shadowbench/harness/baseline_store.h"

#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/files.h"


namespace sb {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path defaultBaselineDir(const std::string& suiteFile) {
  fs::path p(suiteFile);
  return (p.has_parent_path() ? p.parent_path() : fs::path(".")) / "baselines";
}

fs::path baselineFile(const fs::path& dir, const std::string& suite, const std::string& scenario) {
  return dir / suite / (scenario + ".json");
}

Json baselineJson(const std::string& suite, const std::string& scenario, const StoredBaseline& b) {
  Json metrics = Json::object(), passes = Json::object();
  for (const auto& [k, v] : b.data.metrics) metrics[k] = v.value ? Json(*v.value) : Json(nullptr);
  for (const auto& [k, p] : b.data.passes) passes[k] = Json{{"median_ms", p.medianMs}, {"samples_ms", p.samplesMs}};
  const BlessInfo& i = b.blessed;
  return Json{{"schema_version", kBaselineSchemaVersion},
              {"suite", suite},
              {"scenario", scenario},
              {"blessed", Json{{"by", i.by}, {"why", i.why}, {"commit", i.commit}, {"at", i.at}, {"run_id", i.runId}}},
              {"metrics", metrics},
              {"metric_spread", b.data.metricSpread},
              {"passes", passes}};
}

namespace {

// Reads a required field with the given type check; the error names the file and the field.
const Json& field(const Json& j, const std::string& key, const std::string& file, const std::string& path,
                  bool (Json::*isType)() const noexcept, const char* expected) {
  auto it = j.find(key);
  std::string at = path.empty() ? key : path + "." + key;
  if (it == j.end()) throw InputError(file, at, std::string("missing required ") + expected);
  if (!((*it).*isType)()) throw InputError(file, at, std::string("expected ") + expected);
  return *it;
}

}  // namespace

std::optional<StoredBaseline> loadBaseline(const fs::path& dir, const std::string& suite, const std::string& scenario) {
  fs::path path = baselineFile(dir, suite, scenario);
  if (!fs::exists(path)) return std::nullopt;
  const std::string file = path.string();
  const Json j = readJsonObjectFile(path, "a baseline");
  const Json& version = field(j, "schema_version", file, "", &Json::is_number_integer, "an integer");
  if (version.get<int>() != kBaselineSchemaVersion) throw InputError(file, "schema_version", "unsupported version " + version.dump());
  StoredBaseline b;
  const Json& blessed = field(j, "blessed", file, "", &Json::is_object, "an object");
  for (auto [key, target] : {std::pair{"by", &b.blessed.by}, {"why", &b.blessed.why}, {"commit", &b.blessed.commit},
                             {"at", &b.blessed.at}, {"run_id", &b.blessed.runId}}) {
    *target = field(blessed, key, file, "blessed", &Json::is_string, "a string").get<std::string>();
  }
  for (const auto& [k, v] : field(j, "metrics", file, "", &Json::is_object, "an object").items()) {
    if (v.is_null()) b.data.metrics[k] = MetricValue::none("null in the baseline");
    else if (v.is_number()) b.data.metrics[k] = MetricValue::of(v.get<double>());
    else throw InputError(file, "metrics." + k, "expected a number or null");
  }
  for (const auto& [k, v] : field(j, "metric_spread", file, "", &Json::is_object, "an object").items()) {
    if (!v.is_number()) throw InputError(file, "metric_spread." + k, "expected a number");
    b.data.metricSpread[k] = v.get<double>();
  }
  for (const auto& [k, v] : field(j, "passes", file, "", &Json::is_object, "an object").items()) {
    std::string at = "passes." + k;
    if (!v.is_object()) throw InputError(file, at, "expected an object");
    PassStats p;
    p.medianMs = field(v, "median_ms", file, at, &Json::is_number, "a number").get<double>();
    for (const Json& s : field(v, "samples_ms", file, at, &Json::is_array, "an array")) {
      if (!s.is_number()) throw InputError(file, at + ".samples_ms", "expected numbers");
      p.samplesMs.push_back(s.get<double>());
    }
    b.data.passes[k] = std::move(p);
  }
  return b;
}

void saveBaseline(const fs::path& dir, const std::string& suite, const std::string& scenario, const StoredBaseline& b) {
  fs::path path = baselineFile(dir, suite, scenario);
  fs::create_directories(path.parent_path());
  writeFileAtomically(path, baselineJson(suite, scenario, b).dump(2) + "\n");
}

}  // namespace sb
