// The store's contract on both backends: migrations and the refusal of a newer schema, a run's
// life from incomplete to complete, what a scenario keeps, and nothing written twice.
#include "database.h"
#include "shadowbench/store/store.h"
#include "shadowbench/store/store_sink.h"
#include "store_samples.h"
#include "test_backends.h"

#include <thread>

namespace sb::store {
namespace {

using test::sampleRun;
using test::sampleScenario;

class StoreTest : public ::testing::TestWithParam<test::Backend> {
 protected:
  void SetUp() override { uri = test::freshUri(GetParam()); }
  std::unique_ptr<Database> rawDatabase() const {
    return GetParam() == test::Backend::Sqlite ? openSqlite(uri) : openPostgres(uri);
  }
  int64_t count(const std::string& table) const { return rawDatabase()->query("SELECT COUNT(*) FROM " + table).at(0).integer(0); }
  std::string uri;
};
SB_STORE_BACKENDS(StoreTest);

TEST_P(StoreTest, OpeningMigratesOnceAndReopensAsIs) {
  EXPECT_EQ(Store::open(uri)->schemaVersion(), kStoreSchemaVersion);
  EXPECT_EQ(Store::open(uri)->schemaVersion(), kStoreSchemaVersion);
  EXPECT_EQ(count("shadowbench_schema"), kStoreSchemaVersion) << "one row per migration, applied once";
}

TEST_P(StoreTest, AStoreFromANewerShadowbenchIsRefusedAndLeftAsItIs) {
  Store::open(uri)->beginRun(sampleRun("r1", "2026-12-01T00:00:00Z"), "out/r1");
  rawDatabase()->exec("INSERT INTO shadowbench_schema (version, applied_at, by_version) VALUES ($1, $2, $3)",
                      {int64_t{kStoreSchemaVersion + 1}, std::string("2027-01-01T00:00:00Z"), std::string("9.9.9")});
  try {
    Store::open(uri);
    FAIL() << "a newer store was opened";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("newer shadowbench"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("schema " + std::to_string(kStoreSchemaVersion + 1)), std::string::npos) << e.what();
  }
  EXPECT_EQ(count("shadowbench_schema"), kStoreSchemaVersion + 1);
  EXPECT_EQ(count("runs"), 1);
}

TEST_P(StoreTest, ARunIsIncompleteUntilFinishedAndOnlyThenInAHistory) {
  auto store = Store::open(uri);
  RunInfo run = sampleRun("r1", "2026-12-01T00:00:00Z");
  store->beginRun(run, "out/r1");
  store->addScenario("r1", sampleScenario("jitter-flicker", 3.5));
  std::optional<StoredRun> stored = store->run("r1");
  ASSERT_TRUE(stored);
  EXPECT_FALSE(stored->complete);
  EXPECT_EQ(stored->scenarios, 1);
  EXPECT_EQ(stored->runDir, "out/r1");
  SeriesKey key{"smoke", "jitter-flicker", "main", run.device.name, run.cpuModel, "", ""};
  EXPECT_TRUE(store->history(key, 10).empty()) << "an incomplete run is never a baseline";
  run.end = "2026-12-01T00:10:00Z";
  run.exitCode = 1;
  store->finishRun(run);
  stored = store->run("r1");
  EXPECT_TRUE(stored->complete);
  EXPECT_EQ(stored->info.end, run.end);
  EXPECT_EQ(stored->info.exitCode, 1);
  EXPECT_EQ(stored->info.group, run.group);
  EXPECT_EQ(stored->info.suites, run.suites);
  EXPECT_EQ(stored->info.suiteHash, run.suiteHash);
  EXPECT_EQ(stored->info.device, run.device);
  EXPECT_EQ(stored->info.cpuModel, run.cpuModel);
  EXPECT_EQ(store->history(key, 10).size(), 1u);
}

TEST_P(StoreTest, AScenarioKeepsItsMetricsNullsSpreadTimingsAndVerdicts) {
  auto store = Store::open(uri);
  RunInfo run = sampleRun("r1", "2026-12-01T00:00:00Z");
  store->beginRun(run, "out/r1");
  ScenarioResult s = sampleScenario("jitter-flicker", 3.5, Status::Fail);
  store->addScenario("r1", s);
  run.exitCode = 1;
  store->finishRun(run);
  std::vector<HistoryEntry> h = store->history({"smoke", "jitter-flicker", "", "", "", "", ""}, 10);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].runId, "r1");
  EXPECT_EQ(h[0].status, Status::Fail);
  EXPECT_EQ(h[0].metrics, s.metrics) << "values to the bit, nulls with their reason";
  EXPECT_EQ(h[0].metricSpread, s.metricSpread);
  ASSERT_EQ(h[0].passes.size(), 2u);
  EXPECT_EQ(h[0].passes.at("shadows").medianMs, 3.5);
  EXPECT_EQ(h[0].passes.at("shadows").samplesMs, s.passes.at("shadows").samplesMs);
  EXPECT_EQ(count("gates"), 2) << "the scenario's gate and its control's";
  EXPECT_EQ(count("controls"), 1);
  EXPECT_EQ(count("counters"), 1);
  auto verdicts = rawDatabase()->query("SELECT control, verdict FROM gates ORDER BY control");
  EXPECT_EQ(verdicts.at(0).text(1), "pass");
  EXPECT_EQ(verdicts.at(1).text(0), "jittered-depth");
  EXPECT_EQ(verdicts.at(1).text(1), "fail");
  EXPECT_EQ(store->scenarioStatuses("r1").at("smoke/jitter-flicker"), Status::Fail);
}

TEST_P(StoreTest, NothingIsWrittenTwice) {
  auto store = Store::open(uri);
  RunInfo run = sampleRun("r1", "2026-12-01T00:00:00Z");
  store->beginRun(run, "out/r1");
  EXPECT_THROW(store->beginRun(run, "out/r1"), StoreError);
  store->addScenario("r1", sampleScenario("a", 3.0));
  EXPECT_THROW(store->addScenario("r1", sampleScenario("a", 3.0)), StoreError);
  EXPECT_THROW(store->addScenario("no-such-run", sampleScenario("b", 3.0)), StoreError);
  store->finishRun(run);
  EXPECT_THROW(store->addScenario("r1", sampleScenario("late", 3.0)), StoreError) << "a complete run takes no more scenarios";
  EXPECT_EQ(count("scenarios"), 1);
  EXPECT_EQ(count("metrics"), 2) << "the refused writes left no rows behind";
}

TEST_P(StoreTest, TheSinkLeavesARunWithAScenarioItCouldNotStoreIncomplete) {
  auto store = Store::open(uri);
  StoreSink sink(*store, "out/r1");
  RunInfo run = sampleRun("r1", "2026-12-01T00:00:00Z");
  sink.runBegin(run);
  sink.scenarioDone(sampleScenario("a", 3.0));
  sink.scenarioDone(sampleScenario("a", 3.0));  // a second write of the same scenario: refused
  run.exitCode = 0;
  sink.runFinish(run);
  ASSERT_EQ(sink.errors().size(), 1u);
  EXPECT_NE(sink.errors()[0].find("already holds smoke/a"), std::string::npos) << sink.errors()[0];
  EXPECT_FALSE(store->run("r1")->complete);
}

TEST_P(StoreTest, ConcurrentWritersLoseNothingAndWriteNothingTwice) {
  Store::open(uri);  // migrated before the writers start, as ci/test's first shard would leave it
  constexpr int kWriters = 4, kScenarios = 12;
  std::vector<std::thread> writers;
  std::vector<std::string> failures(kWriters);
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      try {
        auto store = Store::open(uri);
        RunInfo run = sampleRun("shard-" + std::to_string(w), "2026-12-01T00:00:0" + std::to_string(w) + "Z");
        run.group = "nightly";
        store->beginRun(run, "out");
        for (int s = 0; s < kScenarios; ++s) store->addScenario(run.id, sampleScenario(std::string("s").append(std::to_string(s)), 3.0 + s));
        store->finishRun(run);
      } catch (const std::exception& e) {
        failures[w] = e.what();
      }
    });
  }
  for (std::thread& t : writers) t.join();
  for (const std::string& f : failures) EXPECT_EQ(f, "");
  EXPECT_EQ(count("runs"), kWriters);
  EXPECT_EQ(count("scenarios"), kWriters * kScenarios);
  EXPECT_EQ(count("metrics"), 2 * kWriters * kScenarios);
  EXPECT_EQ(rawDatabase()->query("SELECT COUNT(*) FROM runs WHERE complete = 1 AND run_group = 'nightly'").at(0).integer(0), kWriters);
}

TEST_P(StoreTest, BlessingsAreKeptWithTheirReason) {
  auto store = Store::open(uri);
  store->recordBlessing({"smoke", "a", "r1", "ana", "new denoiser radius", "0123abcd", "2026-12-01T00:00:00Z"});
  store->recordBlessing({"smoke", "a", "r2", "ben", "driver update", "4567ef01", "2026-12-02T00:00:00Z"});
  std::vector<Blessing> b = store->blessings("smoke", "a");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].why, "new denoiser radius");
  EXPECT_EQ(b[1].by, "ben");
  EXPECT_TRUE(store->blessings("smoke", "other").empty());
}

}  // namespace
}  // namespace sb::store
