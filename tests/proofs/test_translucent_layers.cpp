// Translucent layers (the talk's TranslucentAnyHit, docs/definitions.md, "Visibility, defined"): under
// a hard sun, ground under k = 0..4 stacked panes has V = 1, 2/3, 1/3, 0, 0, equal to the Embree
// reference, the same bits on every run and whatever order the traversal meets the panes in; and a pane
// is one surface, so a ray through the diagonal its two triangles share counts it once.
#include "proof_support.h"
#include "shared/sampling.h"

#include <cmath>

namespace sb {
namespace {

using proof::Json;

const Json kSunDown = Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 0}}});

// The talk's rule in the shared header's arithmetic: 1 - 1/3 - 1/3 - ... in float, 0 once below 0.01.
float expectedV(int layers) {
  float v = 1.0f;
  for (int i = 0; i < layers; ++i) v = shared::translucentLayer(v, shared::kTranslucentLayerWeight);
  return v;
}

// Panes i = 0..3 cover x in [-4 + 2i, 4], |z| < 2 (the generator's defaults): k panes over
// x in (-4 + 2(k-1), -4 + 2k); 4 cm margins keep pixels off the pane edges.
int panesAbove(glm::vec3 p) {
  if (std::abs(p.z) >= 1.96f || p.x <= -3.96f || p.x >= 3.96f) return std::abs(p.z) <= 2.04f && std::abs(p.x) <= 4.04f ? -1 : 0;
  float u = (p.x + 4.0f) / 2.0f;
  if (std::abs(u - std::round(u)) < 0.02f) return -1;
  return static_cast<int>(std::floor(u)) + 1;
}

Scenario staircase(double low, double high) {
  return proof::scenario(Json::array({Json{{"procedural", "translucent_panes"},
                                           {"params", {{"layers", 4}, {"pane_low", low}, {"pane_high", high}}}}}),
                         kSunDown, {{"eye", {0, 12, 5}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}},
                         Json{{"resolution", {128, 128}}});
}

TEST(TranslucentLayers, ZeroToFourPanesGiveThirdsEqualToTheReferenceInAnyOrder) {
  // Widest pane lowest, then the same staircase upside down (widest pane highest): rays from the ground
  // meet the panes in the opposite order, and the BVHs differ.
  Scenario up = staircase(1.0, 2.0), down = staircase(2.0, 1.0);
  Scene sceneUp = buildScene(up), sceneDown = buildScene(down);
  FrameResult a = proof::renderer().renderFrame(up, sceneUp, 0);
  FrameResult again = proof::renderer().renderFrame(up, sceneUp, 0);
  FrameResult b = proof::renderer().renderFrame(down, sceneDown, 0);
  reference::ReferenceFrame ref = proof::referenceFrame(up, sceneUp, 16);
  std::vector<uint8_t> interior = proof::interiorMask(a, ref);
  std::vector<size_t> seen(5, 0);
  size_t wrong = 0, notReference = 0;
  for (size_t p = 0; p < interior.size(); ++p) {
    if (!interior[p]) continue;
    int k = panesAbove(a.position[p]);
    if (k < 0) continue;
    ++seen[k];
    float v = a.lights[0].visibility[p];
    if (v != expectedV(k)) ++wrong;
    if (v != ref.lights[0].visibility[p]) ++notReference;
  }
  for (int k = 0; k <= 4; ++k) EXPECT_GT(seen[k], 100u) << "too few interior pixels under " << k << " panes";
  EXPECT_EQ(expectedV(1), 1.0f - 1.0f / 3.0f);
  EXPECT_EQ(expectedV(3), 0.0f);
  EXPECT_EQ(wrong, 0u) << "pixels whose V is not 1, 2/3, 1/3, 0, 0 for their layer count";
  EXPECT_EQ(notReference, 0u) << "interior pixels that differ from the Embree reference";
  EXPECT_EQ(a.lights[0].visibility, again.lights[0].visibility) << "two runs of the same frame differ";
  EXPECT_EQ(a.lights[0].visibility, b.lights[0].visibility) << "the order of the panes changed the result";
  proof::expectNoValidationMessages();
}

// One pane of two triangles over x, z in [-2, 2] at y = 1; the generator splits it along the diagonal
// from (-2, 2) to (2, -2), the line x = -z. The camera sits in the plane x = -z and looks at a point
// of it, so the image's centre column (the width is odd) unprojects into that plane exactly: the
// rebuilt ground positions have x == -z to the bit, the ground's normal is exactly +y, and the hard sun
// straight down sends their rays up exactly through the shared edge. Counted once, V is 2/3 there;
// counted twice it would be 1/3, missed it would be 1.
TEST(TranslucentLayers, ARayThroughTheSharedDiagonalCountsThePaneOnce) {
  Scenario s = proof::scenario(Json::array({Json{{"procedural", "translucent_panes"},
                                                 {"params", {{"layers", 1}, {"x_start", -2}, {"step", 4}, {"pane_half_depth", 2}}}}}),
                               kSunDown, {{"eye", {3, 5, -3}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}},
                               Json{{"resolution", {65, 65}}});
  Scene scene = buildScene(s);
  FrameResult f = proof::renderer().renderFrame(s, scene, 0);
  reference::ReferenceFrame ref = proof::referenceFrame(s, scene, 16);
  const float twoThirds = expectedV(1);
  size_t onDiagonal = 0, onDiagonalWrong = 0, under = 0, underWrong = 0, refWrong = 0;
  for (uint32_t y = 0; y < f.height; ++y) {
    for (uint32_t x = 0; x < f.width; ++x) {
      size_t p = static_cast<size_t>(y) * f.width + x;
      glm::vec3 q = f.position[p];
      if (f.coverage[p] == 0.0f || std::abs(q.x) > 1.9f || std::abs(q.z) > 1.9f) continue;
      ++under;
      if (f.lights[0].visibility[p] != twoThirds) ++underWrong;
      if (ref.lights[0].visibility[p] != twoThirds) ++refWrong;
      if (q.x == -q.z && f.normal[p] == glm::vec3(0.0f, 1.0f, 0.0f)) {
        ++onDiagonal;
        if (f.lights[0].visibility[p] != twoThirds) {
          ++onDiagonalWrong;
          ADD_FAILURE() << "pixel " << x << ", " << y << " at (" << q.x << ", " << q.z << "): V " << f.lights[0].visibility[p];
        }
      }
    }
  }
  EXPECT_GE(onDiagonal, 10u) << "the construction should put rays exactly through the shared edge";
  EXPECT_EQ(onDiagonalWrong, 0u) << onDiagonalWrong << " of " << onDiagonal << " rays through the shared edge miscount the pane";
  EXPECT_GT(under, 500u);
  EXPECT_EQ(underWrong, 0u) << underWrong << " of " << under << " pixels under the pane are not 2/3";
  EXPECT_EQ(refWrong, 0u) << "the reference miscounts the pane";
  proof::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb
