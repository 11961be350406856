// benchmark.json against what Google Benchmark itself writes and what its tools/compare.py reads.
// data/google_benchmark_sample.json is real output of Debian's libbenchmark 1.7.1 (reference_bench
// --benchmark_format=json --benchmark_repetitions=2), user counters removed and the executable's path
// made relative, so the file names no folder of the machine it came from.
#include "sample_results.h"

#include "shadowbench/reports/benchmark_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

namespace sb {
namespace {

using Json = nlohmann::ordered_json;

Json gbenchSample() {
  std::ifstream in(std::string(REPORTS_TEST_DATA) + "/google_benchmark_sample.json");
  return Json::parse(in);
}

std::vector<std::string> keys(const Json& j) {
  std::vector<std::string> out;
  for (const auto& [k, v] : j.items()) out.push_back(k);
  return out;
}

const Json* firstOfType(const Json& benchmarks, const std::string& runType, const std::string& aggregate = "") {
  for (const Json& b : benchmarks)
    if (b["run_type"] == runType && (aggregate.empty() || b.value("aggregate_name", "") == aggregate)) return &b;
  return nullptr;
}

TEST(BenchmarkJson, EntriesHaveGoogleBenchmarksKeysInItsOrder) {
  Json ours = benchmarkJson(sampleRun(), sampleResults());
  Json theirs = gbenchSample();
  const std::pair<std::string, std::string> kinds[] = {{"iteration", ""}, {"aggregate", "mean"}, {"aggregate", "median"}, {"aggregate", "stddev"}};
  for (const auto& [type, aggregate] : kinds) {
    const Json* a = firstOfType(ours["benchmarks"], type, aggregate);
    const Json* b = firstOfType(theirs["benchmarks"], type, aggregate);
    ASSERT_TRUE(a && b) << type << " " << aggregate;
    EXPECT_EQ(keys(*a), keys(*b)) << type << " " << aggregate;
    EXPECT_EQ((*a)["time_unit"], "ms");
  }
  // Every context key Google Benchmark writes that we can know; extra keys carry the device.
  for (const char* k : {"date", "host_name", "executable", "num_cpus", "caches", "load_avg", "library_build_type"})
    EXPECT_TRUE(ours["context"].contains(k)) << k;
  EXPECT_EQ(ours["context"]["date"], "2026-12-13T16:55:00+00:00");
  EXPECT_EQ(ours["context"]["device_name"], "llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_EQ(ours["context"]["driver_version"], "25.0.7");
  EXPECT_EQ(ours["context"]["mesa_version"], "25.0.7");
}

// compare.py (tools/gbench/report.py) groups entries by `name`, keeps those with time_unit,
// real_time and cpu_time, pairs repetitions in order, and tells aggregates by run_type and
// aggregate_name; its U test needs at least two repetitions per side.
TEST(BenchmarkJson, OneBenchmarkPerScenarioPassWithFramesAsRepetitions) {
  Json j = benchmarkJson(sampleRun(), sampleResults());
  std::vector<double> reps;
  std::map<std::string, double> aggregates;
  std::set<std::string> names;
  for (const Json& b : j["benchmarks"]) {
    names.insert(b["name"].get<std::string>());
    ASSERT_TRUE(b.contains("real_time") && b.contains("cpu_time") && b.contains("time_unit"));
    EXPECT_EQ(b["real_time"], b["cpu_time"]);  // GPU pass times have no CPU time of their own
    if (b["run_name"] != "smoke/jitter-flicker/shadows") continue;
    EXPECT_EQ(b["repetitions"], 3);
    if (b["run_type"] == "iteration") {
      EXPECT_EQ(b["name"], "smoke/jitter-flicker/shadows");
      EXPECT_EQ(b["iterations"], 1);
      EXPECT_EQ(b["repetition_index"], reps.size());
      reps.push_back(b["real_time"].get<double>());
    } else {
      EXPECT_EQ(b["name"], "smoke/jitter-flicker/shadows_" + b["aggregate_name"].get<std::string>());
      aggregates[b["aggregate_name"].get<std::string>()] = b["real_time"].get<double>();
    }
  }
  EXPECT_EQ(reps, (std::vector<double>{1.4, 1.5, 1.6}));
  EXPECT_DOUBLE_EQ(aggregates.at("mean"), 1.5);
  EXPECT_DOUBLE_EQ(aggregates.at("median"), 1.5);
  EXPECT_NEAR(aggregates.at("stddev"), 0.1, 1e-12);  // sample standard deviation, as Google Benchmark's
  // Two measured scenarios with one pass each; the errored one has no timings.
  EXPECT_EQ(names, (std::set<std::string>{"smoke/jitter-flicker/shadows", "smoke/jitter-flicker/shadows_mean", "smoke/jitter-flicker/shadows_median",
                                          "smoke/jitter-flicker/shadows_stddev", "smoke/weak-control/shadows", "smoke/weak-control/shadows_mean",
                                          "smoke/weak-control/shadows_median", "smoke/weak-control/shadows_stddev"}));
}

TEST(BenchmarkJson, EvenCountsTakeTheMeanOfTheMiddleTwoAsMedian) {
  std::vector<ScenarioResult> r = {sampleResults()[0]};
  r[0].passes["shadows"].samplesMs = {4.0, 1.0, 2.0, 3.0};
  Json j = benchmarkJson(sampleRun(), r);
  for (const Json& b : j["benchmarks"]) {
    if (b.value("aggregate_name", "") == "median") {
      EXPECT_DOUBLE_EQ(b["real_time"].get<double>(), 2.5);
    }
  }
}

}  // namespace
}  // namespace sb
