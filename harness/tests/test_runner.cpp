// The runner, gates and controls end to end with fake engines whose defects are known: a healthy
// scenario passes while its controls fail, a control that passes fails the scenario, one
// scenario's error does not stop the others, and the exit codes follow docs/exit-codes.md.
#include "fake_engines.h"

#include "shadowbench/harness/runner.h"
#include "shadowbench/scene/suite_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <unistd.h>

namespace sb {
namespace {

Suite suite(const std::string& scenarios) { return fakeSuite(scenarios); }

const char* kFlickerGates = R"("gates": [{"name": "quality", "metric": "rmse", "threshold": 0.01},
                                         {"name": "flicker", "metric": "temporal_std_excess", "threshold": 0.01}])";

RunSummary run(const std::vector<Suite>& suites, RendererEngine& r, const RunOptions& o = {}, BaselineLookup b = {}) {
  FakeReference ref;
  Collect sink;
  return runSuites(suites, r, ref, b, o, sink);
}

TEST(Runner, HealthyScenarioPassesWhileItsControlFails) {
  FakeRenderer r;
  Suite s = suite(std::string(R"({"name": "flicker", "description": "d", )") + kFlickerGates + R"(,
    "known_bad": [{"name": "jittered", "description": "origins jitter", "set": {"renderer": {"depth_mode": "jittered"}},
                   "expect_fail": ["flicker"]}]})");
  RunSummary sum = run({s}, r);
  ASSERT_EQ(sum.results.size(), 1u);
  const ScenarioResult& res = sum.results[0];
  EXPECT_EQ(res.status, Status::Pass) << res.error;
  ASSERT_EQ(res.controls.size(), 1u);
  EXPECT_EQ(res.controls[0].verdict, ControlVerdict::FailsAsExpected);
  EXPECT_EQ(res.controls[0].gates.size(), 1u);  // only the gate it names
  EXPECT_EQ(res.controls[0].gates[0].verdict, Verdict::Fail);
  EXPECT_EQ(*res.metrics.at("rmse/visibility/all/light0").value, 0.0);
  EXPECT_EQ(*res.metrics.at("flip_mean/visibility/penumbra/light0").value, 0.0);
  EXPECT_EQ(*res.metrics.at("flip_ppd").value, 67.0);
  EXPECT_EQ(sum.exitCode, 0);
  EXPECT_EQ(r.frames, 2 * (1 + 4) + 1);  // scenario and control, warm-up and timed each, and frame 0 again
}

TEST(Runner, TimingFramesAddCostSamplesWithoutChangingWhatIsMeasured) {
  FakeRenderer plain, timed;
  Suite a = suite(std::string(R"({"name": "a", "description": "d", )") + kFlickerGates + "}");
  Suite b = suite(std::string(R"({"name": "a", "description": "d", "timing_frames": 12, )") + kFlickerGates + "}");
  RunSummary pa = run({a}, plain), pb = run({b}, timed);
  ASSERT_EQ(pb.results[0].status, Status::Pass) << pb.results[0].error;
  EXPECT_EQ(pa.results[0].passes.at("shadows").samplesMs.size(), 4u);
  EXPECT_EQ(pb.results[0].passes.at("shadows").samplesMs.size(), 12u);
  EXPECT_EQ(timed.frames, plain.frames + 8);  // eight more frames rendered, for their timings
  // The quality metrics see the four measured frames only.
  for (const auto& [key, v] : pa.results[0].metrics) {
    if (key.rfind("pass_ms", 0) == 0) continue;
    ASSERT_TRUE(pb.results[0].metrics.count(key)) << key;
    EXPECT_EQ(v.value, pb.results[0].metrics.at(key).value) << key;
  }
}

// Timing-only frames are for pass costs: a control judged on quality renders its measured frames
// alone, one judged on a cost gate its timing frames too.
TEST(Runner, AControlRendersTimingFramesOnlyWhenACostGateJudgesIt) {
  const std::string gates = R"("gates": [{"name": "quality", "metric": "rmse", "threshold": 0.01},
                                         {"name": "shadows", "metric": "pass_ms", "pass": "shadows", "comparison": "baseline", "threshold": 0.1}])";
  auto framesOf = [&](const std::string& expectFail) {
    FakeRenderer r;
    Suite s = suite(std::string(R"({"name": "a", "description": "d", "timing_frames": 12, )") + gates +
                    R"(, "known_bad": [{"name": "slow", "description": "d", "set": {"renderer": {"debug": {"delay_ms": {"shadows": 2}}}},
                                        "expect_fail": [")" + expectFail + R"("]}]})");
    RunSummary sum = run({s}, r);
    EXPECT_NE(sum.results[0].status, Status::Error) << sum.results[0].error;
    return r.frames;
  };
  const int scenario = 1 + 4 + 8 + 1;  // warm-up, measured, timing-only, frame 0 again
  EXPECT_EQ(framesOf("quality"), scenario + 1 + 4);
  EXPECT_EQ(framesOf("shadows"), scenario + 1 + 4 + 8);
}

TEST(Runner, AControlThatPassesMeansTheGateLostItsPower) {
  FakeRenderer r;
  Suite s = suite(std::string(R"({"name": "weak", "description": "d", )") + kFlickerGates + R"(,
    "known_bad": [{"name": "harmless", "description": "changes nothing the gates see", "set": {"renderer": {"tile_size": 4}}}]})");
  RunSummary sum = run({s}, r);
  EXPECT_EQ(sum.results[0].controls[0].verdict, ControlVerdict::Passed);
  EXPECT_EQ(sum.results[0].status, Status::Fail);
  EXPECT_EQ(sum.exitCode, 1);
}

TEST(Runner, AGateFailsOnTheDefectItExistsFor) {
  FakeRenderer r;
  Suite s = suite(std::string(R"({"name": "broken", "description": "d", "renderer": {"debug": {"alpha_test": false}}, )") + kFlickerGates + "}");
  RunSummary sum = run({s}, r);
  EXPECT_EQ(sum.results[0].status, Status::Fail);
  EXPECT_EQ(sum.results[0].gates[0].verdict, Verdict::Fail);
  EXPECT_NE(sum.results[0].gates[0].reason.find("not <= 0.01"), std::string::npos) << sum.results[0].gates[0].reason;
  EXPECT_EQ(sum.exitCode, 1);
}

TEST(Runner, OneScenarioErrorDoesNotStopTheRest) {
  FakeRenderer r;
  Suite s = suite(std::string(R"({"name": "boom", "description": "d"}, {"name": "fine", "description": "d", )") + kFlickerGates + "}");
  FakeReference ref;
  Collect sink;
  RunSummary sum = runSuites({s}, r, ref, {}, {}, sink);
  ASSERT_EQ(sum.results.size(), 2u);
  EXPECT_EQ(sum.results[0].status, Status::Error);
  EXPECT_NE(sum.results[0].error.find("device lost"), std::string::npos);
  EXPECT_EQ(sum.results[1].status, Status::Pass);
  EXPECT_EQ(sink.names, (std::vector<std::string>{"boom", "fine"}));  // each reported as it finished
  EXPECT_EQ(sum.exitCode, 3);
}

TEST(Runner, SmallRegionIsInconclusiveAndRerunOnce) {
  FakeRenderer r;
  // The fake's umbra is 15 columns: 480 pixels. Its depth-edge band is empty: inconclusive.
  Suite s = suite(R"({"name": "edges", "description": "d", "gates": [{"metric": "rmse", "region": "depth_edge", "threshold": 0.1}]})");
  RunSummary sum = run({s}, r);
  EXPECT_EQ(sum.results[0].status, Status::Inconclusive);
  EXPECT_NE(sum.results[0].gates[0].reason.find("fewer than 64"), std::string::npos) << sum.results[0].gates[0].reason;
  EXPECT_EQ(r.begins, 2);
  EXPECT_EQ(r.frames, (1 + 4 + 1) + (1 + 8 + 1));  // the rerun doubles the timed frames
  EXPECT_EQ(sum.exitCode, 4);
}

TEST(Runner, TimeLimitMakesAnError) {
  FakeRenderer r;
  r.sleepS = 0.4;
  Suite s = suite(R"({"name": "slow", "description": "d", "time_limit_s": 1})");
  RunSummary sum = run({s}, r);
  EXPECT_EQ(sum.results[0].status, Status::Error);
  EXPECT_NE(sum.results[0].error.find("time limit of 1 s exceeded"), std::string::npos) << sum.results[0].error;
}

TEST(Runner, SeedOffsetsGiveEachMetricItsSpread) {
  FakeRenderer r;
  Suite s = suite(std::string(R"({"name": "noisy", "description": "d", "seeds": {"offsets": [0, 1, 2]}, )") + kFlickerGates + "}");
  RunSummary sum = run({s}, r);
  EXPECT_EQ(r.begins, 3);
  const auto& spread = sum.results[0].metricSpread;
  ASSERT_TRUE(spread.count("rmse/visibility/all/light0"));
  // rmse over one column of 32 of error 0, 0.01, 0.02: 0, 0.01/sqrt(32), 0.02/sqrt(32); their std is 0.01/sqrt(32).
  EXPECT_NEAR(spread.at("rmse/visibility/all/light0"), 0.01 / std::sqrt(32.0), 1e-6);
  EXPECT_EQ(*sum.results[0].metrics.at("rmse/visibility/all/light0").value, 0.0);  // the first offset is the one reported
}

// Mutation testing asks only whether a gate fails: a gates-only run renders the first seed offset
// once and nothing else, and its status is its gates'.
TEST(Runner, GatesOnlyRendersWhatTheGatesReadAndNothingElse) {
  auto make = [](const std::string& depthMode) {
    return suite(std::string(R"({"name": "g", "description": "d", "seeds": {"offsets": [0, 1, 2]},
      "renderer": {"depth_mode": ")") + depthMode + R"("},
      "curves": [{"name": "c", "vary": "rays_per_pixel", "values": [1, 2], "x": "rays_per_pixel", "y": "rmse/visibility/all/light0"}],
      "known_bad": [{"name": "jittered", "description": "origins jitter", "set": {"renderer": {"depth_mode": "jittered"}},
                     "expect_fail": ["flicker"]}], )" + kFlickerGates + "}");
  };
  RunOptions o;
  o.gatesOnly = true;
  FakeRenderer r;
  RunSummary sum = run({make("unjittered")}, r, o);
  const ScenarioResult& res = sum.results[0];
  EXPECT_EQ(res.status, Status::Pass) << res.error;
  EXPECT_EQ(r.begins, 1);
  EXPECT_TRUE(res.controls.empty());
  EXPECT_TRUE(res.curves.empty());
  EXPECT_EQ(res.gates.size(), 2u);
  FakeRenderer broken;  // the scenario itself has the defect: its gates still fail it
  EXPECT_EQ(run({make("jittered")}, broken, o).results[0].status, Status::Fail);
  FakeRenderer full;
  run({make("unjittered")}, full);
  EXPECT_GT(full.begins, 3);  // without it: three offsets, the curve's points and the control
}

TEST(Runner, WritesPreviewsRelativeToTheRunFolder) {
  FakeRenderer r;
  Suite s = suite(std::string(R"({"name": "pictures", "description": "d", )") + kFlickerGates + "}");
  RunOptions o;
  o.outDir = std::filesystem::temp_directory_path() / ("sb-runner-images-" + std::to_string(::getpid()));
  RunSummary sum = run({s}, r, o);
  const auto& images = sum.results[0].images;
  // renderer, reference, difference, flip, temporal_std and the frame strip (harness/src/previews.h).
  for (const char* role : {"renderer", "reference", "difference", "flip", "temporal_std", "frame_0"}) EXPECT_TRUE(images.count(role)) << role;
  EXPECT_EQ(images.at("renderer"), "runner/pictures/renderer.png");
  for (const auto& [role, path] : images) EXPECT_TRUE(std::filesystem::exists(o.outDir / path)) << role;
  std::filesystem::remove_all(o.outDir);
}

TEST(Runner, ShardsPartitionAndGlobSelects) {
  Suite s = suite(R"({"name": "a1", "description": "d"}, {"name": "a2", "description": "d"}, {"name": "b1", "description": "d"})");
  RunOptions o;
  o.shardCount = 2;
  o.shardIndex = 0;
  EXPECT_EQ(selectScenarios({s}, o), (std::vector<std::pair<size_t, size_t>>{{0, 0}, {0, 2}}));
  o.shardIndex = 1;
  EXPECT_EQ(selectScenarios({s}, o), (std::vector<std::pair<size_t, size_t>>{{0, 1}}));
  RunOptions g;
  g.scenarioGlob = "a*";
  EXPECT_EQ(selectScenarios({s}, g).size(), 2u);
}

TEST(Runner, CostGateAgainstABaselineCatchesAKnownDelay) {
  FakeRenderer r;
  Suite s = suite(R"({"name": "cost", "description": "d", "frames": 20,
    "gates": [{"name": "shadows", "metric": "pass_ms", "pass": "shadows", "comparison": "baseline", "threshold": 0.1}],
    "known_bad": [{"name": "slow", "description": "2 ms more in the shadow pass",
                   "set": {"renderer": {"debug": {"delay_ms": {"shadows": 2}}}}}]})");
  // Without a baseline there is nothing to compare with: skipped, no rerun, the scenario passes.
  int before = r.frames;
  RunSummary first = run({s}, r);
  EXPECT_EQ(first.results[0].gates[0].verdict, Verdict::Skipped);
  EXPECT_EQ(first.results[0].status, Status::Pass);
  EXPECT_EQ(r.frames - before, (1 + 20 + 1) + (1 + 20));  // no rerun with more frames
  // The control is still judged against this run's healthy scenario.
  EXPECT_EQ(first.results[0].controls[0].verdict, ControlVerdict::FailsAsExpected);
  EXPECT_EQ(first.exitCode, 0);
  BaselineScenario base;
  for (int i = 0; i < 20; ++i) base.passes["shadows"].samplesMs.push_back(1.0 + 0.01 * (i % 5));
  base.passes["shadows"].medianMs = 1.02;
  RunSummary sum = run({s}, r, {}, [&](const Suite&, const Scenario&) { return std::optional(base); });
  EXPECT_EQ(sum.results[0].gates[0].verdict, Verdict::Pass) << sum.results[0].gates[0].reason;
  // The control is judged against this run's healthy scenario: 2 ms more fails the cost gate.
  EXPECT_EQ(sum.results[0].controls[0].verdict, ControlVerdict::FailsAsExpected) << sum.results[0].controls[0].gates[0].reason;
  EXPECT_EQ(sum.exitCode, 0);
}

TEST(Runner, AccumulatedBufferIsTheMeanOfTheTimedFrames) {
  FakeRenderer r;
  // Jittered, the fake alternates two wrong answers on columns 12..19; their mean is off by 0.25 on
  // all 8 columns: RMSE sqrt(8/32 * 0.25^2) = 0.125, where single frames average 0.171.
  Suite s = suite(R"({"name": "mean", "description": "d", "renderer": {"depth_mode": "jittered"}})");
  RunSummary sum = run({s}, r);
  const MetricMap& m = sum.results[0].metrics;
  ASSERT_TRUE(m.count("rmse/accumulated/all/light0")) << sum.results[0].error;
  EXPECT_NEAR(*m.at("rmse/accumulated/all/light0").value, 0.125, 1e-6);
  EXPECT_NEAR(*m.at("mean_abs_error/accumulated/all/light0").value, 0.0625, 1e-6);
  EXPECT_NEAR(*m.at("rmse/visibility/all/light0").value, (std::sqrt(6.0 / 128) + std::sqrt(2.0 / 128)) / 2, 1e-6);
  // A moving view has nothing to average.
  Suite moving = suite(R"({"name": "moving", "description": "d", "lights": [{"type": "directional", "direction": [0, -1, 0],
    "keyframes": [{"t": 0, "direction": [0, -1, 0]}, {"t": 1, "direction": [0.5, -1, 0]}]}]})");
  RunSummary movingRun = run({moving}, r);
  ASSERT_TRUE(movingRun.results[0].error.empty()) << movingRun.results[0].error;
  const MetricMap& mm = movingRun.results[0].metrics;
  EXPECT_FALSE(mm.at("rmse/accumulated/all/light0").value);
  EXPECT_NE(mm.at("rmse/accumulated/all/light0").note.find("view changes"), std::string::npos);
}

TEST(Runner, CurveSweepsRaysPerPixelAndAddsTheScenarioAsAPoint) {
  FakeRenderer r;
  r.errorPerRay = true;  // the fake's error falls as 1/rays
  Suite s = suite(R"({"name": "curve", "description": "d", "renderer": {"adaptive": {"enabled": true}},
    "curves": [{"name": "quality per ray", "vary": "rays_per_pixel", "values": [1, 2, 4], "x": "rays_per_pixel",
                "y": "mean_abs_error/visibility/all/light0"}]})");
  RunSummary sum = run({s}, r);
  ASSERT_EQ(sum.results[0].curves.size(), 1u) << sum.results[0].error;
  const Curve& c = sum.results[0].curves[0];
  EXPECT_EQ(c.name, "quality per ray");
  EXPECT_EQ(c.xLabel, "rays_per_pixel");
  ASSERT_EQ(c.series.size(), 2u);
  ASSERT_EQ(c.series[0].points.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    double rays = c.series[0].points[i].first;
    EXPECT_EQ(rays, (std::vector<double>{1, 2, 4})[i]);
    EXPECT_NEAR(c.series[0].points[i].second, 0.1 / rays, 1e-6);
  }
  ASSERT_EQ(c.series[1].points.size(), 1u);  // adaptive: the fake casts one ray
  EXPECT_EQ(c.series[1].points[0].first, 1.0);
}

// Matched mode hands the reference the renderer's own buffers of each frame, and nothing else.
class MatchedReference : public FakeReference {
 public:
  ReferenceFrame matchedReference(const Scenario& s, const Scene& scene, uint32_t frame, const ChannelImage& rendered) override {
    frames.push_back(frame);
    sawRendererBuffers &= rendered.find("V.0") != nullptr && rendered.find("rays.0") != nullptr;
    return FakeReference::reference(s, scene, frame);
  }
  ReferenceFrame reference(const Scenario&, const Scene&, uint32_t) override {
    throw std::runtime_error("an independent reference was asked for in matched mode");
  }
  std::vector<uint32_t> frames;
  bool sawRendererBuffers = true;
};

TEST(Runner, MatchedModeTakesTheRenderersBuffersOfEachFrame) {
  FakeRenderer r;
  MatchedReference ref;
  Collect sink;
  Suite s = suite(R"({"name": "matched", "description": "d", "reference": {"mode": "matched", "frames": [0, 2]}})");
  RunSummary sum = runSuites({s}, r, ref, {}, {}, sink);
  EXPECT_EQ(sum.results[0].status, Status::Pass) << sum.results[0].error;
  EXPECT_EQ(ref.frames, (std::vector<uint32_t>{0, 2}));
  EXPECT_TRUE(ref.sawRendererBuffers);
  // The default engine refuses matched mode by name rather than comparing with the wrong thing.
  FakeReference plain;
  RunSummary refused = runSuites({s}, r, plain, {}, {}, sink);
  EXPECT_EQ(refused.results[0].status, Status::Error);
  EXPECT_NE(refused.results[0].error.find("no matched mode"), std::string::npos) << refused.results[0].error;
}

TEST(Runner, DeterminismComparesFrameZeroRenderedAgainAfterTheOthers) {
  FakeRenderer healthy;
  Suite s = suite(R"({"name": "same", "description": "d",
    "gates": [{"name": "same", "metric": "determinism_max_diff", "threshold": 0}]})");
  RunSummary ok = run({s}, healthy);
  EXPECT_EQ(*ok.results[0].metrics.at("determinism_max_diff").value, 0.0);
  EXPECT_EQ(*ok.results[0].metrics.at("determinism_pixels").value, 0.0);
  EXPECT_EQ(ok.exitCode, 0);
  FakeRenderer drifting;
  drifting.carriesState = true;  // frame 0 comes out different once other frames were rendered
  RunSummary bad = run({s}, drifting);
  EXPECT_FLOAT_EQ(*bad.results[0].metrics.at("determinism_max_diff").value, 0.25);
  EXPECT_EQ(*bad.results[0].metrics.at("determinism_pixels").value, 1.0);
  EXPECT_EQ(bad.results[0].gates[0].verdict, Verdict::Fail);
  EXPECT_EQ(bad.exitCode, 1);
}

}  // namespace
}  // namespace sb
