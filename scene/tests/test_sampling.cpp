// The shared sampling code (shaders/shared/sampling.h) against closed forms: the distributions both
// renderers use must be what docs/definitions.md, "Visibility, defined" says.
#include "shadowbench/scene/shadow_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace sb {
namespace {

using namespace shared;

Light directional(float diameterDeg) {
  Light l;
  l.type = LightType::Directional;
  l.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  l.angularDiameterDeg = diameterDeg;
  return l;
}

TEST(Sampling, PcgHashKnownValuesAndSpread) {
  // Values of the reference implementation in the JCGT paper's listing.
  EXPECT_EQ(pcgHash(0u), 129708002u);
  EXPECT_EQ(pcgHash(1u), 2831084092u);
  std::set<uint32_t> seen;
  for (uint32_t i = 0; i < 10000; ++i) seen.insert(pcgHash(i));
  EXPECT_EQ(seen.size(), 10000u);
}

TEST(Sampling, PixelSeedRepeatsEveryTileAndIgnoresFrameUnlessAsked) {
  uint32_t a = pixelSeed({3, 5}, 8, 0, 0, 1);
  EXPECT_EQ(a, pixelSeed({3 + 8, 5 + 16}, 8, 0, 0, 1));
  EXPECT_NE(a, pixelSeed({4, 5}, 8, 0, 0, 1));
  EXPECT_EQ(a, pixelSeed({3, 5}, 8, 7, 0, 1));   // frame index left out
  EXPECT_NE(a, pixelSeed({3, 5}, 8, 7, 1, 1));   // and used when asked
  EXPECT_NE(a, pixelSeed({3, 5}, 8, 0, 0, 2));   // another seed base
  std::set<uint32_t> tile;
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) tile.insert(pixelSeed({x, y}, 8, 0, 0, 0));
  EXPECT_EQ(tile.size(), 64u);
}

TEST(Sampling, UnitFloatStaysBelowOne) {
  EXPECT_EQ(unitFloat(0u), 0.0f);
  EXPECT_LT(unitFloat(0xFFFFFFFFu), 1.0f);
}

TEST(Sampling, BasisIsOrthonormalForAnyAxis) {
  for (glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::normalize(glm::vec3(1, 2, -3)), glm::vec3(1, 0, 0)}) {
    glm::mat3 b = basisAround(n);
    EXPECT_NEAR(glm::dot(b[0], b[1]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b[0], n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b[0]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b[1]), 1.0f, 1e-6f);
    EXPECT_EQ(b[2], n);
  }
}

// Uniform in solid angle: 1 - cos(theta) is uniform on [0, 1 - cos(max)], so its mean is half that.
TEST(Sampling, ConeIsUniformInSolidAngleAndStaysInside) {
  glm::vec3 axis = glm::normalize(glm::vec3(-0.2f, 1.0f, 0.4f));
  for (double halfDeg : {0.265, 5.0, 30.0}) {
    double omcMax = 1.0 - std::cos(glm::radians(halfDeg));
    double sum = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      glm::vec3 d = sampleCone(axis, static_cast<float>(omcMax), randomSquare(12345u, static_cast<uint32_t>(i)));
      // 1 - cos from the sine, in double: 1 - dot() in float loses a tiny cone's angle.
      glm::dvec3 dd(d), da(axis);
      double sin2 = glm::dot(glm::cross(dd, da), glm::cross(dd, da)) / (glm::dot(dd, dd) * glm::dot(da, da));
      double omc = sin2 / (1.0 + std::sqrt(1.0 - sin2));
      EXPECT_LE(omc, omcMax * 1.001 + 1e-7);
      EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
      sum += omc;
    }
    double mean = sum / n;
    // Standard error of a uniform mean: max / sqrt(12 n); allow 5 of them.
    EXPECT_NEAR(mean, omcMax / 2.0, 5.0 * omcMax / std::sqrt(12.0 * n)) << halfDeg;
  }
}

TEST(Sampling, DirectionalRaysAreUnboundedAroundTheSun) {
  ShadowLight L = toShadowLight(directional(2.0f));
  EXPECT_NEAR(L.oneMinusCosHalfAngle, 1.0 - std::cos(glm::radians(1.0)), 1e-9);
  glm::vec3 n(0, 1, 0);
  for (uint32_t i = 0; i < 100; ++i) {
    ShadowRay r = sampleLight(L, glm::vec3(0), n, randomSquare(7u, i));
    EXPECT_EQ(r.tMax, kRayInfinity);
    EXPECT_GE(glm::dot(r.direction, -L.direction), std::cos(glm::radians(1.0f)) - 1e-6f);
  }
}

TEST(Sampling, SphereRaysEndOnTheSphere) {
  Light l;
  l.type = LightType::Point;
  l.position = {1, 5, -2};
  l.radius = 0.5f;
  l.range = 100;
  ShadowLight L = toShadowLight(l);
  glm::vec3 p(0.0f), n(0, 1, 0);
  float cosMax = std::sqrt(1.0f - 0.25f / glm::dot(l.position, l.position));
  for (uint32_t i = 0; i < 1000; ++i) {
    ShadowRay r = sampleLight(L, p, n, randomSquare(99u, i));
    ASSERT_GT(r.tMax, 0.0f);
    glm::vec3 end = p + r.tMax * r.direction;
    EXPECT_NEAR(glm::length(end - l.position), l.radius, 1e-4f);
    EXPECT_GE(glm::dot(r.direction, glm::normalize(l.position)), cosMax - 1e-5f);
  }
}

TEST(Sampling, HardPointLightEndsAtItsCentre) {
  Light l;
  l.type = LightType::Point;
  l.position = {0, 4, 3};
  l.range = 100;
  ShadowRay r = sampleLight(toShadowLight(l), glm::vec3(0), glm::vec3(0, 1, 0), glm::vec2(0.3f, 0.7f));
  EXPECT_NEAR(r.tMax, 5.0f, 1e-5f);
  EXPECT_NEAR(r.direction.z, 0.6f, 1e-6f);
}

TEST(Sampling, RectPointsCoverTheRectangleUniformly) {
  Light l;
  l.type = LightType::Rect;
  l.position = {0, 3, 0};
  l.direction = {0, -1, 0};
  l.up = {0, 0, 1};
  l.size = {2.0f, 1.0f};
  l.range = 50;
  l.coneDeg = 90;
  ShadowLight L = toShadowLight(l);
  glm::vec3 p(0.0f), n(0, 1, 0);
  glm::dvec2 mean(0.0);
  const int count = 4000;
  for (uint32_t i = 0; i < count; ++i) {
    ShadowRay r = sampleLight(L, p, n, randomSquare(5u, i));
    glm::vec3 q = p + r.tMax * r.direction;
    EXPECT_NEAR(q.y, 3.0f, 1e-4f);
    EXPECT_LE(std::abs(glm::dot(q - l.position, L.right)), 1.0f + 1e-4f);
    EXPECT_LE(std::abs(q.z), 0.5f + 1e-4f);
    mean += glm::dvec2(glm::dot(q - l.position, L.right), q.z);
  }
  mean /= count;
  EXPECT_NEAR(mean.x, 0.0, 5.0 * 2.0 / std::sqrt(12.0 * count));
  EXPECT_NEAR(mean.y, 0.0, 5.0 * 1.0 / std::sqrt(12.0 * count));
}

TEST(Sampling, LightReachRulesMatchTheDefinition) {
  glm::vec3 up(0, 1, 0);
  ShadowLight sun = toShadowLight(directional(1.0f));
  EXPECT_EQ(lightReaches(sun, glm::vec3(0), up), 1u);
  EXPECT_EQ(lightReaches(sun, glm::vec3(0), -up), 0u);
  EXPECT_EQ(skipReason(sun, glm::vec3(0), -up), 1u);

  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 4, 0};
  spot.direction = {0, -1, 0};
  spot.outerConeDeg = 30;
  spot.range = 10;
  ShadowLight S = toShadowLight(spot);
  EXPECT_EQ(lightReaches(S, glm::vec3(0), up), 1u);
  EXPECT_EQ(skipReason(S, glm::vec3(3, 0, 0), up), 3u);  // atan(3/4) = 36.9 degrees, outside 30
  EXPECT_EQ(lightReaches(S, glm::vec3(2, 0, 0), up), 1u); // 26.6 degrees, inside
  spot.range = 3.9f;
  EXPECT_EQ(skipReason(toShadowLight(spot), glm::vec3(0), up), 2u);

  Light point;
  point.type = LightType::Point;
  point.position = {0, 2, 0};
  point.range = 5;
  EXPECT_EQ(skipReason(toShadowLight(point), glm::vec3(0, 3, 0), up), 1u);  // the light is below
}

TEST(Sampling, SamplesBelowTheHorizonAreBlocked) {
  Light l = directional(20.0f);
  l.direction = glm::normalize(glm::vec3(1.0f, -0.01f, 0.0f));  // a sun on the horizon
  ShadowLight L = toShadowLight(l);
  int blocked = 0;
  for (uint32_t i = 0; i < 1000; ++i) blocked += sampleLight(L, glm::vec3(0), glm::vec3(0, 1, 0), randomSquare(3u, i)).tMax < 0.0f;
  EXPECT_GT(blocked, 300);
  EXPECT_LT(blocked, 700);
}

TEST(Sampling, TranslucentLayersTakeAThirdEachInAnyOrder) {
  float v = 1.0f;
  v = translucentLayer(v, kTranslucentLayerWeight);
  EXPECT_NEAR(v, 2.0f / 3.0f, 1e-6f);
  v = translucentLayer(v, kTranslucentLayerWeight);
  EXPECT_NEAR(v, 1.0f / 3.0f, 1e-6f);
  v = translucentLayer(v, kTranslucentLayerWeight);
  EXPECT_EQ(v, 0.0f);  // below 0.01 after float rounding: fully blocked
}

TEST(Sampling, TexelCoordWrapsAndClamps) {
  EXPECT_EQ(texelCoord(glm::vec2(0.0f), glm::ivec2(4)), glm::ivec2(0));
  EXPECT_EQ(texelCoord(glm::vec2(0.999999f), glm::ivec2(4)), glm::ivec2(3));
  EXPECT_EQ(texelCoord(glm::vec2(-0.1f, 1.35f), glm::ivec2(10)), glm::ivec2(9, 3));
}

}  // namespace
}  // namespace sb
