// The service's read costs over HTTP on loopback, at the scale the issue names: GET /api/series for
// one scenario over a store of 1,000 nightly runs (the dashboard's trend charts), and GET /api/runs
// (its first page). The store is SQLite, or the PostgreSQL database SHADOWBENCH_BENCH_STORE names
// (emptied by the caller). Runs are generated (store/bench/nightly_runs.h).
#include "nightly_runs.h"

#include "shadowbench/service/service.h"

#include <benchmark/benchmark.h>
#include <httplib.h>

#include <thread>

namespace {

using namespace sb;
using namespace sb::bench;

struct Served {
  BenchStore where{"service"};
  std::unique_ptr<store::Store> store;
  std::unique_ptr<service::Service> service;
  std::thread thread;
  int port = 0;
  Served() {
    store = store::Store::open(where.uri);
    fill(*store, 600000, 1000, 3);
    service::ServiceOptions o;
    o.port = 0;
    service = std::make_unique<service::Service>(*store, o);
    port = service->bind();
    thread = std::thread([this] { service->serve(); });
  }
  ~Served() {
    service->stop();
    thread.join();
  }
};

Served& served() {
  static Served s;
  return s;
}

void get(benchmark::State& state, const std::string& path) {
  httplib::Client client("127.0.0.1", served().port);
  size_t bytes = 0;
  for (auto _ : state) {
    httplib::Result r = client.Get(path);
    if (!r || r->status != 200) {
      state.SkipWithError("the service did not answer 200");
      return;
    }
    bytes = r->body.size();
  }
  state.counters["KiB"] = static_cast<double>(bytes) / 1024.0;
}

// Every series of one scenario (its gated metrics and five passes' costs) over its 1,000 runs.
void BM_GetSeries(benchmark::State& state) { get(state, "/api/series?suite=nightly&scenario=scenario-1&runs=1000"); }
BENCHMARK(BM_GetSeries)->Unit(benchmark::kMillisecond);

void BM_GetRuns(benchmark::State& state) { get(state, "/api/runs"); }
BENCHMARK(BM_GetRuns)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
