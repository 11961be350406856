#pragma once
// Google Benchmark's JSON (--benchmark_out_format=json), one file per benchmark binary as ci/bench
// writes them, read back as scenarios of the suite "bench" so that the results store keeps every
// benchmark as a cost series beside the nightly run it ran with (docs/store.md, "Benchmarks"):
// - each benchmark is a pass: its samples are the real times of its repetitions, in ms;
// - its CPU time and user counters are metrics <benchmark>/cpu_ms and <benchmark>/<counter>;
// - a benchmark that reported an error makes its binary's scenario an error, the others kept.
// A malformed file is an InputError naming the file and the field; nothing is half-read.
#include "shadowbench/harness/run_info.h"
#include "shadowbench/harness/scenario_result.h"

#include <filesystem>
#include <string>
#include <vector>

namespace sb {

inline constexpr const char* kBenchSuite = "bench";

struct BenchmarkFile {
  ScenarioResult scenario;  // suite "bench", named for the binary
  std::string date;         // when the binary started (its context.date), UTC ISO 8601
};

// `name` names the file in errors; the scenario is named `binary`.
BenchmarkFile readBenchmarkText(const std::string& text, const std::string& name, const std::string& binary);
// Every <binary>.json in a folder (ci/bench's $BENCH_OUT), by name. A folder with none is an error.
std::vector<BenchmarkFile> readBenchmarkFolder(const std::filesystem::path& dir);

// The run that holds the benchmarks measured with `run`: its identity (commit, branch, device,
// host, CPU model, machine workload, run group) under the id <run>-bench and the suite "bench",
// from the first binary's start to the last one's, so that its series are read per machine as
// the nightly's are and the ratio series divide by the same workload.
RunInfo benchRunOf(const RunInfo& run, const std::vector<BenchmarkFile>& files);

}  // namespace sb
