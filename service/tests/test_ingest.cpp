// Ingest (POST /api/runs, docs/service.md): every refusal, each leaving the store as it was, and
// what a good upload stores; concurrent shards stored once each.
#include "service_fixture.h"

#include "ingest.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <thread>

namespace sb::service::test {
namespace {

using Json = nlohmann::json;

class Ingest : public ServiceTest {
 protected:
  void expectRefused(const httplib::Result& r, int status, const std::string& part) {
    ASSERT_TRUE(r) << "no answer";
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_NE(r->body.find(part), std::string::npos) << r->body;
    EXPECT_TRUE(store->runs().empty()) << "a refused request stored a run";
  }
};
SB_STORE_BACKENDS(Ingest);

TEST_P(Ingest, ARunWithItsArtefactsIsStoredAndReadBack) {
  auto r = upload(report("run-1"), {{"artefact", "<html>report</html>", "report.html", "text/html"},
                                    {"artefact", "PNG", "smoke/jitter-flicker/renderer.png", "image/png"}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(Json::parse(r->body)["scenarios"], 2);
  std::optional<store::StoredRun> run = store->run("run-1");
  ASSERT_TRUE(run);
  EXPECT_TRUE(run->complete);
  EXPECT_EQ(run->scenarios, 2);
  EXPECT_EQ(store->artefactPaths("run-1"), (std::vector<std::string>{"report.html", "report.json", "smoke/jitter-flicker/renderer.png"}));
  auto html = client().Get("/api/runs/run-1/files/report.html");
  ASSERT_TRUE(html);
  EXPECT_EQ(html->status, 200);
  EXPECT_EQ(html->body, "<html>report</html>");
  EXPECT_EQ(html->get_header_value("Content-Type"), "text/html");
}

TEST_P(Ingest, NoTokenOrAWrongOneIs401) {
  expectRefused(upload(report("run-1"), {}, ""), 401, "bearer token");
  expectRefused(upload(report("run-1"), {}, "s3cret-tokem"), 401, "bearer token");
  expectRefused(upload(report("run-1"), {}, "s3cret-token-and-more"), 401, "bearer token");
}

TEST_P(Ingest, MalformedJsonIs400WithTheReason) {
  expectRefused(upload("{\"schema_version\": 1, \"run\": "), 400, "not valid JSON");
}

TEST_P(Ingest, AReportThatBreaksTheSchemaIs400NamingTheField) {
  Json j = Json::parse(report("run-1"));
  j["run"].erase("id");
  expectRefused(upload(j.dump()), 400, "run.id");
  j = Json::parse(report("run-1"));
  j["scenarios"][0]["status"] = "sort of";
  expectRefused(upload(j.dump()), 400, "scenarios[0].status");
  j = Json::parse(report("run-1"));
  j["schema_version"] = 99;
  expectRefused(upload(j.dump()), 400, "schema_version");
}

TEST_P(Ingest, AnUnfinishedRunIs400) {
  Json j = Json::parse(report("run-1"));
  j["run"]["end"] = nullptr;
  expectRefused(upload(j.dump()), 400, "did not finish");
}

TEST_P(Ingest, PastTheSizeLimitIs413) {
  auto r = upload(report("run-1"), {{"artefact", std::string(options.maxUploadBytes + 1, 'x'), "big.bin", "application/octet-stream"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_TRUE(store->runs().empty());
}

TEST_P(Ingest, ArtefactsMustStayInsideTheRun) {
  for (const char* path : {"../escape.html", "/etc/passwd", "images/../../up.png", "a\\b.png", ""}) {
    expectRefused(upload(report("run-1"), {{"artefact", "x", path, "text/plain"}}), 400, "not a path inside the run folder");
  }
  EXPECT_EQ(artefactPath("images/./a.png"), "images/a.png");
  EXPECT_EQ(artefactPath("a/b/../c.png"), "a/c.png");
}

TEST_P(Ingest, SqlInStringsIsStoredInert) {
  Json j = Json::parse(report("run'); DROP TABLE runs; --"));
  j["scenarios"][0]["name"] = "x'); DELETE FROM scenarios; --";
  j["run"]["branch"] = "main' OR '1'='1";
  auto r = upload(j.dump());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  ASSERT_EQ(store->runs().size(), 1u);
  EXPECT_EQ(store->runs()[0].info.id, "run'); DROP TABLE runs; --");
  EXPECT_EQ(store->runs()[0].info.branch, "main' OR '1'='1");
  EXPECT_EQ(store->scenarioStatuses("run'); DROP TABLE runs; --").count("smoke/x'); DELETE FROM scenarios; --"), 1u);
}

// ci/nightly --bench's folder, as libbenchmark writes it (one repetition, a user counter).
std::string benchmarkFile(const std::string& unit = "ms") {
  return Json{{"context", {{"date", "2026-12-13T17:01:00+00:00"}, {"library_build_type", "release"}}},
              {"benchmarks",
               {{{"name", "BM_FlipErrorMap/640/360"}, {"run_name", "BM_FlipErrorMap/640/360"}, {"run_type", "iteration"}, {"repetitions", 1},
                 {"repetition_index", 0}, {"threads", 1}, {"iterations", 40}, {"real_time", 18.5}, {"cpu_time", 18.1}, {"time_unit", unit},
                 {"Mpixels/s", 12.4}}}}}
      .dump();
}

TEST_P(Ingest, ARunsBenchmarksAreStoredAsItsBenchRun) {
  auto r = upload(report("run-1"), {{"artefact", benchmarkFile(), "bench/flip_bench.json", "application/json"}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  Json body = Json::parse(r->body);
  EXPECT_EQ(body["bench_run"], "run-1-bench");
  EXPECT_EQ(body["benchmarks"], 1);
  std::optional<store::StoredRun> bench = store->run("run-1-bench");
  ASSERT_TRUE(bench);
  EXPECT_TRUE(bench->complete);
  EXPECT_EQ(bench->info.group, store->run("run-1")->info.groupOrId());
  EXPECT_EQ(bench->info.start, "2026-12-13T17:01:00Z");
  EXPECT_EQ(store->scenarioStatuses("run-1-bench"), (std::map<std::string, Status>{{"bench/flip_bench", Status::Pass}}));
  store::SeriesKey key;
  key.suite = "bench";
  key.scenario = "flip_bench";
  std::vector<store::HistoryEntry> h = store->history(key, 10);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].passes.at("BM_FlipErrorMap/640/360").samplesMs, std::vector<double>{18.5});
  EXPECT_EQ(*h[0].metrics.at("BM_FlipErrorMap/640/360/Mpixels/s").value, 12.4);
  EXPECT_TRUE(store->artefact("run-1", "bench/flip_bench.json")) << "the file stays with the run too";
}

TEST_P(Ingest, AMalformedBenchmarkFileIs400NamingTheField) {
  expectRefused(upload(report("run-1"), {{"artefact", benchmarkFile("parsec"), "bench/flip_bench.json", "application/json"}}), 400,
                "bench/flip_bench.json: benchmarks[0].time_unit");
}

TEST_P(Ingest, TheSameRunTwiceIs409AndStoredOnce) {
  ASSERT_EQ(upload(report("run-1"))->status, 201);
  auto r = upload(report("run-1"));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409) << r->body;
  EXPECT_EQ(store->runs().size(), 1u);
}

TEST_P(Ingest, EightShardsAtOnceAreEachStoredOnce) {
  std::vector<std::thread> shards;
  std::atomic<int> created{0};
  for (int k = 0; k < 8; ++k)
    shards.emplace_back([&, k] {
      auto r = upload(report("shard-" + std::to_string(k), k));
      if (r && r->status == 201) ++created;
    });
  for (std::thread& t : shards) t.join();
  EXPECT_EQ(created, 8);
  std::vector<store::StoredRun> runs = store->runs();
  ASSERT_EQ(runs.size(), 8u);
  for (const store::StoredRun& r : runs) {
    EXPECT_TRUE(r.complete) << r.info.id;
    EXPECT_EQ(r.scenarios, 2) << r.info.id;
  }
}

TEST_P(Ingest, AServiceWithoutATokenTakesNoUploads) {
  service->stop();
  thread.join();
  options.token.clear();
  service = std::make_unique<Service>(*store, options);
  port = service->bind();
  thread = std::thread([this] { service->serve(); });
  expectRefused(upload(report("run-1")), 403, "takes no uploads");
}

TEST(ServiceOptions, BindingBeyondLoopbackNeedsAToken) {
  std::unique_ptr<store::Store> s = store::Store::open(store::test::freshUri(store::test::Backend::Sqlite));
  ServiceOptions o;
  o.bind = "0.0.0.0";
  EXPECT_THROW(Service(*s, o), ServiceError);
  o.token = "t";
  EXPECT_NO_THROW(Service(*s, o));
  EXPECT_TRUE(isLoopback("127.0.0.1"));
  EXPECT_FALSE(isLoopback("10.0.0.1"));
}

TEST(ServiceOptions, TokensCompareWhole) {
  EXPECT_TRUE(sameToken("abc", "abc"));
  EXPECT_FALSE(sameToken("abd", "abc"));
  EXPECT_FALSE(sameToken("ab", "abc"));
  EXPECT_FALSE(sameToken("abcd", "abc"));
  EXPECT_FALSE(sameToken("", ""));
}

}  // namespace
}  // namespace sb::service::test
