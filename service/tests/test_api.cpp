// The read API (docs/api.yaml): runs with filters, one run, the series with their findings, the
// findings newer than a run, and 100 readers at once.
#include "service_fixture.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <thread>

namespace sb::service::test {
namespace {

using Json = nlohmann::json;

class Api : public ServiceTest {
 protected:
  Json get(const std::string& path, int status = 200) {
    auto r = client().Get(path);
    EXPECT_TRUE(r) << path;
    if (!r) return nullptr;
    EXPECT_EQ(r->status, status) << path << ": " << r->body;
    return Json::parse(r->body);
  }
  // Twelve nights; from night 7 the shadow pass is three times slower.
  void nights() {
    for (int k = 1; k <= 12; ++k) ASSERT_EQ(upload(report("night-" + std::to_string(100 + k), k, k >= 7 ? 6.0 : 2.0))->status, 201);
  }
};
SB_STORE_BACKENDS(Api);

TEST_P(Api, RunsNewestFirstWithFilters) {
  nights();
  Json runs = get("/api/runs?limit=5");
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_EQ(runs[0]["id"], "night-112");
  EXPECT_EQ(runs[0]["complete"], true);
  EXPECT_EQ(get("/api/runs?branch=main").size(), 12u);
  EXPECT_TRUE(get("/api/runs?branch=feature").empty());
  EXPECT_EQ(get("/api/runs?suite=smoke").size(), 12u);
  EXPECT_EQ(get("/api/runs?cpu_model=AMD%20EPYC%207B13").size(), 12u);
  get("/api/runs?limit=many", 400);
}

TEST_P(Api, OneRunWithItsScenariosAndFiles) {
  nights();
  Json run = get("/api/runs/night-101");
  EXPECT_EQ(run["scenarios"], 2);
  EXPECT_EQ(run["scenario_statuses"].size(), 2u);
  EXPECT_EQ(run["artefacts"], Json::array({"report.json"}));
  EXPECT_EQ(get("/api/runs/no-such-run", 404)["error"], "no run no-such-run");
  get("/api/runs/night-101/files/../../etc/passwd", 404);
}

TEST_P(Api, SeriesCarryTheirPointsAndFindings) {
  nights();
  Json series = get("/api/series?suite=smoke&scenario=jitter-flicker&metric=pass_ms/shadows");
  ASSERT_EQ(series.size(), 1u) << series.dump();
  EXPECT_EQ(series[0]["points"].size(), 12u);
  EXPECT_DOUBLE_EQ(series[0]["points"][0]["value"].get<double>(), 2.0);
  ASSERT_EQ(series[0]["findings"].size(), 1u) << series.dump();
  EXPECT_EQ(series[0]["findings"][0]["run"], "night-107");
  EXPECT_EQ(series[0]["findings"][0]["kind"], "step");
}

TEST_P(Api, ChangesNewerThanARun) {
  nights();
  Json all = get("/api/changes?metric=pass_ms/*");
  ASSERT_FALSE(all.empty());
  for (const Json& f : all) EXPECT_EQ(f["run"], "night-107") << f.dump();
  EXPECT_EQ(get("/api/changes?metric=pass_ms/*&after=night-106").size(), all.size());
  EXPECT_TRUE(get("/api/changes?metric=pass_ms/*&after=night-107").empty());
  get("/api/changes?after=no-such-run", 404);
}

TEST_P(Api, AHundredReadersAtOnceAreEachAnswered) {
  nights();
  std::atomic<int> answered{0};
  std::vector<std::thread> readers;
  for (int k = 0; k < 100; ++k)
    readers.emplace_back([&, k] {
      auto r = client().Get(k % 2 ? "/api/runs" : "/api/series?metric=pass_ms/shadows");
      if (r && r->status == 200 && !r->body.empty()) ++answered;
    });
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(answered, 100);
}

}  // namespace
}  // namespace sb::service::test
