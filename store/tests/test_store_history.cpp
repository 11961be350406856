// Which runs a history holds (the series key, complete runs only, the newest N, oldest first) and
// what pruning takes away, on both backends.
#include "database.h"
#include "shadowbench/store/history_baseline.h"
#include "shadowbench/store/store.h"
#include "store_samples.h"
#include "test_backends.h"

namespace sb::store {
namespace {

using test::sampleRun;
using test::sampleScenario;

class HistoryTest : public ::testing::TestWithParam<test::Backend> {
 protected:
  void SetUp() override { store = Store::open(test::freshUri(GetParam())); }
  // A complete run of one scenario whose shadow pass took `ms`.
  void night(const std::string& id, int day, double ms, const std::string& branch = "main", const std::string& cpu = "AMD EPYC 7B13") {
    char start[32];
    std::snprintf(start, sizeof start, "2026-11-%02dT02:00:00Z", day);
    RunInfo run = sampleRun(id, start, branch, cpu);
    store->beginRun(run, "out/" + id);
    store->addScenario(id, sampleScenario("jitter-flicker", ms));
    run.exitCode = 0;
    store->finishRun(run);
  }
  std::vector<double> shadowMedians(const SeriesKey& k, size_t n, const std::string& exclude = "") const {
    std::vector<double> out;
    for (const HistoryEntry& e : store->history(k, n, exclude)) out.push_back(e.passes.at("shadows").medianMs);
    return out;
  }
  std::unique_ptr<Store> store;
  SeriesKey key{"smoke", "jitter-flicker", "main", "llvmpipe (LLVM 15.0.6, 256 bits)", "AMD EPYC 7B13", "", ""};
};
SB_STORE_BACKENDS(HistoryTest);

TEST_P(HistoryTest, TheNewestRunsOfTheSeriesOldestFirst) {
  for (int d = 1; d <= 6; ++d) night("n" + std::to_string(d), d, d);
  EXPECT_EQ(shadowMedians(key, 3), (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(shadowMedians(key, 10), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(shadowMedians(key, 3, "n6"), (std::vector<double>{3, 4, 5})) << "the run being judged is not its own baseline";
}

TEST_P(HistoryTest, OtherBranchesCpusAndScenariosAreOtherSeries) {
  night("main1", 1, 1.0);
  night("feature", 2, 2.0, "feature/x");
  night("intel", 3, 3.0, "main", "Intel Xeon");
  night("main2", 4, 4.0);
  EXPECT_EQ(shadowMedians(key, 10), (std::vector<double>{1, 4}));
  SeriesKey anyCpu = key;
  anyCpu.cpuModel = "";
  EXPECT_EQ(shadowMedians(anyCpu, 10), (std::vector<double>{1, 3, 4}));
  SeriesKey other = key;
  other.scenario = "penumbra";
  EXPECT_TRUE(store->history(other, 10).empty());
}

TEST_P(HistoryTest, AnIncompleteRunIsListedButNeverInAHistory) {
  night("n1", 1, 1.0);
  RunInfo killed = sampleRun("killed", "2026-11-02T02:00:00Z");
  store->beginRun(killed, "out/killed");
  store->addScenario("killed", sampleScenario("jitter-flicker", 99.0));
  EXPECT_EQ(shadowMedians(key, 10), (std::vector<double>{1}));
  std::vector<StoredRun> runs = store->runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].info.id, "killed");
  EXPECT_FALSE(runs[0].complete);
}

TEST_P(HistoryTest, AFailedScenarioIsNoBaselineUntilBlessed) {
  night("n1", 1, 1.0);
  RunInfo failed = sampleRun("n2", "2026-11-02T02:00:00Z");
  store->beginRun(failed, "out/n2");
  store->addScenario("n2", sampleScenario("jitter-flicker", 2.0, Status::Fail));
  store->finishRun(failed);
  night("n3", 3, 3.0);
  EXPECT_EQ(shadowMedians(key, 10), (std::vector<double>{1, 2, 3})) << "the whole series";
  auto baselines = [&] {
    std::vector<double> out;
    for (const HistoryEntry& e : store->history(key, 10, "", true)) out.push_back(e.passes.at("shadows").medianMs);
    return out;
  };
  EXPECT_EQ(baselines(), (std::vector<double>{1, 3})) << "a regression is not a baseline";
  store->recordBlessing({"smoke", "jitter-flicker", "n2", "ana", "the slower pass is the new normal", "0123abcd", "2026-11-04T00:00:00Z"});
  EXPECT_EQ(baselines(), (std::vector<double>{1, 2, 3})) << "until someone blesses it";
}

TEST_P(HistoryTest, ABaselineFromHistoryTakesMediansSpreadsAndEachRunsLowerQuartile) {
  for (int d = 1; d <= 4; ++d) night("n" + std::to_string(d), d, 2.0 * d);
  BaselineScenario b = baselineFromHistory(store->history(key, 10), HistoryOptions{});
  EXPECT_TRUE(b.fromHistory);
  EXPECT_EQ(b.historyRuns, 4u);
  // Each night's samples are (m - 0.5, m, m + 0.25): the lower quartile is m - 0.25.
  EXPECT_EQ(b.passHistoryMs.at("shadows"), (std::vector<double>{1.75, 3.75, 5.75, 7.75}));
  EXPECT_EQ(b.metrics.at("rmse/visibility/all/light0"), MetricValue::of(0.0123456789012345));
  EXPECT_EQ(b.metricSpread.at("rmse/visibility/all/light0"), 0.001) << "identical values: the recorded spread";
  EXPECT_FALSE(b.metrics.count("psnr/visibility/umbra/light0")) << "a metric null in every run has no baseline value";
}

TEST_P(HistoryTest, PruningKeepsTheNewestRunsAndTheRecentDays) {
  for (int d = 1; d <= 10; ++d) night("n" + std::to_string(d), d, d);
  EXPECT_EQ(store->prune({std::nullopt, 6, ""}), 4u);
  EXPECT_EQ(shadowMedians(key, 100), (std::vector<double>{5, 6, 7, 8, 9, 10}));
  // Each night's run starts at 02:00. Seven days before the 11th at 01:00 is the 4th at 01:00: every
  // run left is newer. Three days before is the 8th at 01:00: the 8th's run stays, the 7th's goes.
  EXPECT_EQ(store->prune({7, std::nullopt, "2026-11-11T01:00:00Z"}), 0u);
  EXPECT_EQ(store->prune({3, std::nullopt, "2026-11-11T01:00:00Z"}), 3u);
  EXPECT_EQ(shadowMedians(key, 100), (std::vector<double>{8, 9, 10}));
  EXPECT_EQ(store->runs().size(), 3u);
  EXPECT_THROW(store->prune({1, std::nullopt, "yesterday"}), StoreError);
}

}  // namespace
}  // namespace sb::store
