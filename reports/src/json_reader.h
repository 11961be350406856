#pragma once
// Reading a JSON file field by field (report.json, Google Benchmark's output): any field missing or of
// the wrong type is an InputError naming the file and the field's path, so nothing is half-read.
#include "shadowbench/harness/metric_value.h"
#include "shadowbench/vocabulary/diagnostics.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace sb {

using Json = nlohmann::ordered_json;

struct Reader {
  std::string file;

  const Json& get(const Json& j, const std::string& key, const std::string& path, Json::value_t type, const char* expected) const {
    std::string at = path.empty() ? key : path + "." + key;
    auto it = j.find(key);
    if (it == j.end()) throw InputError(file, at, std::string("missing required ") + expected);
    bool ok = it->type() == type || (type == Json::value_t::number_float && it->is_number()) ||
              (type == Json::value_t::number_unsigned && it->is_number_integer());
    if (!ok) throw InputError(file, at, std::string("expected ") + expected);
    return *it;
  }
  std::string str(const Json& j, const std::string& key, const std::string& path) const {
    return get(j, key, path, Json::value_t::string, "a string").get<std::string>();
  }
  double num(const Json& j, const std::string& key, const std::string& path) const {
    return get(j, key, path, Json::value_t::number_float, "a number").get<double>();
  }
  const Json& obj(const Json& j, const std::string& key, const std::string& path) const {
    return get(j, key, path, Json::value_t::object, "an object");
  }
  const Json& arr(const Json& j, const std::string& key, const std::string& path) const {
    return get(j, key, path, Json::value_t::array, "an array");
  }
  // Optional in reports written before the field existed.
  std::string optStr(const Json& j, const std::string& key) const {
    auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : "";
  }
  std::map<std::string, double> numbers(const Json& j, const std::string& key, const std::string& path) const {
    std::map<std::string, double> out;
    auto it = j.find(key);
    if (it == j.end()) return out;
    if (!it->is_object()) throw InputError(file, path + "." + key, "expected an object of numbers");
    for (const auto& [k, v] : it->items()) {
      if (!v.is_number()) throw InputError(file, path + "." + key + "." + k, "expected a number");
      out[k] = v.get<double>();
    }
    return out;
  }
  MetricValue value(const Json& v, const std::string& note, const std::string& path) const {
    if (v.is_null()) return MetricValue::none(note.empty() ? "null in the report" : note);
    if (!v.is_number()) throw InputError(file, path, "expected a number or null");
    return MetricValue::of(v.get<double>());
  }
};

}  // namespace sb
