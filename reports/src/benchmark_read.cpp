#include "shadowbench/reports/benchmark_read.h"

#include "json_reader.h"

#include "shadowbench/harness/statistics.h"
#include "shadowbench/vocabulary/exit_codes.h"
#include "shadowbench/vocabulary/files.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <set>
#include <sstream>

namespace sb {

namespace {

// The fields of a benchmark entry that are not user counters (Google Benchmark's JSON reporter).
const std::set<std::string> kEntryFields = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
                                            "repetitions", "repetition_index", "threads", "iterations", "real_time",
                                            "cpu_time", "time_unit", "aggregate_name", "aggregate_unit", "error_occurred",
                                            "error_message", "label", "complexity_n", "big_o", "rms"};

double msPer(const std::string& unit, const Reader& r, const std::string& at) {
  if (unit == "ns") return 1e-6;
  if (unit == "us") return 1e-3;
  if (unit == "ms") return 1.0;
  if (unit == "s") return 1e3;
  throw InputError(r.file, at, "expected ns, us, ms or s, got \"" + unit + "\"");
}

// context.date is local time with its offset ("2026-12-22T07:05:12+01:00"; older versions wrote
// "2026-12-22 07:05:12" with no offset, taken as UTC).
std::string utcDate(const std::string& date, const Reader& r) {
  std::tm t{};
  char sep = 0;
  int consumed = 0;
  if (std::sscanf(date.c_str(), "%4d-%2d-%2d%c%2d:%2d:%2d%n", &t.tm_year, &t.tm_mon, &t.tm_mday, &sep, &t.tm_hour, &t.tm_min, &t.tm_sec,
                  &consumed) != 7 ||
      (sep != 'T' && sep != ' '))
    throw InputError(r.file, "context.date", "expected an ISO 8601 date and time, got \"" + date + "\"");
  t.tm_year -= 1900;
  t.tm_mon -= 1;
  long offset = 0;
  std::string rest = date.substr(static_cast<size_t>(consumed));
  if (!rest.empty() && rest != "Z") {
    int h = 0, m = 0;
    if ((rest[0] != '+' && rest[0] != '-') ||
        (std::sscanf(rest.c_str() + 1, "%2d:%2d", &h, &m) != 2 && std::sscanf(rest.c_str() + 1, "%2d%2d", &h, &m) != 2))
      throw InputError(r.file, "context.date", "expected a UTC offset such as +01:00 after the time, got \"" + rest + "\"");
    offset = (rest[0] == '-' ? -1 : 1) * (h * 3600L + m * 60L);
  }
  return utcIso(timegm(&t) - offset);
}

constexpr const char* kWhat = "Google Benchmark's JSON";

BenchmarkFile readBenchmarkJson(const Json& doc, const std::string& name, const std::string& binary) {
  Reader r{name};
  const Json& context = r.obj(doc, "context", "");
  BenchmarkFile out;
  out.date = utcDate(r.str(context, "date", "context"), r);
  ScenarioResult& s = out.scenario;
  s.suite = kBenchSuite;
  s.name = binary;
  s.suiteFile = name;
  s.status = Status::Pass;
  s.description = "Google Benchmark " + r.optStr(context, "library_build_type") + " build, " + r.optStr(context, "executable");
  std::map<std::string, std::vector<double>> realMs, cpuMs;
  std::map<std::string, std::map<std::string, std::vector<double>>> counters;
  std::vector<std::string> errors;
  const Json& list = r.arr(doc, "benchmarks", "");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = "benchmarks[" + std::to_string(i) + "]";
    const Json& b = list[i];
    if (!b.is_object()) throw InputError(name, at, "expected a benchmark object");
    const std::string bench = b.contains("run_name") ? r.str(b, "run_name", at) : r.str(b, "name", at);
    if (b.contains("run_type") && r.str(b, "run_type", at) != "iteration") continue;  // mean, median, stddev, BigO: derived
    if (b.contains("error_occurred") && b["error_occurred"].is_boolean() && b["error_occurred"].get<bool>()) {
      errors.push_back(bench + ": " + r.optStr(b, "error_message"));
      continue;
    }
    const double unit = msPer(r.str(b, "time_unit", at), r, at + ".time_unit");
    const double real = r.num(b, "real_time", at), cpu = r.num(b, "cpu_time", at);
    if (!(real > 0.0)) throw InputError(name, at + ".real_time", "expected a time above 0");
    realMs[bench].push_back(real * unit);
    cpuMs[bench].push_back(cpu * unit);
    for (const auto& [k, v] : b.items())
      if (!kEntryFields.count(k) && v.is_number()) counters[bench][k].push_back(v.get<double>());
  }
  if (realMs.empty() && errors.empty()) throw InputError(name, "benchmarks", "no benchmark ran");
  for (auto& [bench, samples] : realMs) {
    s.passes[bench] = PassStats{median(samples), samples};
    s.metrics[bench + "/cpu_ms"] = MetricValue::of(median(cpuMs[bench]));
    for (auto& [k, v] : counters[bench]) s.metrics[bench + "/" + k] = MetricValue::of(median(v));
  }
  if (!errors.empty()) {
    s.status = Status::Error;
    std::ostringstream e;
    for (size_t i = 0; i < errors.size(); ++i) e << (i ? "; " : "") << errors[i];
    s.error = e.str();
  }
  return out;
}

}  // namespace

BenchmarkFile readBenchmarkText(const std::string& text, const std::string& name, const std::string& binary) {
  return readBenchmarkJson(parseJsonObject(text, name, kWhat), name, binary);
}

std::vector<BenchmarkFile> readBenchmarkFolder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "not a folder of Google Benchmark JSON files (<binary>.json)");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string(), "", "no <binary>.json here: run ci/bench with BENCH_OUT set to this folder");
  std::vector<BenchmarkFile> out;
  for (const fs::path& f : files) out.push_back(readBenchmarkJson(readJsonObjectFile(f, kWhat), f.string(), f.stem().string()));
  return out;
}

RunInfo benchRunOf(const RunInfo& run, const std::vector<BenchmarkFile>& files) {
  RunInfo b = run;
  b.id = run.id + "-bench";
  b.group = run.groupOrId();
  b.suites = {kBenchSuite};
  b.suiteHash.clear();
  b.start = b.end = run.end.empty() ? run.start : run.end;
  b.exitCode = kExitOk;
  b.interruptedBy = 0;
  b.reportSeconds = 0.0;
  for (size_t i = 0; i < files.size(); ++i) {
    if (i == 0 || files[i].date < b.start) b.start = files[i].date;
    if (i == 0 || files[i].date > b.end) b.end = files[i].date;
    if (files[i].scenario.status != Status::Pass) b.exitCode = kExitScenarioError;
  }
  return b;
}

}  // namespace sb
