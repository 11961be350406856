// The store's costs at nightly scale: recording a nightly run (17 scenarios of 144 metrics, their
// gates, controls, timings and counters, each scenario in its own transaction), reading one
// scenario's history out of a store of 1,000 runs, and the size of a SQLite store holding a year of
// nightly runs; the history analysis a recorded run adds, and reading its findings. Scenarios are
// generated (nightly_runs.h).
#include "nightly_runs.h"

#include "shadowbench/store/history_baseline.h"
#include "shadowbench/store/store.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

namespace {

namespace fs = std::filesystem;
using namespace sb;
using namespace sb::bench;

void BM_RecordNightlyRun(benchmark::State& state) {
  BenchStore b("record");
  auto s = store::Store::open(b.uri);
  static int night = 100000;  // the benchmark calls this more than once; PostgreSQL keeps every run
  for (auto _ : state) fill(*s, night++, 1, kScenarios);
  state.counters["scenarios/s"] = benchmark::Counter(static_cast<double>(state.iterations() * kScenarios), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecordNightlyRun)->Unit(benchmark::kMillisecond);

// One scenario's history in a store of 1,000 nightly runs: the last N runs a gate reads, and all.
void BM_ReadHistory(benchmark::State& state) {
  static BenchStore b("history");
  static std::unique_ptr<store::Store> s = [] {
    auto st = store::Store::open(b.uri);
    fill(*st, 200000, 1000, 3);
    return st;
  }();
  store::SeriesKey key{"nightly", "scenario-1", "main", "llvmpipe (LLVM 15.0.6, 256 bits)", "AMD EPYC 7B13", "", ""};
  size_t n = static_cast<size_t>(state.range(0));
  // What a run's baseline lookup reads: the metrics its baseline gates name (two here), all passes.
  const std::vector<std::string> gated{"metric3/visibility/all/light0", "metric7/visibility/all/light0"};
  for (auto _ : state) {
    auto h = s->history(key, n, "", true, state.range(1) ? nullptr : &gated);
    BaselineScenario base = store::baselineFromHistory(h, HistoryOptions{});
    benchmark::DoNotOptimize(base);
    if (h.size() != n) state.SkipWithError("the history is short");
  }
}
// range(1) = 1: every metric of every run, as a history without a filter reads them.
BENCHMARK(BM_ReadHistory)->Args({20, 0})->Args({1000, 0})->Args({20, 1})->Args({1000, 1})->Unit(benchmark::kMillisecond);

// A year of nightly runs (365 runs of 17 scenarios) in SQLite: the file's size, per run and in all.
void BM_YearOfNightlyRuns(benchmark::State& state) {
  if (std::getenv("SHADOWBENCH_BENCH_STORE")) {
    state.SkipWithError("measures a SQLite file's size");
    return;
  }
  for (auto _ : state) {
    BenchStore b("year");
    {
      auto s = store::Store::open(b.uri);
      fill(*s, 300000, 365, kScenarios);
    }
    double bytes = 0.0;
    for (const auto& f : fs::directory_iterator(b.dir)) bytes += static_cast<double>(fs::file_size(f.path()));
    state.counters["MiB"] = bytes / (1024.0 * 1024.0);
    state.counters["KiB/run"] = bytes / 1024.0 / 365.0;
  }
}
BENCHMARK(BM_YearOfNightlyRuns)->Iterations(1)->Unit(benchmark::kSecond);

// The history analysis a recorded nightly run adds (docs/history.md): every series of its 17
// scenarios (5 passes raw and against the machine workload: 170 series; the generated gates read a
// metric the scenarios do not hold and a pass cost, which is the pass's series) over the
// default window of 60 runs, findings replaced in one transaction per scenario. Analysing the same
// run again replaces what it found, so each iteration does the whole work.
void BM_AnalyseNightlyRun(benchmark::State& state) {
  BenchStore b("analyse");
  auto s = store::Store::open(b.uri);
  std::mt19937 rng(7);
  std::string last;
  for (int n = 400000; n < 400060; ++n) {
    RunInfo r = run(n);
    r.workloadMs = {{"renderer", 2.0}, {"reference", 20.0}};
    s->beginRun(r, "out/" + r.id);
    for (int i = 0; i < kScenarios; ++i) s->addScenario(r.id, scenario(i, rng));
    s->finishRun(r);
    last = r.id;
  }
  size_t findings = 0;
  for (auto _ : state) findings = s->analyseRun(last).size();
  state.counters["series"] = kScenarios * 5 * 2;
  state.counters["findings"] = static_cast<double>(findings);
}
BENCHMARK(BM_AnalyseNightlyRun)->Unit(benchmark::kMillisecond);

// What `history --after` reads: every finding newer than a run, out of a store whose analysis
// found them.
void BM_ReadFindings(benchmark::State& state) {
  BenchStore b("findings");
  auto s = store::Store::open(b.uri);
  std::mt19937 rng(11);
  std::string first;
  for (int n = 500000; n < 500060; ++n) {
    RunInfo r = run(n);
    r.workloadMs = {{"renderer", n >= 500030 ? 2.6 : 2.0}};  // a machine change half way: raw steps
    s->beginRun(r, "out/" + r.id);
    for (int i = 0; i < kScenarios; ++i) {
      ScenarioResult sc = scenario(i, rng);
      if (n >= 500030)
        for (auto& [pass, p] : sc.passes)
          for (double& ms : p.samplesMs) ms *= 1.3;
      s->addScenario(r.id, sc);
    }
    s->finishRun(r);
    s->analyseRun(r.id);
    if (first.empty()) first = r.id;
  }
  store::FindingFilter f;
  f.after = first;
  size_t n = 0;
  for (auto _ : state) n = s->findings(f).size();
  state.counters["findings"] = static_cast<double>(n);
}
BENCHMARK(BM_ReadFindings)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
