// The shadow-map pass (passes/shadow_maps, shaders/shadow_map.comp) on lavapipe: a soft sun's penumbra
// against the closed form of a disc behind a straight edge, each light type against the hard ray-traced
// shadow, no acne at 1e4 m, and each setting doing what it says (bias, resolution, cascades, splits,
// distance). Off by default; timed as shadow_maps.
// Lavapipe figures: a software raster against a software BVH, about neither technique's cost on a GPU.
#include "test_scenes.h"

#include <cmath>

namespace sb {
namespace {

using test::Json;

Json sun(double angularDiameterDeg, Json direction = Json::array({0.0, -1.0, 0.0})) {
  return Json::array({Json{{"type", "directional"}, {"direction", direction}, {"angular_diameter_deg", angularDiameterDeg}}});
}

// Looking straight down at the edge of a blocker 1 m above the ground (x < 0 covered), 128 px over about
// 1.6 m: a penumbra of a few degrees spans tens of pixels.
Scenario edgeScenario(double angularDiameterDeg, const Json& shadowMaps = Json::object()) {
  Json sm = {{"enabled", true}};
  sm.merge_patch(shadowMaps);
  return test::scenario("straight_edge_blocker", Json::object(), sun(angularDiameterDeg),
                        Json{{"resolution", {128, 128}},
                             {"camera", {{"eye", {0.0, 3.0, 0.01}}, {"target", {0, 0, 0}}, {"fov_y_deg", 30}}},
                             {"renderer", {{"shadow_maps", sm}}}});
}

// The share of a disc of the sky of angular radius alpha that a half-plane blocker at height h with its
// edge above x = 0 leaves visible at ground point x (x < 0 under the blocker): the circular segment
// beyond the edge's line, u = tan(beta) / tan(alpha) with tan(beta) = x / h, small-angle.
double closedFormEdge(double x, double h, double alpha) {
  double u = std::clamp(x / (h * std::tan(alpha)), -1.0, 1.0);
  return 0.5 + (u * std::sqrt(1.0 - u * u) + std::asin(u)) / M_PI;
}

// Each pixel whose surface is the ground (y = 0), with its x. The camera looking down sees the
// blocker's lit top where x < 0 and the ground only where x > 0: the lit half of the penumbra.
template <class F>
void forGround(const FrameResult& f, F&& each) {
  for (size_t p = 0; p < f.coverage.size(); ++p)
    if (f.coverage[p] > 0.0f && std::abs(f.position[p].y) < 1e-3f) each(p, f.position[p].x);
}

// Pixels whose shadow-mapped V is strictly between 0 and 1: the drawn penumbra.
size_t softPixels(const FrameResult& f, float lo = 0.02f, float hi = 0.98f) {
  size_t n = 0;
  for (size_t p = 0; p < f.coverage.size(); ++p) {
    float v = f.lights[0].shadowmap[p];
    if (f.coverage[p] > 0.0f && v > lo && v < hi) ++n;
  }
  return n;
}

TEST(ShadowMaps, OffByDefault) {
  Scenario s = edgeScenario(4.0);
  s.renderer.shadowMaps.enabled = false;
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  EXPECT_TRUE(f.lights[0].shadowmap.empty());
  EXPECT_EQ(f.passMs.count("shadow_maps"), 0u);
}

TEST(ShadowMaps, SoftSunPenumbraFollowsTheClosedForm) {
  const double diameter = 8.0, alpha = glm::radians(diameter / 2.0), h = 1.0;
  Scenario s = edgeScenario(diameter);
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  ASSERT_EQ(f.lights[0].shadowmap.size(), f.coverage.size());
  EXPECT_GT(f.passMs.count("shadow_maps"), 0u);
  const double halfWidth = h * std::tan(alpha);
  double sum = 0.0, worstOutside = 0.0;
  size_t band = 0;
  forGround(f, [&](size_t p, float x) {
    const double truth = closedFormEdge(x, h, alpha);
    const double err = f.lights[0].shadowmap[p] - truth;
    if (std::abs(x) < 1.5 * halfWidth) {
      sum += err * err;
      ++band;
    } else if (std::abs(x) > 2.5 * halfWidth) {
      worstOutside = std::max(worstOutside, std::abs(err));
    }
  });
  ASSERT_GT(band, 200u) << "the penumbra should span many pixels";
  const double rmse = std::sqrt(sum / static_cast<double>(band));
  RecordProperty("penumbra_rmse", std::to_string(rmse));
  EXPECT_LT(rmse, 0.08) << "PCSS should approximate a straight edge's penumbra closely";
  EXPECT_LT(worstOutside, 0.02) << "far from the edge the map should be 0 or 1";
  test::expectNoValidationMessages();
}

TEST(ShadowMaps, PenumbraWidensWithTheLightsAngularDiameter) {
  Scenario narrow = edgeScenario(1.0), wide = edgeScenario(8.0);
  FrameResult a = test::renderer().renderFrame(narrow, buildScene(narrow), 0);
  FrameResult b = test::renderer().renderFrame(wide, buildScene(wide), 0);
  // Closed form: the width grows 8-fold; the map's drawn width at least 3-fold.
  EXPECT_GT(softPixels(b), 3 * softPixels(a)) << softPixels(a) << " vs " << softPixels(b);
}

// Hard lights of every type over pillars: the map's lit and shadowed pixels are the ray-traced ones,
// but for a thin band at each shadow's edge (one texel's filter).
TEST(ShadowMaps, EachLightTypeAgreesWithTheHardRayTracedShadow) {
  const Json lights[] = {
      sun(0.0, Json::array({0.3, -1.0, 0.2})),
      Json::array({Json{{"type", "spot"}, {"position", {0, 8, 0}}, {"direction", {0, -1, 0}}, {"outer_cone_deg", 50}, {"radius", 0}, {"range", 14}}}),
      Json::array({Json{{"type", "point"}, {"position", {0, 4, 0}}, {"radius", 0}, {"range", 14}}}),
      Json::array({Json{{"type", "rect"}, {"position", {0, 6, 0}}, {"direction", {0, -1, 0}}, {"up", {0, 0, 1}}, {"size", {0.01, 0.01}},
                        {"cone_deg", 70}, {"range", 14}}}),
  };
  for (const Json& light : lights) {
    Scenario s = test::scenario("ground_with_pillars", Json::object(), light,
                                Json{{"resolution", {128, 96}},
                                     {"camera", {{"eye", {0, 10, 14}}, {"target", {0, 0, 0}}, {"fov_y_deg", 55}}},
                                     {"renderer", {{"rays_per_pixel", 1}, {"shadow_maps", {{"enabled", true}}}}}});
    FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
    size_t covered = 0, agree = 0, shadowed = 0;
    for (size_t p = 0; p < f.coverage.size(); ++p) {
      if (f.coverage[p] == 0.0f) continue;
      ++covered;
      if (f.lights[0].visibility[p] < 0.5f) ++shadowed;
      if (std::abs(f.lights[0].shadowmap[p] - f.lights[0].visibility[p]) < 0.5f) ++agree;
    }
    const std::string type = light[0]["type"];
    EXPECT_GT(shadowed, covered / 20) << type << ": the scene should have shadows to compare";
    EXPECT_GT(static_cast<double>(agree) / covered, 0.97) << type;
  }
  test::expectNoValidationMessages();
}

Scenario farScenario(const Json& shadowMaps = Json::object()) {
  Json sm = {{"enabled", true}};
  sm.merge_patch(shadowMaps);
  return test::scenario("far_from_origin", Json::object(), sun(0.5, Json::array({-0.5, -1.0, -0.3})),
                        Json{{"resolution", {160, 90}},
                             {"camera", {{"eye", {10004, 3, 10006}}, {"target", {10000, 0.5, 10000}}, {"fov_y_deg", 50}}},
                             {"renderer", {{"shadow_maps", sm}}}});
}

// Lit pixels (ray traced V 1) that the map shadows at all: acne, where a surface shadows itself.
double acneShare(const FrameResult& f) {
  size_t lit = 0, acne = 0;
  for (size_t p = 0; p < f.coverage.size(); ++p) {
    if (f.coverage[p] == 0.0f || f.lights[0].visibility[p] < 1.0f) continue;
    ++lit;
    if (f.lights[0].shadowmap[p] < 0.98f) ++acne;
  }
  return static_cast<double>(acne) / static_cast<double>(std::max<size_t>(lit, 1));
}

// self-shadowing-far's view: cubes on a ground 1e4 m from the origin. The camera-relative matrices
// keep the maps' depth precise there, and the default biases keep lit faces lit; with no bias at all
// the same faces shadow themselves.
TEST(ShadowMaps, DefaultBiasesShowNoAcneFarFromTheOriginAndNoBiasDoes) {
  Scenario healthy = farScenario();
  FrameResult f = test::renderer().renderFrame(healthy, buildScene(healthy), 0);
  const double healthyAcne = acneShare(f);
  Scenario unbiased = farScenario(Json{{"depth_bias", 0}, {"slope_bias", 0}});
  FrameResult g = test::renderer().renderFrame(unbiased, buildScene(unbiased), 0);
  const double unbiasedAcne = acneShare(g);
  Scenario slopeOnly = farScenario(Json{{"depth_bias", 0}});
  FrameResult h = test::renderer().renderFrame(slopeOnly, buildScene(slopeOnly), 0);
  RecordProperty("acne_default", std::to_string(healthyAcne));
  RecordProperty("acne_unbiased", std::to_string(unbiasedAcne));
  EXPECT_LT(healthyAcne, 0.01);
  EXPECT_GT(unbiasedAcne, 0.05);
  EXPECT_LT(acneShare(h), unbiasedAcne) << "the slope bias alone should take some acne away";
}

// A translucent pane casts no shadow-mapped shadow (a depth map holds no layers), where the rays count it.
TEST(ShadowMaps, TranslucentCastersCastNoShadow) {
  Scenario s = test::scenario("translucent_panes", Json{{"layers", 1}}, sun(0.0),
                              Json{{"resolution", {96, 64}}, {"renderer", {{"shadow_maps", {{"enabled", true}}}}}});
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  size_t underPane = 0, litInMap = 0;
  for (size_t p = 0; p < f.coverage.size(); ++p) {
    float v = f.lights[0].visibility[p];
    if (f.coverage[p] == 0.0f || v < 0.5f || v > 0.8f) continue;  // 2/3: one pane's layer
    ++underPane;
    if (f.lights[0].shadowmap[p] > 0.99f) ++litInMap;
  }
  ASSERT_GT(underPane, 100u);
  EXPECT_EQ(litInMap, underPane);
}

// Pillars' shadows seen from the nightly's lights-* camera: a max_distance short of them leaves every
// pixel beyond it that faces the sun lit in the map; one that covers them draws the shadows the rays do.
TEST(ShadowMaps, NothingIsShadowedBeyondTheMaxDistance) {
  const glm::vec3 toSun = -glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  auto shadowedBeyond = [&](double maxDistance, size_t& byRays) {
    Scenario s = test::scenario("ground_with_pillars", Json::object(), sun(0.0, Json::array({0.3, -1.0, 0.2})),
                                Json{{"resolution", {128, 96}},
                                     {"camera", {{"eye", {0, 10, 14}}, {"target", {0, 0, 0}}, {"fov_y_deg", 55}}},
                                     {"renderer", {{"shadow_maps", {{"enabled", true}, {"max_distance", maxDistance}}}}}});
    FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
    const glm::vec3 eye(0, 10, 14), forward = glm::normalize(-eye);
    size_t inMap = 0;
    byRays = 0;
    for (size_t p = 0; p < f.coverage.size(); ++p) {
      // Beyond 5 m and facing the sun (a face turned away is unlit by definition, in both buffers).
      if (f.coverage[p] == 0.0f || glm::dot(f.position[p] - eye, forward) <= 5.0f || glm::dot(f.normal[p], toSun) <= 0.0f) continue;
      if (f.lights[0].visibility[p] < 0.5f) ++byRays;
      if (f.lights[0].shadowmap[p] < 0.5f) ++inMap;
    }
    return inMap;
  };
  size_t byRays = 0;
  EXPECT_EQ(shadowedBeyond(5.0, byRays), 0u);
  ASSERT_GT(byRays, 50u) << "the pillars should shadow the ground beyond 5 m";
  EXPECT_GT(shadowedBeyond(40.0, byRays), byRays * 9 / 10) << "with the distance covering them the shadows are drawn";
}

// RMSE against the closed form next to the edge of a 2-degree sun's shadow, where the texel shows.
double edgeError(const Json& shadowMaps) {
  const double alpha = glm::radians(1.0), h = 1.0, reach = 3.0 * h * std::tan(alpha);
  Scenario s = edgeScenario(2.0, shadowMaps);
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  double sum = 0.0;
  size_t n = 0;
  forGround(f, [&](size_t p, float x) {
    if (x > reach) return;
    const double err = f.lights[0].shadowmap[p] - closedFormEdge(x, h, alpha);
    sum += err * err;
    ++n;
  });
  return std::sqrt(sum / static_cast<double>(std::max<size_t>(n, 1)));
}

// The resolution and the split scheme each set the texel an edge falls in, and with it how far the
// drawn penumbra is from the true one (the cascade count's texels: test_shadow_map_views.cpp).
TEST(ShadowMaps, ResolutionAndSplitsSetTheEdgesTexel) {
  const double fine = edgeError(Json::object()), coarse = edgeError(Json{{"resolution", 128}});
  RecordProperty("edge_rmse_1024", std::to_string(fine));
  RecordProperty("edge_rmse_128", std::to_string(coarse));
  EXPECT_GT(coarse, 2.0 * fine) << fine << " vs " << coarse;
  const double uniform = edgeError(Json{{"split_lambda", 0}}), logarithmic = edgeError(Json{{"split_lambda", 1}});
  EXPECT_GT(std::abs(uniform - logarithmic), 0.1 * std::min(uniform, logarithmic)) << uniform << " vs " << logarithmic;
}

}  // namespace
}  // namespace sb
