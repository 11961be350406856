// The reference's own classification of the pixels a light casts no ray at (culling.h), on points
// whose answer geometry gives at once, and against the shaders' shared::skipReason on random points
// away from every boundary: two implementations that share no code, so a bug in either shows here.
#include "culling.h"

#include "shadowbench/scene/shadow_light.h"

#include <gtest/gtest.h>

#include <random>

namespace sb::reference {
namespace {

Light spot() {
  Light l;
  l.type = LightType::Spot;
  l.position = {0, 4, 0};
  l.direction = {0, -1, 0};
  l.innerConeDeg = 20;
  l.outerConeDeg = 30;
  l.radius = 0.1f;
  l.range = 6;
  return l;
}

const glm::dvec3 kUp(0, 1, 0);

TEST(CullReasons, EachReasonWhereGeometryPutsIt) {
  const Light s = spot();
  EXPECT_EQ(cullReason(s, {0, 0, 0}, kUp), CullReason::Reached);                 // on the axis
  EXPECT_EQ(cullReason(s, {0, 0, 0}, -kUp), CullReason::FacesAway);              // the ground's underside
  EXPECT_EQ(cullReason(s, {3, 0, 0}, kUp), CullReason::OutsideCone);             // atan(3/4) = 37 deg > 30
  EXPECT_EQ(cullReason(s, {2, 0, 0}, kUp), CullReason::Reached);                 // atan(2/4) = 27 deg
  EXPECT_EQ(cullReason(s, {5, 0, 0}, kUp), CullReason::OutOfRange);              // 6.4 m: range before cone
  Light point = s;
  point.type = LightType::Point;
  EXPECT_EQ(cullReason(point, {4, 0, 0}, kUp), CullReason::Reached);             // no cone
  EXPECT_EQ(cullReason(point, {0, 4, 6.5}, {0, 0, 1}), CullReason::FacesAway);   // faces away before range
  Light rect = s;
  rect.type = LightType::Rect;
  rect.coneDeg = 60;
  rect.size = {1, 1};
  EXPECT_EQ(cullReason(rect, {3, 0, 0}, kUp), CullReason::Reached);              // 37 deg < 60
  EXPECT_EQ(cullReason(rect, {0, 5, 0}, {0, -1, 0}), CullReason::OutsideCone);   // behind the rectangle
  Light sun;
  sun.direction = glm::normalize(glm::vec3(1, -1, 0));
  EXPECT_EQ(cullReason(sun, {0, 0, 0}, kUp), CullReason::Reached);
  EXPECT_EQ(cullReason(sun, {0, 0, 0}, {1, 0, 0}), CullReason::FacesAway);       // a wall facing the way the light goes
}

TEST(CullReasons, AgreeWithTheShadersAwayFromEveryBoundary) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-8.0f, 8.0f);
  Light lights[3] = {spot(), spot(), spot()};
  lights[1].type = LightType::Point;
  lights[2].type = LightType::Rect;
  lights[2].coneDeg = 50;
  lights[2].size = {1, 0.5f};
  lights[2].up = {0, 0, 1};
  size_t compared = 0, byReason[4] = {};
  for (const Light& light : lights) {
    const shared::ShadowLight sl = toShadowLight(light);
    for (int i = 0; i < 4000; ++i) {
      const glm::vec3 p(u(rng), u(rng) * 0.5f, u(rng));
      const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
      const glm::dvec3 d = glm::dvec3(light.position) - glm::dvec3(p);
      const double dist = glm::length(d);
      const double angle = glm::degrees(std::acos(glm::dot(-d / dist, glm::dvec3(light.direction))));
      const double cone = light.type == LightType::Spot ? light.outerConeDeg : light.coneDeg;
      // Far from each test's boundary, where float and double cannot disagree.
      if (std::abs(glm::dot(glm::dvec3(n), d)) < 1e-3 || std::abs(dist - light.range) < 1e-3 ||
          (light.type != LightType::Point && std::abs(angle - cone) < 1e-2))
        continue;
      const CullReason mine = cullReason(light, p, n);
      EXPECT_EQ(static_cast<uint32_t>(mine), shared::skipReason(sl, p, n)) << toString(light.type) << " at " << p.x << " " << p.y << " " << p.z;
      ++byReason[static_cast<size_t>(mine)];
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000u);
  for (size_t r = 0; r < 4; ++r) EXPECT_GT(byReason[r], 200u) << "reason " << r << " barely sampled";
}

}  // namespace
}  // namespace sb::reference
