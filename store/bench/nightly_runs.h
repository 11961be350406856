#pragma once
// Generated nightly runs for the store's and the service's benchmarks: scenarios with the shape real
// ones have (reports/tests' smoke report), one run a night, and a fresh store to hold them.
#include "shadowbench/store/store.h"

#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>

namespace sb::bench {

namespace fs = std::filesystem;

inline constexpr int kScenarios = 17;  // nightly.json
inline constexpr int kMetrics = 144;   // per scenario, as the smoke suite's report holds

inline ScenarioResult scenario(int i, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ScenarioResult r;
  r.suite = "nightly";
  r.name = "scenario-" + std::to_string(i);
  r.suiteFile = "suites/nightly.json";
  r.status = Status::Pass;
  r.seconds = 30.0 * u(rng);
  for (int m = 0; m < kMetrics; ++m) {
    std::string key = "metric" + std::to_string(m) + "/visibility/all/light0";
    r.metrics[key] = m % 20 == 0 ? MetricValue::none("the region holds fewer than 64 pixels") : MetricValue::of(u(rng));
    if (m % 4 == 0) r.metricSpread[key] = 0.01 * u(rng);
  }
  for (const char* pass : {"blas", "tlas", "gbuffer", "gbuffer_unjittered", "shadows"}) {
    PassStats p;
    for (int f = 0; f < 16; ++f) p.samplesMs.push_back(1.0 + u(rng));
    p.medianMs = p.samplesMs[8];
    r.passes[pass] = p;
  }
  for (int c = 0; c < 9; ++c) r.counters["counter" + std::to_string(c)] = 1000.0 * u(rng);
  r.gates = {{"quality", "rmse/visibility/penumbra/light0", "<=", 0.3, MetricValue::of(u(rng)), Verdict::Pass, "within"},
             {"cost-shadows", "pass_ms/shadows", "baseline", 0.1, MetricValue::of(2.0), Verdict::Pass, "within"}};
  ControlResult control;
  control.name = "known-bad";
  control.verdict = ControlVerdict::FailsAsExpected;
  control.gates = {r.gates[0]};
  control.gates[0].verdict = Verdict::Fail;
  r.controls = {control};
  return r;
}

inline RunInfo run(int night) {
  RunInfo r;
  char start[32];
  std::time_t t = 1798761600 + static_cast<std::time_t>(night) * 86400;  // 2027-01-01 onwards
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(start, sizeof start, "%Y-%m-%dT02:00:00Z", &tm);
  r.id = "night-" + std::to_string(night);
  r.group = r.id;
  r.suites = {"suites/nightly.json"};
  r.start = start;
  r.end = start;
  r.commit = "0123abcd";
  r.branch = "main";
  r.host = "ci-runner-1";
  r.cpuModel = "AMD EPYC 7B13";
  r.device = {"llvmpipe (LLVM 15.0.6, 256 bits)", "llvmpipe", "25.0.7", "25.0.7"};
  r.exitCode = 0;
  return r;
}

// A fresh store: a new SQLite file, or the PostgreSQL database SHADOWBENCH_BENCH_STORE names
// (emptied by the caller; the benchmark only adds runs with new ids).
struct BenchStore {
  fs::path dir;
  std::string uri;
  explicit BenchStore(const std::string& tag) {
    if (const char* pg = std::getenv("SHADOWBENCH_BENCH_STORE")) {
      uri = pg;
      return;
    }
    dir = fs::temp_directory_path() / ("sb-store-bench-" + tag + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    uri = (dir / "results.sqlite").string();
  }
  ~BenchStore() {
    if (!dir.empty()) fs::remove_all(dir);
  }
};

inline void fill(store::Store& s, int firstNight, int nights, int scenarios) {
  std::mt19937 rng(static_cast<uint32_t>(firstNight));
  for (int n = firstNight; n < firstNight + nights; ++n) {
    RunInfo r = run(n);
    s.beginRun(r, "out/" + r.id);
    for (int i = 0; i < scenarios; ++i) s.addScenario(r.id, scenario(i, rng));
    s.finishRun(r);
  }
}

}  // namespace sb::bench
