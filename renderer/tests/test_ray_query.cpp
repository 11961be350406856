// The ray-query variant of the shadow pass (ShadowTracing::RayQuery, shadow_query.comp) against the
// ray-tracing pipeline: the same pixel code (shadow_common.glsl) and the anyhit rules applied inline
// must give the same visibility, hitT, rays per pixel and counters, bit for bit, on opaque, alpha-tested
// and translucent blockers, soft lights of every type and the adaptive second phase.
#include "test_scenes.h"

namespace sb {
namespace {

using test::Json;

Renderer& queryRenderer() { return test::renderer(ShadowTracing::RayQuery); }

void expectSame(const Scenario& s) {
  if (!test::renderer().device().rayQuery) GTEST_SKIP() << "the device has no VK_KHR_ray_query";
  Scene scene = buildScene(s);
  FrameResult a = test::renderer().renderFrame(s, scene, 1);
  FrameResult b = queryRenderer().renderFrame(s, scene, 1);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (size_t i = 0; i < a.lights.size(); ++i) {
    EXPECT_EQ(a.lights[i].visibility, b.lights[i].visibility) << "light " << i;
    EXPECT_EQ(a.lights[i].hitT, b.lights[i].hitT) << "light " << i;
    EXPECT_EQ(a.lights[i].rays, b.lights[i].rays) << "light " << i;
    EXPECT_EQ(a.counters.lights[i].raysTraced, b.counters.lights[i].raysTraced);
    EXPECT_EQ(a.counters.lights[i].skippedFacesAway, b.counters.lights[i].skippedFacesAway);
    EXPECT_EQ(a.counters.lights[i].skippedOutsideCone, b.counters.lights[i].skippedOutsideCone);
    EXPECT_EQ(a.counters.lights[i].samplesBelowHorizon, b.counters.lights[i].samplesBelowHorizon);
  }
  EXPECT_GT(a.counters.raysTraced, 0u);
  EXPECT_EQ(a.position, b.position);
  test::expectNoValidationMessages();
  test::expectNoValidationMessages(queryRenderer());
}

TEST(RayQuery, OpaqueBlockerUnderEveryLightTypeMatchesThePipeline) {
  Json lights = Json::array({Json{{"type", "directional"}, {"direction", {0.2, -1, 0}}, {"angular_diameter_deg", 6}},
                             Json{{"type", "spot"}, {"position", {0.5, 3, 0}}, {"direction", {0, -1, 0}}, {"outer_cone_deg", 30}, {"radius", 0.3}},
                             Json{{"type", "point"}, {"position", {0.5, 3, 0.5}}, {"radius", 0.3}},
                             Json{{"type", "rect"}, {"position", {0.5, 3, -0.5}}, {"direction", {0, -1, 0}}, {"size", {0.6, 0.4}}}});
  Scenario s = test::scenario("straight_edge_blocker", Json::object(), lights,
                              Json{{"camera", {{"eye", {1.0, 0.9, 0}}, {"target", {-0.1, 0, 0}}, {"fov_y_deg", 45}}}});
  s.renderer.raysPerPixel = 8;
  expectSame(s);
}

TEST(RayQuery, AlphaTestedFoliageMatchesThePipeline) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.3, -1, -0.6}}, {"angular_diameter_deg", 2}}});
  Scenario s = test::scenario("fence_and_foliage", Json{{"cards", 8}}, sun,
                              Json{{"camera", {{"eye", {0, 6, 8}}, {"target", {0, 0, 1}}, {"fov_y_deg", 60}}}});
  s.renderer.raysPerPixel = 4;
  expectSame(s);
  s.renderer.debug.alphaTest = false;  // the debug control goes through the same switch in both
  expectSame(s);
}

TEST(RayQuery, TranslucentLayersMatchThePipeline) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.1, -1, 0.05}}, {"angular_diameter_deg", 4}}});
  Scenario s = test::scenario("translucent_panes", Json{{"layers", 4}, {"hole", 1}}, sun,
                              Json{{"camera", {{"eye", {0, 12, 5}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}}});
  s.renderer.raysPerPixel = 4;
  expectSame(s);
}

TEST(RayQuery, AdaptiveSecondPhaseMatchesThePipeline) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 8}}});
  Scenario s = test::scenario("straight_edge_blocker", Json::object(), sun,
                              Json{{"camera", {{"eye", {1.0, 0.9, 0}}, {"target", {-0.1, 0, 0}}, {"fov_y_deg", 45}}}});
  s.renderer.adaptive.enabled = true;
  s.renderer.seedFrameIndex = true;
  expectSame(s);
}

}  // namespace
}  // namespace sb
