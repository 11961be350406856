// Each renderer setting that no other test varies changes what the renderer writes: tiny scenes
// (32x32, one or two frames), the setting given in the suite's JSON and read by the real parser.
// scene/tests/test_renderer_keys.cpp lists, for every renderer key, the test that shows its effect.
#include "test_scenes.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <set>
#include <thread>

namespace sb {
namespace {

using test::Json;

// The straight edge under a 30-degree sun, from above: a penumbra a few pixels wide on the ground.
Scenario softEdge(const Json& renderer, const Json& patch = Json::object()) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 30}}});
  Json p = {{"resolution", {32, 32}},
            {"frames", 2},
            {"camera", {{"eye", {0.3, 2.5, 0.01}}, {"target", {0.3, 0, 0}}, {"fov_y_deg", 40}}},
            {"renderer", renderer}};
  p.merge_patch(patch);
  return test::scenario("straight_edge_blocker", Json::object(), sun, p);
}

// A grid of pillars under a low, soft sun, seen from the sun's side: each pillar's shadow falls on the
// next one's sunlit face and on the ground at its foot, a penumbra across a depth and a normal edge.
Scenario pillars(const Json& denoiser) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {1, -0.6, 0.25}}, {"angular_diameter_deg", 10}}});
  Json p = {{"resolution", {32, 32}},
            {"frames", 1},
            {"camera", {{"eye", {-5, 2.5, 1.5}}, {"target", {0, 0.8, 0}}, {"fov_y_deg", 50}}},
            {"renderer", {{"seed_frame_index", true}, {"denoiser", denoiser}}}};
  return test::scenario("ground_with_pillars", Json{{"pillars", 9}, {"layout", 1}, {"spacing", 1.5}}, sun, p);
}

FrameResult render(const Scenario& s, uint32_t frame = 0) { return test::renderer().renderFrame(s, buildScene(s), frame); }

size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  size_t n = 0;
  for (size_t p = 0; p < std::min(a.size(), b.size()); ++p) n += a[p] != b[p];
  return n;
}

// Pixels whose rays (any light) took more than one sample: adaptive phase 2's extra rays.
size_t extraRays(const FrameResult& f) {
  size_t n = 0;
  for (float r : f.lights[0].rays) n += r > 1.0f;
  return n;
}

size_t partlyLit(const FrameResult& f) {
  size_t n = 0;
  for (size_t p = 0; p < f.coverage.size(); ++p) n += f.coverage[p] > 0.0f && f.lights[0].visibility[p] > 0.0f && f.lights[0].visibility[p] < 1.0f;
  return n;
}

TEST(Settings, TileSizeSetsWhereTheSeedPatternRepeats) {
  FrameResult a = render(softEdge({{"tile_size", 4}}));
  FrameResult b = render(softEdge({{"tile_size", 8}}));
  EXPECT_GT(differing(a.lights[0].visibility, b.lights[0].visibility), 20u) << "the penumbra's noise follows the seed tiles";
  test::expectNoValidationMessages();
}

TEST(Settings, RaysPerPixelIsTheSampleCountOfEveryPixel) {
  FrameResult f = render(softEdge({{"rays_per_pixel", 3}}));
  size_t counted = 0;
  for (size_t p = 0; p < f.coverage.size(); ++p) {
    if (f.lights[0].rays[p] == 0.0f) continue;
    ++counted;
    EXPECT_EQ(f.lights[0].rays[p], 3.0f);
    const float thirds = f.lights[0].visibility[p] * 3.0f;
    EXPECT_NEAR(thirds, std::round(thirds), 1e-4f) << "V is a mean of three rays";
  }
  EXPECT_GT(counted, 500u);
  EXPECT_GT(f.counters.raysTraced, 2 * render(softEdge({{"rays_per_pixel", 1}})).counters.raysTraced);
}

TEST(Settings, SeedFrameIndexMakesEachFramesNoiseItsOwn) {
  Scenario fixed = softEdge({{"seed_frame_index", false}});
  Scenario moving = softEdge({{"seed_frame_index", true}});
  EXPECT_EQ(differing(render(fixed, 0).lights[0].visibility, render(fixed, 1).lights[0].visibility), 0u)
      << "a still view without jitter: the same seeds give the same frame";
  EXPECT_GT(differing(render(moving, 0).lights[0].visibility, render(moving, 1).lights[0].visibility), 20u);
}

TEST(Settings, AdaptiveVisibilityThresholdDecidesWhereExtraRaysGo) {
  // The hitT criterion off (a spread of 1000 times the distance never happens), so V alone decides.
  FrameResult eager = render(softEdge({{"adaptive", {{"enabled", true}, {"visibility_threshold", 0}, {"hit_t_threshold", 1000}}}}));
  FrameResult never = render(softEdge({{"adaptive", {{"enabled", true}, {"visibility_threshold", 1}, {"hit_t_threshold", 1000}}}}));
  EXPECT_GT(extraRays(eager), 50u);
  EXPECT_EQ(extraRays(never), 0u) << "neighbours' V never differ by more than 1";
}

TEST(Settings, AdaptiveHitTThresholdDecidesWhereExtraRaysGo) {
  // The visibility criterion off, so hitT alone decides: any spread, or none.
  FrameResult eager = render(softEdge({{"adaptive", {{"enabled", true}, {"visibility_threshold", 1}, {"hit_t_threshold", 0}}}}));
  FrameResult never = render(softEdge({{"adaptive", {{"enabled", true}, {"visibility_threshold", 1}, {"hit_t_threshold", 1000}}}}));
  EXPECT_GT(extraRays(eager), 50u);
  EXPECT_EQ(extraRays(never), 0u);
}

TEST(Settings, DenoiserRadiusCapsHowFarTheKernelReaches) {
  FrameResult narrow = render(pillars({{"enabled", true}, {"radius", 1}}));
  FrameResult wide = render(pillars({{"enabled", true}, {"radius", 8}}));
  double fromRawNarrow = 0.0, fromRawWide = 0.0;
  for (size_t p = 0; p < narrow.coverage.size(); ++p) {
    fromRawNarrow += std::abs(narrow.lights[0].denoised[p] - narrow.lights[0].visibility[p]);
    fromRawWide += std::abs(wide.lights[0].denoised[p] - wide.lights[0].visibility[p]);
  }
  EXPECT_EQ(narrow.lights[0].visibility, wide.lights[0].visibility);
  EXPECT_LT(fromRawNarrow, fromRawWide) << "a one-pixel kernel stays closer to the raw rays";
  test::expectNoValidationMessages();
}

TEST(Settings, DenoiserEdgeStoppingChangesTheFilteredShadow) {
  FrameResult on = render(pillars({{"enabled", true}, {"radius", 8}, {"edge_stopping", true}}));
  FrameResult off = render(pillars({{"enabled", true}, {"radius", 8}, {"edge_stopping", false}}));
  EXPECT_GT(differing(on.lights[0].denoised, off.lights[0].denoised), 50u);
}

TEST(Settings, DenoiserDepthSigmaChangesTheFilteredShadow) {
  FrameResult tight = render(pillars({{"enabled", true}, {"radius", 8}, {"depth_sigma", 1e-6}}));
  FrameResult loose = render(pillars({{"enabled", true}, {"radius", 8}, {"depth_sigma", 1000}}));
  EXPECT_GT(differing(tight.lights[0].denoised, loose.lights[0].denoised), 50u);
}

TEST(Settings, DenoiserNormalSigmaChangesTheFilteredShadow) {
  FrameResult tight = render(pillars({{"enabled", true}, {"radius", 8}, {"normal_sigma", 1e-6}}));
  FrameResult loose = render(pillars({{"enabled", true}, {"radius", 8}, {"normal_sigma", 1000}}));
  EXPECT_GT(differing(tight.lights[0].denoised, loose.lights[0].denoised), 20u);
}

TEST(Settings, TranslucentLayerWeightIsTheLightEachPaneTakes) {
  auto panes = [](const Json& renderer) {
    return test::scenario("translucent_panes", Json{{"layers", 2}}, test::hardSunDown(),
                          Json{{"resolution", {32, 32}}, {"camera", {{"eye", {0, 12, 5}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}},
                               {"renderer", renderer}});
  };
  auto values = [](const FrameResult& f) {
    std::set<float> v;
    for (size_t p = 0; p < f.coverage.size(); ++p)
      if (f.coverage[p] > 0.0f) v.insert(std::round(f.lights[0].visibility[p] * 1000.0f) / 1000.0f);
    return v;
  };
  std::set<float> third = values(render(panes(Json::object())));
  std::set<float> half = values(render(panes({{"debug", {{"translucent_layer_weight", 0.5}}}})));
  EXPECT_TRUE(third.count(0.667f)) << "one pane takes a third by default";
  EXPECT_TRUE(half.count(0.5f)) << "one pane takes half";
  EXPECT_FALSE(half.count(0.667f));
}

TEST(Settings, LightSizeScaleWidensThePenumbraTheRendererSees) {
  auto sun = [](const Json& debug) {
    Json light = Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 8}}});
    return test::scenario("straight_edge_blocker", Json::object(), light,
                          Json{{"resolution", {32, 32}},
                               {"camera", {{"eye", {0.3, 2.5, 0.01}}, {"target", {0.3, 0, 0}}, {"fov_y_deg", 40}}},
                               {"renderer", {{"rays_per_pixel", 16}, {"debug", debug}}}});
  };
  size_t normal = partlyLit(render(sun(Json::object())));
  size_t doubled = partlyLit(render(sun({{"light_size_scale", 2}})));
  EXPECT_GT(doubled, normal + normal / 2) << normal << " partly lit pixels at the true size, " << doubled << " at twice it";
}

// A spot light straight down over the ground: debug.cone_scale moves the edge of what the renderer
// lights, as a cone test against the wrong angle would, both ways.
TEST(Settings, ConeScaleWidensOrNarrowsTheConeTheRendererSees) {
  auto spot = [](double coneScale) {
    Json light = Json::array({Json{{"type", "spot"}, {"position", {0, 4, 0}}, {"direction", {0, -1, 0}}, {"inner_cone_deg", 20},
                                   {"outer_cone_deg", 25}, {"range", 50}}});
    return test::scenario("ground_with_pillars", Json{{"pillars", 0}, {"ground_size", 20}}, light,
                          Json{{"resolution", {64, 64}},
                               {"camera", {{"eye", {0, 10, 0.01}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}},
                               {"renderer", {{"debug", {{"cone_scale", coneScale}}}}}});
  };
  const uint64_t normal = render(spot(1.0)).counters.lights.at(0).skippedOutsideCone;
  const uint64_t wide = render(spot(1.5)).counters.lights.at(0).skippedOutsideCone;
  const uint64_t narrow = render(spot(0.5)).counters.lights.at(0).skippedOutsideCone;
  ASSERT_GT(normal, 1000u);
  // Of 64 x 64 pixels over 11.5 m, the lit disc (radius 4 tan 25 deg = 1.87 m) covers about 340;
  // 1.5 times the angle (2.99 m) about 870, half of it (0.89 m) about 80.
  EXPECT_LT(wide + 300, normal) << normal << " pixels outside the true cone, " << wide << " outside the wide one";
  EXPECT_GT(narrow, normal + 150) << normal << " pixels outside the true cone, " << narrow << " outside the narrow one";
}

// A point light 4 m over the ground with a range of 6 m: debug.range_scale moves the circle the
// renderer lights (radius sqrt(6^2 - 4^2) = 4.5 m), as a range test against the wrong distance would.
TEST(Settings, RangeScaleLengthensOrShortensTheRangeTheRendererSees) {
  auto point = [](double rangeScale) {
    Json light = Json::array({Json{{"type", "point"}, {"position", {0, 4, 0}}, {"range", 6}}});
    return test::scenario("ground_with_pillars", Json{{"pillars", 0}, {"ground_size", 40}}, light,
                          Json{{"resolution", {64, 64}},
                               {"camera", {{"eye", {0, 12, 0.01}}, {"target", {0, 0, 0}}, {"fov_y_deg", 80}}},
                               {"renderer", {{"debug", {{"range_scale", rangeScale}}}}}});
  };
  const uint64_t normal = render(point(1.0)).counters.lights.at(0).skippedOutOfRange;
  const uint64_t longer = render(point(1.25)).counters.lights.at(0).skippedOutOfRange;
  const uint64_t shorter = render(point(0.75)).counters.lights.at(0).skippedOutOfRange;
  // 64 x 64 pixels over 20 m: the lit disc of radius 4.5 m covers about 650 of them, 6.4 m (range
  // 7.5 m) about 1320, 2.2 m (range 4.5 m) about 160.
  ASSERT_GT(normal, 2500u);
  EXPECT_LT(longer + 300, normal) << normal << " pixels beyond the true range, " << longer << " beyond the longer one";
  EXPECT_GT(shorter, normal + 250) << normal << " pixels beyond the true range, " << shorter << " beyond the shorter one";
}

// The cost-gate workload: each ray traced again retrace times on average, and nothing the frame
// writes changes.
TEST(Settings, RetraceTracesRaysAgainAndChangesNothing) {
  Scenario plain = softEdge({{"rays_per_pixel", 2}});
  Scenario all = softEdge({{"rays_per_pixel", 2}, {"debug", {{"retrace", 2.0}}}});
  Scenario quarter = softEdge({{"rays_per_pixel", 2}, {"debug", {{"retrace", 0.25}}}});
  FrameResult a = render(plain);
  FrameResult b = render(all);
  FrameResult q = render(quarter);
  ASSERT_GT(a.counters.raysTraced, 1000u);
  EXPECT_EQ(a.counters.lights[0].raysRetraced, 0u);
  EXPECT_EQ(b.counters.lights[0].raysRetraced, 2 * b.counters.raysTraced) << "every traced ray is traced twice more";
  EXPECT_EQ(a.counters.raysTraced, b.counters.raysTraced) << "the repeats are not counted as the algorithm's rays";
  double share = static_cast<double>(q.counters.lights[0].raysRetraced) / static_cast<double>(q.counters.raysTraced);
  EXPECT_NEAR(share, 0.25, 0.1) << "a quarter of the 8x8 blocks (16 in this image) trace once more";
  EXPECT_EQ(differing(a.lights[0].visibility, b.lights[0].visibility), 0u);
  EXPECT_EQ(differing(a.lights[0].hitT, b.lights[0].hitT), 0u);
  EXPECT_EQ(differing(a.lights[0].visibility, q.lights[0].visibility), 0u);
}

// What the run's supervisor is tested with (tests/isolation_e2e.sh): "crash" ends the process with
// SIGSEGV, "hang" waits in vkWaitForFences and never returns. Each in a child process of its own.
TEST(Settings, FaultCrashesOrHangsTheRenderer) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  Scenario crash = softEdge({{"debug", {{"fault", "crash"}}}});
#ifdef __SANITIZE_ADDRESS__
  // AddressSanitizer takes the SIGSEGV, reports it and aborts (ci/sanitize: abort_on_error=1).
  EXPECT_EXIT(render(crash), ::testing::KilledBySignal(SIGABRT), "SEGV");
#else
  EXPECT_EXIT(render(crash), ::testing::KilledBySignal(SIGSEGV), "");
#endif
  Scenario hang = softEdge({{"debug", {{"fault", "hang"}}}});
  auto stillWaiting = [&] {
    std::thread([&] {
      render(hang);
      std::_Exit(1);
    }).detach();
    std::this_thread::sleep_for(std::chrono::seconds(3));
    std::_Exit(7);
  };
  EXPECT_EXIT(stillWaiting(), ::testing::ExitedWithCode(7), "") << "the frame returned (or threw) instead of hanging";
  EXPECT_GT(render(softEdge({{"debug", {{"fault", "none"}}}})).counters.raysTraced, 0u);
}

// What the tests' validation check (tests/validated.sh) is tested with: a frame that breaks a
// valid-usage rule is counted by the layer and still renders. A renderer of its own, so that the
// shared one stays clean.
TEST(Settings, FaultInvalidVulkanUseIsReportedByTheValidationLayer) {
  Renderer own(RendererOptions{"", true});
  Scenario s = softEdge({{"debug", {{"fault", "invalid_vulkan_use"}}}});
  FrameResult f = own.renderFrame(s, buildScene(s), 0);
  EXPECT_GT(f.counters.raysTraced, 0u);
  ValidationCounts v = own.validation();
  ASSERT_TRUE(v.enabled) << "VK_LAYER_KHRONOS_validation is part of the test set-up (vulkan-validationlayers)";
  EXPECT_GE(v.errors, 1u);
  ASSERT_FALSE(v.messages.empty());
  EXPECT_NE(v.messages[0].find("usage"), std::string::npos) << v.messages[0];
  EXPECT_EQ(test::renderer().validation().errors, 0u);
}

}  // namespace
}  // namespace sb
