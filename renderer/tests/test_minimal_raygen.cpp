// The minimal raygen (ShadowTracing::Minimal), renderer_bench's floor for the shadow pass: it must
// trace the pass's own rays, or the gap the benchmark reports would compare different work.
#include "test_scenes.h"

namespace sb {
namespace {

using test::Json;

Renderer& minimalRenderer() { return test::renderer(ShadowTracing::Minimal); }

TEST(MinimalRaygen, TracesThePassRaysWhereNoPixelIsCulled) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.2, -1, 0.1}}, {"angular_diameter_deg", 6}}});
  Scenario s = test::scenario("straight_edge_blocker", Json::object(), sun,
                              Json{{"camera", {{"eye", {1.0, 0.9, 0}}, {"target", {-0.1, 0, 0}}, {"fov_y_deg", 45}}}});
  s.renderer.raysPerPixel = 4;
  Scene scene = buildScene(s);
  const FrameResult pass = test::renderer().renderFrame(s, scene, 0);
  const FrameResult minimal = minimalRenderer().renderFrame(s, scene, 0);
  // The premise: the pass culls nothing here, so both trace every covered pixel's samples.
  ASSERT_EQ(pass.counters.lights.at(0).skippedFacesAway + pass.counters.lights.at(0).skippedOutOfRange +
                pass.counters.lights.at(0).skippedOutsideCone,
            0u);
  ASSERT_GT(pass.counters.raysTraced, 0u);
  EXPECT_EQ(minimal.lights.at(0).visibility, pass.lights.at(0).visibility);
  EXPECT_EQ(minimal.counters.raysTraced, 0u) << "the minimal raygen keeps no counters";
  test::expectNoValidationMessages(minimalRenderer());
}

TEST(MinimalRaygen, RefusesAdaptiveSampling) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.2, -1, 0.1}}, {"angular_diameter_deg", 6}}});
  Scenario s = test::scenario("straight_edge_blocker", Json::object(), sun);
  s.renderer.adaptive.enabled = true;
  Scene scene = buildScene(s);
  try {
    minimalRenderer().renderFrame(s, scene, 0);
    ADD_FAILURE() << "an adaptive scenario rendered through the minimal raygen";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("adaptive"), std::string::npos) << e.what();
  }
  // Refused before anything was recorded: the renderer goes on.
  s.renderer.adaptive.enabled = false;
  EXPECT_NO_THROW(minimalRenderer().renderFrame(s, scene, 0));
}

}  // namespace
}  // namespace sb
