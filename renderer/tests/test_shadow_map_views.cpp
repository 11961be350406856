// The shadow maps' cameras (passes/shadow_maps/shadow_map_views.h), on the host: the split scheme's
// closed forms, the cascade sphere, stabilisation (a world point keeps its place within a texel however
// the camera moves and turns; without it, it does not), and which layout each light type gets.
#include "passes/shadow_maps/shadow_map_views.h"
#include "test_scenes.h"

#include <cmath>

namespace sb {
namespace {

using passes::ShadowMapFrame;
using test::Json;

TEST(ShadowMapViews, SplitsAreUniformLogarithmicOrTheirBlend) {
  std::vector<float> uniform = passes::cascadeSplits(1.0f, 100.0f, 4, 0.0f);
  std::vector<float> logarithmic = passes::cascadeSplits(1.0f, 100.0f, 4, 1.0f);
  std::vector<float> half = passes::cascadeSplits(1.0f, 100.0f, 4, 0.5f);
  ASSERT_EQ(uniform.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(uniform[i], 1.0 + 99.0 * (i + 1) / 4.0, 1e-4);
    EXPECT_NEAR(logarithmic[i], std::pow(100.0, (i + 1) / 4.0), 1e-3);
    EXPECT_NEAR(half[i], 0.5 * (uniform[i] + logarithmic[i]), 1e-3);
  }
  EXPECT_EQ(uniform.back(), 100.0f);
  EXPECT_EQ(logarithmic.back(), 100.0f);
}

TEST(ShadowMapViews, SliceSphereHoldsTheSliceAndTouchesIt) {
  for (auto [a, b] : {std::pair{0.1, 3.0}, std::pair{3.0, 10.0}, std::pair{10.0, 11.0}}) {
    const double tx = 0.9, ty = 0.5;
    passes::SliceSphere s = passes::sliceSphere(a, b, tx, ty);
    double farthest = 0.0;
    for (double d : {a, b}) {
      double corner = std::sqrt(d * tx * d * tx + d * ty * d * ty + (d - s.centreDepth) * (d - s.centreDepth));
      farthest = std::max(farthest, corner);
      EXPECT_LE(corner, s.radius * (1.0 + 1e-12)) << a << ".." << b;
    }
    EXPECT_NEAR(farthest, s.radius, 1e-9 * s.radius);
  }
}

Scenario sunScenario(bool stabilize) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.3, -1, 0.2}}, {"angular_diameter_deg", 1}}});
  return test::scenario("ground_with_pillars", Json::object(), sun,
                        Json{{"resolution", {160, 90}},
                             {"renderer", {{"shadow_maps", {{"enabled", true}, {"stabilize", stabilize}, {"max_distance", 40}}}}}});
}

// Frame 0's views with the camera moved to `eye` and pointed at `target`.
ShadowMapFrame viewsFrom(Scenario s, glm::vec3 eye, glm::vec3 target) {
  s.camera.keys.at(0).pose.eye = eye;
  s.camera.keys.at(0).pose.target = target;
  std::vector<Light> lights = {s.lights[0].base};
  Scene scene = buildScene(s);
  return passes::shadowMapViews(s, 0, lights, scene.at(0.0).bounds());
}

// Texel coordinates of a world point in view `v`, as the lookup computes them.
glm::dvec2 texelOf(const shared::ShadowMapView& v, glm::dvec3 world, glm::dvec3 eye, uint32_t res) {
  glm::dvec4 clip = glm::dmat4(v.clipFromEyeRelative) * glm::dvec4(world - eye, 1.0);
  return (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * static_cast<double>(res);
}

TEST(ShadowMapViews, StabilisedCascadesMoveByWholeTexelsAndKeepTheirSize) {
  const glm::dvec3 point(1.3, 0.0, -0.7);  // on the ground, inside every cascade's reach below
  for (bool stabilize : {true, false}) {
    Scenario s = sunScenario(stabilize);
    const uint32_t res = s.renderer.shadowMaps.resolution;
    const glm::vec3 eye0(0, 10, 14);
    ShadowMapFrame base = viewsFrom(s, eye0, glm::vec3(0));
    const glm::dvec2 f0 = glm::fract(texelOf(base.views[2], point, glm::dvec3(eye0), res));
    double worstFraction = 0.0, worstSize = 0.0;
    for (int k = 1; k <= 6; ++k) {
      // Turn and move the camera a little, as a walking player does.
      const glm::vec3 eye = eye0 + glm::vec3(0.037f * k, 0.011f * k, -0.053f * k);
      const glm::vec3 target(0.21f * k, 0.0f, -0.13f * k);
      ShadowMapFrame moved = viewsFrom(s, eye, target);
      const glm::dvec2 f = glm::fract(texelOf(moved.views[2], point, glm::dvec3(eye), res));
      glm::dvec2 d = glm::abs(f - f0);
      d = glm::min(d, 1.0 - d);  // 0.999 and 0.001 are the same place within a texel
      worstFraction = std::max({worstFraction, d.x, d.y});
      worstSize = std::max(worstSize, std::abs(moved.views[2].texelWorld / base.views[2].texelWorld - 1.0));
    }
    if (stabilize) {
      // Single-precision matrices place the point to about 1e-3 of a texel.
      EXPECT_LT(worstFraction, 2e-3);
      EXPECT_EQ(worstSize, 0.0);
    } else {
      EXPECT_GT(worstFraction, 0.05) << "a tight fit should slide the map by fractions of a texel";
      EXPECT_GT(worstSize, 1e-3) << "a tight fit should resize the map as the camera turns";
    }
  }
}

TEST(ShadowMapViews, EachLightTypeGetsItsLayout) {
  Scenario s = sunScenario(true);
  s.renderer.shadowMaps.cascades = 2;
  Light sun = s.lights[0].base;
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 5, 0};
  spot.outerConeDeg = 40.0f;
  spot.radius = 0.2f;
  spot.range = 20.0f;
  Light wideSpot = spot;
  wideSpot.outerConeDeg = 80.0f;
  Light point = spot;
  point.type = LightType::Point;
  Light rect = spot;
  rect.type = LightType::Rect;
  rect.coneDeg = 60.0f;
  rect.size = {2.0f, 1.0f};
  Scene scene = buildScene(s);
  ShadowMapFrame f = passes::shadowMapViews(s, 0, {sun, spot, wideSpot, point, rect}, scene.at(0.0).bounds());
  ASSERT_EQ(f.lights.size(), 5u);
  const uint32_t kinds[] = {shared::kShadowMapCascades, shared::kShadowMapPerspective, shared::kShadowMapCube, shared::kShadowMapCube,
                            shared::kShadowMapPerspective};
  const uint32_t counts[] = {2, 1, 6, 6, 1};
  uint32_t first = 0;
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(f.lights[i].kind, kinds[i]) << i;
    EXPECT_EQ(f.lights[i].viewCount, counts[i]) << i;
    EXPECT_EQ(f.lights[i].firstView, first) << i;
    first += counts[i];
  }
  EXPECT_EQ(f.views.size(), first);
  EXPECT_FLOAT_EQ(f.lights[1].lightSize, 0.2f);
  EXPECT_FLOAT_EQ(f.lights[4].lightSize, 0.5f * std::sqrt(5.0f));  // the rectangle's half diagonal
  EXPECT_NEAR(f.lights[0].lightSize, std::tan(glm::radians(0.5)), 1e-7);
  EXPECT_FLOAT_EQ(f.lights[0].cascadeFar[1], 40.0f);  // max_distance ends the last cascade
  EXPECT_FLOAT_EQ(f.lights[0].maxDistance, 40.0f);
  // A texel of the orthographic views is their width over the resolution.
  s.renderer.shadowMaps.resolution = 512;
  ShadowMapFrame half = passes::shadowMapViews(s, 0, {sun}, scene.at(0.0).bounds());
  EXPECT_FLOAT_EQ(half.views[0].texelWorld, 2.0f * f.views[0].texelWorld);
}

// More cascades split the same distance finer: the nearest gets a shorter slice and smaller texels.
TEST(ShadowMapViews, MoreCascadesGiveTheNearestFinerTexels) {
  Scenario s = sunScenario(true);
  Scene scene = buildScene(s);
  auto nearest = [&](uint32_t cascades) {
    s.renderer.shadowMaps.cascades = cascades;
    ShadowMapFrame f = passes::shadowMapViews(s, 0, {s.lights[0].base}, scene.at(0.0).bounds());
    EXPECT_EQ(f.views.size(), cascades);
    return f.views[0].texelWorld;
  };
  EXPECT_LT(nearest(4), 0.25f * nearest(1));
  EXPECT_LT(nearest(2), nearest(1));
}

// max_distance 0 fits the cascades to the geometry: they end beyond its farthest corner, not at the far plane.
TEST(ShadowMapViews, DefaultDistanceFitsTheGeometry) {
  Scenario s = sunScenario(true);
  s.renderer.shadowMaps.maxDistance = 0.0f;
  Scene scene = buildScene(s);
  Bounds b = scene.at(0.0).bounds();
  ShadowMapFrame f = passes::shadowMapViews(s, 0, {s.lights[0].base}, b);
  const CameraPose pose = s.camera.at(0.0);
  const glm::vec3 eye = pose.eye, forward = glm::normalize(pose.target - eye);
  float farthest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    farthest = std::max(farthest, glm::dot(b.corner(i) - eye, forward));
  }
  EXPECT_GE(f.lights[0].maxDistance, farthest);
  EXPECT_LE(f.lights[0].maxDistance, 1.125f * farthest + 1e-3f);
  EXPECT_LT(f.lights[0].maxDistance, s.camera.farZ);
}

}  // namespace
}  // namespace sb
