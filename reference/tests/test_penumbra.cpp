// Soft shadows of a straight edge against closed forms: the straight_edge_blocker (a half-plane
// y = 1, x <= 0) over the ground, under a directional light with an angular diameter (the part of
// the sun's cone on the visible side of the plane through the point and the edge: the
// spherical-cap-segment formula), a spherical light (the same formula on the cone the sphere
// subtends) and a rectangle light (the edge projected from the point onto the rectangle's plane).
// Each pixel is checked at its own P; the bound comes from the sample count (test_support.h).
#include "test_support.h"

#include <gtest/gtest.h>

namespace sb::reference::test {
namespace {

constexpr double kEdgeX = 0.0;
constexpr double kHeight = 1.0;
constexpr uint32_t kSamples = 256;
const glm::dvec3 kSunTravel = glm::normalize(glm::dvec3(0.5, -1.0, 0.0));
constexpr double kSunDiameterDeg = 20.0;
const glm::dvec3 kSphereCentre(-2.0, 4.0, 0.0);
constexpr double kSphereRadius = 0.6;
const glm::dvec3 kRectCentre(-1.5, 3.0, 0.0);  // facing down, 1 x 1, width along +x
constexpr double kRectX0 = -2.0, kRectX1 = -1.0;

Scenario penumbraScenario(uint32_t samples, uint32_t size = 64) {
  return scenarioWith({procedural("straight_edge_blocker")},
                      {directional(glm::vec3(kSunTravel), kSunDiameterDeg), sphere(glm::vec3(kSphereCentre), kSphereRadius),
                       rect(glm::vec3(kRectCentre), {0, -1, 0}, {0, 0, 1}, {1.0f, 1.0f})},
                      topDownCamera(1.0f, 0.0f, 6.0f, 30.0f), size, size, samples);
}

// The margin: how far inside the fully lit or blocked case the point is; 0 in the penumbra.
using Expected = ConeCut;

Expected coneExpected(glm::dvec3 p, glm::dvec3 axis, double alpha) {
  return coneCut(axis, alpha, edgePlaneNormal(p, kEdgeX, kHeight));
}

Expected expectedAt(size_t light, glm::dvec3 p) {
  switch (light) {
    case 0: return coneExpected(p, -kSunTravel, glm::radians(kSunDiameterDeg) / 2.0);
    case 1: {
      const glm::dvec3 d = kSphereCentre - p;
      return coneExpected(p, glm::normalize(d), std::asin(kSphereRadius / glm::length(d)));
    }
    default: {
      // Points q of the rectangle (height H above p) are hidden where q.x <= X, the edge projected
      // from p onto the rectangle's plane.
      const double x = p.x + (kEdgeX - p.x) * (kRectCentre.y - p.y) / (kHeight - p.y);
      const double v = std::clamp((kRectX1 - x) / (kRectX1 - kRectX0), 0.0, 1.0);
      return {v, std::max({0.0, kRectX0 - x, x - kRectX1})};
    }
  }
}

TEST(Penumbra, MatchesClosedFormsForSunSphereAndRect) {
  const Scenario s = penumbraScenario(kSamples);
  ReferenceRenderer renderer(s);
  const ReferenceFrame f = renderer.render(0);
  ASSERT_EQ(f.lights.size(), 3u);
  for (size_t l = 0; l < 3; ++l) {
    SCOPED_TRACE("light " + std::to_string(l));
    int penumbra = 0, lit = 0, blocked = 0, onBlocker = 0;
    for (size_t i = 0; i < f.coverage.size(); ++i) {
      ASSERT_EQ(f.coverage[i], 1.0f);
      const glm::dvec3 p(f.position[i]);
      const float v = f.lights[l].visibility[i];
      if (std::fabs(p.y - kHeight) < 1e-4) {  // the blocker's top: nothing above it
        EXPECT_EQ(v, 1.0f) << "pixel " << i;
        ++onBlocker;
        continue;
      }
      ASSERT_NEAR(p.y, 0.0, 1e-4) << "pixel " << i;
      const Expected e = expectedAt(l, p);
      if (e.margin > 1e-3) {
        EXPECT_EQ(v, e.v > 0.5 ? 1.0f : 0.0f) << "pixel " << i << " at x " << p.x;
        ++(e.v > 0.5 ? lit : blocked);
      } else {
        EXPECT_NEAR(v, e.v, sampleBound(e.v, kSamples)) << "pixel " << i << " at x " << p.x;
        if (e.v > 0.05 && e.v < 0.95) ++penumbra;
      }
    }
    // The view holds all four cases, each in numbers.
    EXPECT_GT(penumbra, 100);
    EXPECT_GT(lit, 100);
    EXPECT_GT(blocked, 50);
    EXPECT_GT(onBlocker, 50);
  }
}

TEST(Penumbra, HitTIsTheNearestBlockerOrTheMissValue) {
  const Scenario s = penumbraScenario(64, 32);
  const ReferenceFrame f = ReferenceRenderer(s).render(0);
  // Sun rays from the ground meet the blocker plane at t = 1 / w.y, w within the cone.
  const double elevation = std::asin(-kSunTravel.y), half = glm::radians(kSunDiameterDeg) / 2.0;
  int checked = 0;
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    const float v = f.lights[0].visibility[i], t = f.lights[0].hitT[i];
    if (v == 1.0f) {
      EXPECT_EQ(t, kNoBlocker) << "pixel " << i;
    } else if (v == 0.0f) {
      EXPECT_GE(t, 1.0 / std::sin(elevation + half) - 1e-3) << "pixel " << i;
      EXPECT_LE(t, 1.0 / std::sin(elevation - half) + 1e-3) << "pixel " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

double meanPenumbraStdError(const ReferenceFrame& f) {
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    const float v = f.lights[0].visibility[i];
    if (v > 0.2f && v < 0.8f) {
      sum += f.lights[0].stdError[i];
      ++count;
    }
  }
  EXPECT_GT(count, 50);
  return sum / count;
}

TEST(Penumbra, StandardErrorFallsAsOneOverSqrtN) {
  const ReferenceFrame f64 = ReferenceRenderer(penumbraScenario(64)).render(0);
  const ReferenceFrame f256 = ReferenceRenderer(penumbraScenario(256)).render(0);
  // In the penumbra one sample is a Bernoulli trial of variance v (1 - v) whatever N: the sample
  // deviation stays put, so the standard error halves when N quadruples.
  const double ratio = meanPenumbraStdError(f64) / meanPenumbraStdError(f256);
  EXPECT_NEAR(ratio, 2.0, 0.2);
  // Outside the penumbra every sample agrees: no error.
  for (size_t i = 0; i < f256.coverage.size(); ++i) {
    const float v = f256.lights[0].visibility[i];
    if (v == 0.0f || v == 1.0f) {
      EXPECT_EQ(f256.lights[0].stdError[i], 0.0f);
    }
  }
  EXPECT_GT(f256.lights[0].maxStdError, f256.lights[0].meanStdError);
  EXPECT_LT(f256.lights[0].maxStdError, 0.5 / std::sqrt(256.0) + 1e-6);  // sqrt(v (1 - v)) <= 1/2
}

TEST(Penumbra, ClosedFormAgreesWithQuadrature) {
  // The cap-segment formula itself, against a midpoint rule over the cone (400 x 400 cells).
  const glm::dvec3 axis(0, 0, 1);
  for (double alpha : {0.05, 0.3, 1.0}) {
    for (double beta : {-0.8 * alpha, -0.2 * alpha, 0.0, 0.5 * alpha}) {
      const glm::dvec3 m(std::cos(beta), 0.0, std::sin(beta));
      const int n = 400;
      double visible = 0.0;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          const double cosT = 1.0 - (a + 0.5) / n * (1.0 - std::cos(alpha)), sinT = std::sqrt(1.0 - cosT * cosT);
          const double phi = 2.0 * M_PI * (b + 0.5) / n;
          visible += glm::dot(glm::dvec3(sinT * std::cos(phi), sinT * std::sin(phi), cosT), m) > 0.0 ? 1.0 : 0.0;
        }
      }
      EXPECT_NEAR(coneFractionAbovePlane(axis, alpha, m), visible / (n * n), 5e-3) << alpha << " " << beta;
    }
  }
}

}  // namespace
}  // namespace sb::reference::test
