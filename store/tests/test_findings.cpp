// The history analysis over the store (docs/history.md), on both backends: synthetic nights with a
// fixed seed, recorded and analysed one at a time as `run` does. A step in one pass is found at its
// run and nowhere else; a machine that is slower as a whole moves the raw costs and not their ratio
// to the machine workload; a new Mesa version starts new series; re-analysing a moving window
// revises a finding instead of writing it again.
#include "shadowbench/harness/machine_workload.h"
#include "shadowbench/store/store.h"
#include "store_samples.h"
#include "test_backends.h"

#include <cmath>
#include <random>

namespace sb::store {
namespace {

using test::sampleRun;
using test::sampleScenario;

constexpr const char* kGated = "temporal_std/visibility/all/light0";

// One night's costs: the shadow and G-buffer passes' lower quartiles and the machine workload.
struct Night {
  double shadowsMs = 4.0, gbufferMs = 1.25, workloadMs = 2.0;
  std::string mesa = "25.0.7";
};

// A pass whose lower quartile is `ms`: the statistic the series take (series.h).
PassStats pass(double ms) { return PassStats{ms * 1.05, {ms, ms, ms * 1.05, ms * 1.1}}; }

class FindingsTest : public ::testing::TestWithParam<test::Backend> {
 protected:
  void SetUp() override { store = Store::open(test::freshUri(GetParam())); }
  static std::string id(int k) { return "night-" + std::string(k < 10 ? "0" : "") + std::to_string(k); }
  // Night k (1-based), recorded complete and analysed; each cost with 3% lognormal noise.
  void record(int k, Night n) {
    char start[32];
    std::snprintf(start, sizeof start, "2026-10-%02dT02:%02d:00Z", 1 + (k - 1) / 24, (k - 1) % 24 * 2);
    RunInfo run = sampleRun(id(k), start);
    run.device.mesaVersion = n.mesa;
    run.workloadMs = {{kWorkloadRenderer, n.workloadMs * noise()}};
    store->beginRun(run, "out/" + id(k));
    ScenarioResult r = sampleScenario("jitter-flicker", 0.0);
    r.passes["shadows"] = pass(n.shadowsMs * noise());
    r.passes["gbuffer"] = pass(n.gbufferMs * noise());
    r.metrics[kGated] = MetricValue::of(0.01 * noise());
    store->addScenario(id(k), r);
    run.exitCode = 0;
    store->finishRun(run);
    store->analyseRun(id(k), analysis);
  }
  double noise() { return std::exp(0.03 * gauss(rng)); }
  std::vector<Finding> of(const std::string& series) {
    FindingFilter f;
    f.seriesGlob = series;
    return store->findings(f);
  }
  std::unique_ptr<Store> store;
  AnalysisOptions analysis;
  std::mt19937_64 rng{20261218};
  std::normal_distribution<double> gauss;
};
SB_STORE_BACKENDS(FindingsTest);

TEST_P(FindingsTest, AShadowPassStepIsFoundAtItsRunAndNowhereElse) {
  for (int k = 1; k <= 30; ++k) record(k, {k >= 21 ? 5.2 : 4.0});  // 30% slower from night 21
  for (const char* series : {"pass_ms/shadows", "pass_ratio/shadows"}) {
    std::vector<Finding> f = of(series);
    ASSERT_EQ(f.size(), 1u) << series;
    EXPECT_EQ(f[0].kind, FindingKind::Step);
    EXPECT_EQ(f[0].runId, id(21)) << series;
    EXPECT_NEAR(*f[0].relative, 0.30, 0.05) << series;
    EXPECT_LT(f[0].pValue, 1e-6);
    EXPECT_EQ(f[0].firstRunId, id(1));
    EXPECT_EQ(f[0].lastRunId, id(30));
    EXPECT_EQ(f[0].key.mesaVersion, "25.0.7");
  }
  EXPECT_EQ(store->findings().size(), 2u) << "nothing on the G-buffer, its ratio or the gated metric";
}

TEST_P(FindingsTest, AMachineThatIsSlowerAsAWholeMovesTheRawCostsNotTheirRatios) {
  for (int k = 1; k <= 30; ++k) {
    double m = k >= 21 ? 1.3 : 1.0;  // every cost and the workload 30% slower together
    record(k, {4.0 * m, 1.25 * m, 2.0 * m});
  }
  EXPECT_EQ(of("pass_ms/shadows").size(), 1u);
  EXPECT_EQ(of("pass_ms/gbuffer").size(), 1u);
  EXPECT_TRUE(of("pass_ratio/*").empty()) << of("pass_ratio/*").size() << " change points on the normalised series";
}

TEST_P(FindingsTest, ANewMesaVersionStartsNewSeriesInsteadOfAChangePoint) {
  for (int k = 1; k <= 30; ++k) record(k, {k >= 16 ? 5.2 : 4.0, 1.25, 2.0, k >= 16 ? "25.1.0" : "25.0.7"});
  EXPECT_TRUE(store->findings().empty()) << store->findings().size() << " findings across a driver change";
}

TEST_P(FindingsTest, ARecentFindingIsRevisedNotWrittenAgainAsTheWindowMoves) {
  analysis.window = 12;
  for (int k = 1; k <= 40; ++k) record(k, {k >= 21 ? 5.2 : 4.0});
  // Found by several runs' windows, kept once; once it left the window it stays as found.
  std::vector<Finding> f = of("pass_ms/shadows");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].runId, id(21));
}

TEST_P(FindingsTest, FindingsNewerThanARun) {
  for (int k = 1; k <= 30; ++k) record(k, {k >= 21 ? 5.2 : 4.0});
  FindingFilter f;
  f.seriesGlob = "pass_ms/*";
  f.after = id(20);
  EXPECT_EQ(store->findings(f).size(), 1u);
  f.after = id(21);
  EXPECT_TRUE(store->findings(f).empty()) << "a step is as new as its first run after it";
  f.after = "no-such-run";
  EXPECT_THROW(store->findings(f), StoreError);
}

TEST_P(FindingsTest, FindingsARunGroupMade) {
  for (int k = 1; k <= 30; ++k) record(k, {k >= 21 ? 5.2 : 4.0});
  FindingFilter f;
  f.seriesGlob = "pass_ms/*";
  f.group = "group-" + id(21);  // store_samples.h: each night its own group
  ASSERT_EQ(store->findings(f).size(), 1u) << "the step's first run after it is in the group";
  f.group = "group-" + id(22);
  EXPECT_TRUE(store->findings(f).empty());
  f.group = "no-such-group";
  EXPECT_TRUE(store->findings(f).empty());
}

TEST_P(FindingsTest, ADriftIsOneDriftNotManySteps) {
  for (int k = 1; k <= 30; ++k) record(k, {4.0 * (1.0 + 0.01 * k)});  // 1% a night
  std::vector<Finding> f = of("pass_ms/shadows");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FindingKind::Drift);
  EXPECT_NEAR(*f[0].slopePerRun, 0.04, 0.015);
  EXPECT_EQ(f[0].lastRunId, id(30));
}

TEST_P(FindingsTest, PruningARunTakesItsFindings) {
  for (int k = 1; k <= 30; ++k) record(k, {k >= 21 ? 5.2 : 4.0});
  PruneOptions p;
  p.keepRuns = 5;
  store->prune(p);
  EXPECT_TRUE(store->findings().empty());
}

TEST_P(FindingsTest, OnlyACompleteRunIsAnalysed) {
  RunInfo run = sampleRun("half", "2026-10-01T02:00:00Z");
  store->beginRun(run, "out/half");
  EXPECT_THROW(store->analyseRun("half"), StoreError);
  EXPECT_THROW(store->analyseRun("never"), StoreError);
}

}  // namespace
}  // namespace sb::store
