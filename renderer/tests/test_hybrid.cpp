// The hybrid (passes/hybrid, shaders/hybrid.comp) on lavapipe: before a light's band its visibility is
// the rays' to the bit, beyond it the maps', and across it their linear blend by view depth; a zero
// width is a step; each light takes its own distance; the rays themselves do not change.
#include "test_scenes.h"

#include <algorithm>
#include <cmath>

namespace sb {
namespace {

using test::Json;

// A soft sun and a spot over pillars, seen across 30 m of ground: both techniques shadow every depth.
Scenario pillars(const Json& shadowMaps) {
  Json sm = {{"enabled", true}};
  sm.merge_patch(shadowMaps);
  const Json lights = Json::array({Json{{"type", "directional"}, {"direction", {0.4, -1.0, 0.3}}, {"angular_diameter_deg", 4}},
                                   Json{{"type", "spot"}, {"position", {0, 9, -6}}, {"direction", {0, -1, 0.2}}, {"outer_cone_deg", 60},
                                        {"radius", 0.3}, {"range", 40}}});
  const Json grid = {{"ground_size", 80}, {"pillars", 100}, {"layout", 1}, {"spacing", 4}, {"pillar_width", 0.3}};
  return test::scenario("ground_with_pillars", grid, lights,
                        Json{{"resolution", {128, 72}},
                             {"camera", {{"eye", {0, 4, 16}}, {"target", {0, 0, -6}}, {"fov_y_deg", 50}}},
                             {"renderer", {{"rays_per_pixel", 2}, {"shadow_maps", sm}}}});
}

// Each covered pixel's view depth, as the hybrid measures it: along the camera's axis from the eye.
std::vector<float> viewDepths(const Scenario& s, const FrameResult& f) {
  const CameraPose pose = s.camera.at(0.0);
  const glm::vec3 forward = glm::normalize(pose.target - pose.eye);
  std::vector<float> out(f.coverage.size(), -1.0f);
  for (size_t p = 0; p < out.size(); ++p)
    if (f.coverage[p] > 0.0f) out[p] = glm::dot(f.position[p] - pose.eye, forward);
  return out;
}

TEST(Hybrid, RaysBeforeTheBandMapsBeyondAndABlendBetween) {
  const float distance[] = {12.0f, 9.0f}, width[] = {6.0f, 4.0f};
  Scenario s = pillars({{"ray_traced_distance", {distance[0], distance[1]}}, {"blend_width", {width[0], width[1]}}});
  Scenario plain = pillars(Json::object());
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  FrameResult rays = test::renderer().renderFrame(plain, buildScene(plain), 0);
  EXPECT_GT(f.passMs.count("hybrid"), 0u);
  EXPECT_EQ(rays.passMs.count("hybrid"), 0u);
  EXPECT_TRUE(rays.lights[0].raytraced.empty());
  const std::vector<float> depth = viewDepths(s, f);
  for (size_t light = 0; light < 2; ++light) {
    const LightBuffers& b = f.lights[light];
    ASSERT_EQ(b.raytraced.size(), f.coverage.size());
    // The rays are those of the same frame without the hybrid, to the bit.
    EXPECT_EQ(b.raytraced, rays.lights[light].visibility) << "light " << light;
    size_t before = 0, inside = 0, beyond = 0, differ = 0;
    for (size_t p = 0; p < depth.size(); ++p) {
      const float z = depth[p];
      if (z < 0.0f) {
        EXPECT_EQ(b.visibility[p], 0.0f);
        continue;
      }
      const float from = distance[light], to = distance[light] + width[light];
      if (std::abs(z - from) < 1e-2f || std::abs(z - to) < 1e-2f) continue;  // the G-buffer's and this depth differ by rounding
      differ += b.raytraced[p] != b.shadowmap[p];
      if (z < from) {
        ++before;
        EXPECT_EQ(b.visibility[p], b.raytraced[p]) << "pixel " << p << " at " << z << " m";
      } else if (z > to) {
        ++beyond;
        EXPECT_EQ(b.visibility[p], b.shadowmap[p]) << "pixel " << p << " at " << z << " m";
      } else {
        ++inside;
        const float w = (z - from) / width[light];
        EXPECT_NEAR(b.visibility[p], b.raytraced[p] + w * (b.shadowmap[p] - b.raytraced[p]), 2e-3f) << "pixel " << p << " at " << z << " m";
      }
    }
    EXPECT_GT(before, 500u) << "light " << light;
    EXPECT_GT(inside, 300u) << "light " << light;
    EXPECT_GT(beyond, 300u) << "light " << light;
    EXPECT_GT(differ, 100u) << "the techniques should differ somewhere, or the test shows nothing";
  }
  test::expectNoValidationMessages();
}

// The view depths of the pixels whose hybrid V is neither technique's: the blended ones.
std::vector<float> blendedDepths(const Scenario& s) {
  FrameResult f = test::renderer().renderFrame(s, buildScene(s), 0);
  const std::vector<float> depth = viewDepths(s, f);
  const LightBuffers& b = f.lights[0];
  std::vector<float> out;
  for (size_t p = 0; p < b.visibility.size(); ++p)
    if (b.visibility[p] != b.raytraced[p] && b.visibility[p] != b.shadowmap[p]) out.push_back(depth[p]);
  return out;
}

TEST(Hybrid, ZeroWidthIsAStepAndAWiderBandSpreadsIt) {
  EXPECT_TRUE(blendedDepths(pillars({{"ray_traced_distance", 12}})).empty());
  const std::vector<float> narrow = blendedDepths(pillars({{"ray_traced_distance", 12}, {"blend_width", 2}}));
  const std::vector<float> wide = blendedDepths(pillars({{"ray_traced_distance", 12}, {"blend_width", 8}}));
  EXPECT_GT(narrow.size(), 20u);
  EXPECT_GT(wide.size(), narrow.size() + 20u);
  for (float z : narrow) EXPECT_TRUE(z > 11.99f && z < 14.01f) << z;
  for (float z : wide) EXPECT_TRUE(z > 11.99f && z < 20.01f) << z;
  const size_t widePastNarrow = static_cast<size_t>(std::count_if(wide.begin(), wide.end(), [](float z) { return z > 14.5f; }));
  EXPECT_GT(widePastNarrow, 20u) << "the wide band should blend where the narrow one has handed over";
}

// A distance beyond every surface leaves the rays alone; 0 leaves the maps alone.
TEST(Hybrid, TheDistanceAtEitherEndIsOneTechnique) {
  Scenario far = pillars({{"ray_traced_distance", 1000}}), zero = pillars({{"ray_traced_distance", 0}});
  FrameResult a = test::renderer().renderFrame(far, buildScene(far), 0);
  FrameResult b = test::renderer().renderFrame(zero, buildScene(zero), 0);
  EXPECT_EQ(a.lights[0].visibility, a.lights[0].raytraced);
  for (size_t p = 0; p < b.coverage.size(); ++p)
    if (b.coverage[p] > 0.0f) {
      ASSERT_EQ(b.lights[0].visibility[p], b.lights[0].shadowmap[p]) << p;
    }
}

}  // namespace
}  // namespace sb
