// Where the light cannot reach p, V = 0 and no ray is cast (docs/definitions.md, "Visibility,
// defined"): p faces away from the light's centre, is beyond its range, or is outside a spot's or a
// rectangle's cone. The renderer and the reference take that rule, and the samples, from one header
// (shaders/shared/sampling.h: the reference culls with lightReaches), so a bug there that both sides
// share passes any comparison of the two. Here the rule is worked out again in double precision from
// the scenario's lights, and each pixel is held to it at its own P: a culled pixel has V = 0, no
// sample error and no blocker found, a reached one the closed form of the straight_edge_blocker (a
// half-plane y = 1, x <= 0) and of its horizon (test_support.h). Pixels within kMargin of a boundary
// are left out, as float rounding may put them on either side. A sun straight down is here too: its
// axis is the pole of basisAround.
#include "test_support.h"

#include <gtest/gtest.h>

#include <initializer_list>

namespace sb::reference::test {
namespace {

constexpr double kEdgeX = 0.0;
constexpr double kHeight = 1.0;
constexpr uint32_t kSamples = 256;
// Metres from a range's end, radians from a cone's or a horizon's edge.
constexpr double kMargin = 1e-3;

// From beside the edge and low, so that the ground under the blocker is in view as well as the
// blocker's top and the lit ground.
Scenario edgeScenario(std::vector<Light> lights) {
  return scenarioWith({procedural("straight_edge_blocker")}, std::move(lights),
                      cameraAt({2.5f, 2.5f, 0.0f}, {-0.5f, 0.0f, 0.0f}, 50.0f), 64, 64, kSamples);
}

// One of the rule's conditions at p, and how far p is from where it changes.
struct Condition {
  bool holds;
  double margin;
};

// The light reaches p where every condition holds, and is sure to where each holds by a margin; it
// is sure not to where any one fails by a margin, whatever the others.
Condition allOf(std::initializer_list<Condition> conditions) {
  double held = 1e30, failed = 0.0;
  bool all = true;
  for (const Condition& c : conditions) {
    if (c.holds) {
      held = std::min(held, c.margin);
    } else {
      all = false;
      failed = std::max(failed, c.margin);
    }
  }
  return {all, all ? held : failed};
}

// Where the light's centre is seen from p, by the sun's axis or the sphere's centre.
glm::dvec3 towardsLight(const Light& l, glm::dvec3 p) {
  return l.type == LightType::Directional ? -glm::dvec3(l.direction) : glm::dvec3(l.position) - p;
}

Condition reaches(const Light& l, glm::dvec3 p, glm::dvec3 n) {
  const glm::dvec3 d = towardsLight(l, p);
  const double dist = glm::length(d);
  // The centre's elevation above p's horizon.
  const double elevation = std::asin(glm::dot(n, d) / dist);
  const Condition above{elevation > 0.0, std::fabs(elevation)};
  if (l.type == LightType::Directional) return above;
  const Condition inRange{dist < l.range, std::fabs(dist - l.range)};
  if (l.type == LightType::Point) return allOf({above, inRange});
  const double cone = glm::radians(static_cast<double>(l.type == LightType::Spot ? l.outerConeDeg : l.coneDeg));
  const double offAxis = std::acos(std::clamp(glm::dot(-d / dist, glm::dvec3(l.direction)), -1.0, 1.0));
  return allOf({above, inRange, {offAxis < cone, std::fabs(offAxis - cone)}});
}

// What hides part of a sun's or a sphere's cone from p: p's horizon and, on the ground, the plane
// through p and the blocker's edge (the blocker's top has nothing above it).
struct Cuts {
  ConeCut horizon, edge;
};

Cuts cutsAt(const Light& l, glm::dvec3 p, glm::dvec3 n, bool onTop) {
  const glm::dvec3 d = towardsLight(l, p);
  const double alpha = l.type == LightType::Directional
                           ? glm::radians(static_cast<double>(l.angularDiameterDeg)) / 2.0
                           : std::asin(static_cast<double>(l.radius) / glm::length(d));
  const glm::dvec3 axis = glm::normalize(d);
  const ConeCut edge = onTop ? ConeCut{1.0, 1e30} : coneCut(axis, alpha, edgePlaneNormal(p, kEdgeX, kHeight));
  return {coneCut(axis, alpha, n), edge};
}

// V where the light reaches p: the share of its cone that neither plane hides. The margin is
// negative where both cut the cone, or one cuts it and the other nearly does: no closed form here,
// and the pixel is left out.
ConeCut share(const Cuts& c) {
  for (const ConeCut& cut : {c.horizon, c.edge}) {
    if (cut.v == 0.0 && cut.margin > kMargin) return cut;
  }
  if (c.horizon.margin > kMargin) return c.edge;
  if (c.edge.margin > kMargin) return c.horizon;
  return {0.0, -1.0};
}

// What one light's pixels held to, by kind; each test asks for the kinds it needs, in numbers.
struct Tally {
  int lit = 0, penumbra = 0, blocked = 0;  // reached: V = 1, 0 < V < 1, V = 0
  int culledLit = 0;      // culled where its rays would have seen the light (V > 0.1 had they been cast)
  int culledBlocked = 0;  // culled where its rays would all have met the blocker (hitT would be finite)
  int culled = 0;
};

// Checks every pixel of light `l` of f against the rule and the closed forms.
Tally checkLight(const ReferenceFrame& f, size_t index, const Light& l) {
  Tally t;
  const LightBuffers& b = f.lights[index];
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    if (f.coverage[i] == 0.0f) continue;
    const glm::dvec3 p(f.position[i]), n(f.normal[i]);
    // The ties below rely on exact normals: each surface is horizontal and seen from above.
    EXPECT_EQ(f.normal[i], glm::vec3(0.0f, 1.0f, 0.0f)) << "pixel " << i;
    const bool onTop = std::fabs(p.y - kHeight) < 1e-4;
    EXPECT_TRUE(onTop || std::fabs(p.y) < 1e-4) << "pixel " << i << " at y " << p.y;
    const float v = b.visibility[i], error = b.stdError[i], hitT = b.hitT[i];
    const Condition r = reaches(l, p, n);
    if (r.margin <= kMargin) continue;
    const Cuts cuts = cutsAt(l, p, n, onTop);
    const ConeCut e = share(cuts);
    if (!r.holds) {
      // No rays: nothing sampled, nothing varied, nothing met.
      EXPECT_EQ(v, 0.0f) << "pixel " << i << " at " << p.x << ", " << p.y << ", " << p.z;
      EXPECT_EQ(error, 0.0f) << "pixel " << i;
      EXPECT_EQ(hitT, kNoBlocker) << "pixel " << i;
      ++t.culled;
      if (e.margin >= 0.0 && e.v > 0.1) ++t.culledLit;
      const bool aboveHorizon = cuts.horizon.v == 1.0 && cuts.horizon.margin > kMargin;
      if (aboveHorizon && cuts.edge.v == 0.0 && cuts.edge.margin > kMargin) ++t.culledBlocked;
      continue;
    }
    if (e.margin < 0.0) continue;
    if (e.margin > kMargin) {
      // All lit, or all blocked: every sample agrees, and a blocked one met something.
      EXPECT_EQ(v, e.v > 0.5 ? 1.0f : 0.0f) << "pixel " << i << " at " << p.x << ", " << p.y << ", " << p.z;
      EXPECT_EQ(error, 0.0f) << "pixel " << i;
      if (e.v > 0.5) {
        EXPECT_EQ(hitT, kNoBlocker) << "pixel " << i;
      } else {
        EXPECT_LT(hitT, kNoBlocker) << "pixel " << i;
      }
      ++(e.v > 0.5 ? t.lit : t.blocked);
    } else {
      EXPECT_NEAR(v, e.v, sampleBound(e.v, kSamples)) << "pixel " << i << " at " << p.x << ", " << p.y << ", " << p.z;
      if (e.v > 0.05 && e.v < 0.95) ++t.penumbra;
    }
  }
  return t;
}

std::string describe(const Tally& t) {
  return "lit " + std::to_string(t.lit) + ", penumbra " + std::to_string(t.penumbra) + ", blocked " +
         std::to_string(t.blocked) + ", culled " + std::to_string(t.culled) + " (lit but for the rule " +
         std::to_string(t.culledLit) + ", blocked anyway " + std::to_string(t.culledBlocked) + ")";
}

std::vector<Tally> checkAll(const std::vector<Light>& lights) {
  const ReferenceFrame f = ReferenceRenderer(edgeScenario(lights)).render(0);
  EXPECT_EQ(f.lights.size(), lights.size());
  std::vector<Tally> tallies;
  for (size_t l = 0; l < lights.size(); ++l) {
    SCOPED_TRACE("light " + std::to_string(l));
    tallies.push_back(checkLight(f, l, lights[l]));
  }
  return tallies;
}

TEST(Culling, StraightDownSunMatchesTheEdgeClosedForm) {
  // Exactly (0, -1, 0): the axis to the sun is (-0, 1, -0), where basisAround's sign branch reads a
  // negative zero, and a basis built from a fixed up vector has none.
  const Light sun = directional({0.0f, -1.0f, 0.0f}, 20.0f);
  ASSERT_EQ(sun.direction, glm::vec3(0.0f, -1.0f, 0.0f));
  const Scenario s = edgeScenario({sun});
  const ReferenceFrame f = ReferenceRenderer(s).render(0);
  const Tally t = checkLight(f, 0, sun);
  SCOPED_TRACE(describe(t));
  EXPECT_GT(t.lit, 500);
  EXPECT_GT(t.penumbra, 100);
  EXPECT_GT(t.blocked, 300);
  EXPECT_EQ(t.culled, 0);
  // A blocked ray from the ground meets the blocker at t = height / w.y, w within 10 degrees of up.
  int met = 0;
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    if (f.lights[0].visibility[i] != 0.0f) continue;
    EXPECT_GE(f.lights[0].hitT[i], kHeight - 1e-3) << "pixel " << i;
    EXPECT_LE(f.lights[0].hitT[i], kHeight / std::cos(glm::radians(10.0)) + 1e-3) << "pixel " << i;
    ++met;
  }
  EXPECT_GT(met, 300);
}

TEST(Culling, SpotIsLitInsideItsOuterConeAndCastsNothingOutside) {
  // The cone's edge crosses the blocker's shadow, so the culled side holds pixels its rays would
  // have lit and pixels they would all have found blocked.
  const glm::vec3 at(1.5f, 4.0f, 0.0f);
  const std::vector<Tally> t = checkAll({spot(at, glm::vec3(0.5f, 0.0f, -1.5f) - at, 30.0f, 0.6f)});
  SCOPED_TRACE(describe(t[0]));
  EXPECT_GT(t[0].lit, 500);
  EXPECT_GT(t[0].penumbra, 100);
  EXPECT_GT(t[0].blocked, 100);
  EXPECT_GT(t[0].culledLit, 500);
  EXPECT_GT(t[0].culledBlocked, 100);
}

TEST(Culling, RangeEndsPointAndSpotLights) {
  Light point = sphere({-1.0f, 4.0f, 2.0f}, 0.6f);
  point.range = 4.5f;
  // Wide enough that its cone holds the whole view: only the range ends it.
  Light wide = spot({-1.5f, 3.5f, -1.5f}, {0.0f, -1.0f, 0.0f}, 75.0f, 0.6f);
  wide.range = 4.2f;
  const std::vector<Tally> t = checkAll({point, wide});
  for (size_t l = 0; l < t.size(); ++l) {
    SCOPED_TRACE("light " + std::to_string(l) + ": " + describe(t[l]));
    EXPECT_GT(t[l].lit, 500);
    EXPECT_GT(t[l].penumbra, 100);
    EXPECT_GT(t[l].blocked, 300);
    EXPECT_GT(t[l].culledLit, 500);
    EXPECT_GT(t[l].culledBlocked, 300);
  }
}

TEST(Culling, SurfacesFacingAwayFromTheCentreGetNoLight) {
  // Each light shows part of itself above a horizon its centre is below: only the rule keeps that
  // part out, as the samples below the horizon would not.
  const glm::vec3 lowSun(-std::cos(glm::radians(3.0f)), std::sin(glm::radians(3.0f)), 0.0f);
  const std::vector<Tally> t = checkAll({
      directional(lowSun, 20.0f),         // 3 degrees below every horizon, 10 degrees wide each side
      sphere({3.0f, 0.9f, 0.0f}, 0.5f),   // between the ground (lit, wholly) and the blocker's top
      sphere({4.0f, 0.15f, 0.0f}, 0.5f),  // just above the ground: its horizon cuts it
  });
  SCOPED_TRACE(describe(t[0]) + "; " + describe(t[1]) + "; " + describe(t[2]));
  EXPECT_EQ(t[0].lit + t[0].penumbra + t[0].blocked, 0);
  EXPECT_GT(t[0].culledLit, 3000);
  EXPECT_GT(t[1].lit, 2000);
  EXPECT_GT(t[1].culledLit, 1000);
  EXPECT_GT(t[2].penumbra, 2000);
}

TEST(Culling, CentreOnTheHorizonIsFacingAway) {
  // n.L <= 0 includes 0: a sun travelling along the ground, and a sphere centred in the ground's
  // plane, are culled there, though half of each is above the horizon. Exact: the normals are
  // (0, 1, 0) and the ground's y is 0 (checkLight, and below).
  const Light sun = directional({-1.0f, 0.0f, 0.0f}, 20.0f);
  const Light centred = sphere({3.0f, 0.0f, 0.0f}, 0.5f);
  const ReferenceFrame f = ReferenceRenderer(edgeScenario({sun, centred})).render(0);
  int ground = 0;
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    if (f.coverage[i] == 0.0f) continue;
    ASSERT_EQ(f.normal[i], glm::vec3(0.0f, 1.0f, 0.0f)) << "pixel " << i;
    const bool onGround = std::fabs(f.position[i].y) < 1e-4;
    if (onGround) {
      ASSERT_EQ(f.position[i].y, 0.0f) << "pixel " << i;
      ++ground;
    }
    // The blocker's top is a metre above the sphere's centre: culled too, by a margin.
    for (size_t l = 0; l < 2; ++l) {
      EXPECT_EQ(f.lights[l].visibility[i], 0.0f) << "light " << l << " pixel " << i;
      EXPECT_EQ(f.lights[l].stdError[i], 0.0f) << "light " << l << " pixel " << i;
      EXPECT_EQ(f.lights[l].hitT[i], kNoBlocker) << "light " << l << " pixel " << i;
    }
  }
  EXPECT_GT(ground, 2000);
}

TEST(Culling, RectLightIsDarkBehindItsPlane) {
  // A rectangle standing at x = 0.5 and facing +x (one-sided: its cone is 90 degrees). In front the
  // whole rectangle is above the ground's horizon and every segment to it stays at x > 0, clear of
  // the blocker: V = 1. Behind, the ground would see its back, partly past the blocker.
  const Light r = rect({0.5f, 1.5f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 1.0f});
  const ReferenceFrame f = ReferenceRenderer(edgeScenario({r})).render(0);
  int front = 0, behind = 0, behindUnderBlocker = 0;
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    if (f.coverage[i] == 0.0f) continue;
    const glm::dvec3 p(f.position[i]), n(f.normal[i]);
    const Condition c = reaches(r, p, n);
    if (c.margin <= kMargin) continue;
    const float v = f.lights[0].visibility[i], error = f.lights[0].stdError[i], hitT = f.lights[0].hitT[i];
    if (c.holds) {
      ASSERT_GT(p.x, r.position.x) << "pixel " << i;
      ASSERT_LT(p.y + 1e-4, r.position.y - r.size.y / 2.0) << "pixel " << i;
      EXPECT_EQ(v, 1.0f) << "pixel " << i << " at " << p.x << ", " << p.z;
      EXPECT_EQ(error, 0.0f) << "pixel " << i;
      EXPECT_EQ(hitT, kNoBlocker) << "pixel " << i;
      ++front;
    } else {
      EXPECT_EQ(v, 0.0f) << "pixel " << i << " at " << p.x << ", " << p.y << ", " << p.z;
      EXPECT_EQ(error, 0.0f) << "pixel " << i;
      EXPECT_EQ(hitT, kNoBlocker) << "pixel " << i;
      ++behind;
      if (p.x < kEdgeX && std::fabs(p.y) < 1e-4) ++behindUnderBlocker;
    }
  }
  EXPECT_GT(front, 500);
  EXPECT_GT(behind, 2000);
  EXPECT_GT(behindUnderBlocker, 500);
}

}  // namespace
}  // namespace sb::reference::test
