// Google Benchmark JSON read back as a "bench" scenario: real libbenchmark output
// (data/google_benchmark_sample.json), shadowbench's own benchmark.json, and every refusal naming
// the file and the field.
#include "sample_results.h"

#include "shadowbench/reports/benchmark_json.h"
#include "shadowbench/reports/benchmark_read.h"
#include "shadowbench/vocabulary/diagnostics.h"
#include "shadowbench/vocabulary/exit_codes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace sb {
namespace {

using Json = nlohmann::ordered_json;

std::string sampleText() {
  std::ifstream in(std::string(REPORTS_TEST_DATA) + "/google_benchmark_sample.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string refusal(const Json& doc) {
  try {
    readBenchmarkText(doc.dump(), "x_bench.json", "x_bench");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(BenchmarkRead, RepetitionsAreOnePassesSamplesAndAggregatesAreLeftOut) {
  BenchmarkFile f = readBenchmarkText(sampleText(), "reference_bench.json", "reference_bench");
  const ScenarioResult& s = f.scenario;
  EXPECT_EQ(s.suite, "bench");
  EXPECT_EQ(s.name, "reference_bench");
  EXPECT_EQ(s.status, Status::Pass);
  EXPECT_EQ(f.date, "2026-12-13T18:35:49Z");
  ASSERT_EQ(s.passes.size(), 1u);
  const auto& [name, p] = *s.passes.begin();
  EXPECT_EQ(name, "rawOccluded16/64/min_time:2.000/real_time");
  Json doc = Json::parse(sampleText());
  std::vector<double> want;
  for (const Json& b : doc["benchmarks"])
    if (b["run_type"] == "iteration") want.push_back(b["real_time"].get<double>());  // already ms
  EXPECT_EQ(p.samplesMs, want);
  EXPECT_DOUBLE_EQ(p.medianMs, (want[0] + want[1]) / 2);
  EXPECT_TRUE(s.metrics.at(name + "/cpu_ms").value);
}

TEST(BenchmarkRead, TimesAreMillisecondsAndCountersAreMetrics) {
  Json doc = Json::parse(sampleText());
  Json b = doc["benchmarks"][0];
  doc["benchmarks"] = Json::array();
  for (auto [unit, scale] : {std::pair{"ns", 1e6}, {"us", 1e3}, {"ms", 1.0}, {"s", 1e-3}}) {
    Json e = b;
    e["name"] = e["run_name"] = std::string("BM_") + unit;
    e["time_unit"] = unit;
    e["real_time"] = 2.5 * scale;
    e["cpu_time"] = 2.0 * scale;
    e["items_per_second"] = 400.0;
    doc["benchmarks"].push_back(e);
  }
  const ScenarioResult s = readBenchmarkText(doc.dump(), "x.json", "x").scenario;
  for (const char* unit : {"ns", "us", "ms", "s"}) {
    const std::string n = std::string("BM_") + unit;
    EXPECT_NEAR(s.passes.at(n).medianMs, 2.5, 1e-12) << unit;
    EXPECT_NEAR(*s.metrics.at(n + "/cpu_ms").value, 2.0, 1e-12) << unit;
    EXPECT_EQ(*s.metrics.at(n + "/items_per_second").value, 400.0);
    EXPECT_FALSE(s.metrics.count(n + "/iterations")) << "a field of the entry is not a counter";
  }
}

TEST(BenchmarkRead, ABenchmarkThatFailedMakesItsBinaryAnErrorAndTheOthersStay) {
  Json doc = Json::parse(sampleText());
  Json bad = doc["benchmarks"][0];
  bad["name"] = bad["run_name"] = "BM_Broken";
  bad["error_occurred"] = true;
  bad["error_message"] = "no device";
  doc["benchmarks"].push_back(bad);
  const ScenarioResult s = readBenchmarkText(doc.dump(), "x.json", "x").scenario;
  EXPECT_EQ(s.status, Status::Error);
  EXPECT_EQ(s.error, "BM_Broken: no device");
  EXPECT_EQ(s.passes.size(), 1u);
  EXPECT_FALSE(s.passes.count("BM_Broken"));
}

TEST(BenchmarkRead, TheDateIsUtcWhateverTheOffset) {
  Json doc = Json::parse(sampleText());
  for (auto [local, utc] : {std::pair{"2026-12-22T01:30:00+02:00", "2026-12-21T23:30:00Z"}, {"2026-12-22T01:30:00-0530", "2026-12-22T07:00:00Z"},
                            {"2026-12-22 01:30:00", "2026-12-22T01:30:00Z"}, {"2026-12-22T01:30:00Z", "2026-12-22T01:30:00Z"}}) {
    doc["context"]["date"] = local;
    EXPECT_EQ(readBenchmarkText(doc.dump(), "x.json", "x").date, utc) << local;
  }
}

TEST(BenchmarkRead, MalformedFilesNameTheFileAndField) {
  const Json good = Json::parse(sampleText());
  EXPECT_NE(refusal(Json::array()).find("x_bench.json: expected Google Benchmark's JSON object"), std::string::npos);
  Json d = good;
  d.erase("context");
  EXPECT_NE(refusal(d).find("x_bench.json: context: missing required an object"), std::string::npos) << refusal(d);
  d = good;
  d["context"]["date"] = "yesterday";
  EXPECT_NE(refusal(d).find("context.date: expected an ISO 8601 date"), std::string::npos) << refusal(d);
  d = good;
  d["benchmarks"][1]["time_unit"] = "parsec";
  EXPECT_NE(refusal(d).find("benchmarks[1].time_unit: expected ns, us, ms or s"), std::string::npos) << refusal(d);
  d = good;
  d["benchmarks"][0].erase("real_time");
  EXPECT_NE(refusal(d).find("benchmarks[0].real_time: missing required a number"), std::string::npos) << refusal(d);
  d = good;
  d["benchmarks"][0]["real_time"] = 0;
  EXPECT_NE(refusal(d).find("benchmarks[0].real_time: expected a time above 0"), std::string::npos) << refusal(d);
  d = good;
  d["benchmarks"] = Json::array();
  EXPECT_NE(refusal(d).find("benchmarks: no benchmark ran"), std::string::npos) << refusal(d);
  try {
    readBenchmarkText("{\"context\": ", "y.json", "y");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("y.json: not valid JSON"), std::string::npos) << e.what();
  }
}

// shadowbench's own benchmark.json is Google Benchmark's format: it reads back to the pass samples.
TEST(BenchmarkRead, ShadowbenchsOwnBenchmarkJsonReadsBackToItsPasses) {
  const std::vector<ScenarioResult> results = sampleResults();
  const ScenarioResult s = readBenchmarkText(benchmarkJson(sampleRun(), results).dump(), "benchmark.json", "run").scenario;
  size_t passes = 0;
  for (const ScenarioResult& r : results)
    for (const auto& [pass, p] : r.passes) {
      ++passes;
      const std::string name = r.suite + "/" + r.name + "/" + pass;
      ASSERT_TRUE(s.passes.count(name)) << name;
      EXPECT_EQ(s.passes.at(name).samplesMs, p.samplesMs) << name;
    }
  EXPECT_EQ(s.passes.size(), passes);
}

TEST(BenchmarkRead, TheBenchRunIsTheRunsIdentityFromTheFirstBinaryToTheLast) {
  RunInfo run = sampleRun();
  BenchmarkFile a = readBenchmarkText(sampleText(), "a.json", "a"), b = a;
  b.date = "2026-12-13T18:40:00Z";
  b.scenario.status = Status::Error;
  const RunInfo bench = benchRunOf(run, {b, a});
  EXPECT_EQ(bench.id, run.id + "-bench");
  EXPECT_EQ(bench.group, run.groupOrId());
  EXPECT_EQ(bench.suites, std::vector<std::string>{"bench"});
  EXPECT_EQ(bench.commit, run.commit);
  EXPECT_EQ(bench.device.name, run.device.name);
  EXPECT_EQ(bench.workloadMs, run.workloadMs);
  EXPECT_EQ(bench.start, "2026-12-13T18:35:49Z");
  EXPECT_EQ(bench.end, "2026-12-13T18:40:00Z");
  EXPECT_EQ(bench.exitCode, kExitScenarioError);
}

}  // namespace
}  // namespace sb
