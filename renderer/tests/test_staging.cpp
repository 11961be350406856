// Device-local buffers reached through staging copies (the path a discrete GPU takes: its fast memory
// is not host-visible) against the mapped path lavapipe takes by default: uploads of geometry,
// textures and the binding table, per-frame deformed positions, and the read-back of every output
// (the denoiser's included) must give the same frame, bit for bit.
#include "test_scenes.h"

namespace sb {
namespace {

using test::Json;

Renderer& stagedRenderer() {
  static std::unique_ptr<Renderer> r = [] {
    RendererOptions o{"", true};
    o.forceStaging = true;
    return std::make_unique<Renderer>(o);
  }();
  return *r;
}

void expectSame(const Scenario& s, uint32_t frames) {
  Scene scene = buildScene(s);
  for (uint32_t f = 0; f < frames; ++f) {
    FrameResult a = test::renderer().renderFrame(s, scene, f);
    FrameResult b = stagedRenderer().renderFrame(s, scene, f);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
      EXPECT_EQ(a.lights[i].visibility, b.lights[i].visibility) << "frame " << f << " light " << i;
      EXPECT_EQ(a.lights[i].hitT, b.lights[i].hitT) << "frame " << f << " light " << i;
      EXPECT_EQ(a.lights[i].rays, b.lights[i].rays) << "frame " << f << " light " << i;
      EXPECT_EQ(a.lights[i].denoised, b.lights[i].denoised) << "frame " << f << " light " << i;
      EXPECT_EQ(a.counters.lights[i].raysTraced, b.counters.lights[i].raysTraced) << "frame " << f;
      EXPECT_EQ(a.counters.lights[i].skippedFacesAway, b.counters.lights[i].skippedFacesAway) << "frame " << f;
    }
    EXPECT_GT(a.counters.raysTraced, 0u);
    EXPECT_EQ(a.depth, b.depth) << "frame " << f;
    EXPECT_EQ(a.normal, b.normal) << "frame " << f;
    EXPECT_EQ(a.motion, b.motion) << "frame " << f;
    EXPECT_EQ(a.coverage, b.coverage) << "frame " << f;
    EXPECT_EQ(a.position, b.position) << "frame " << f;
  }
  test::expectNoValidationMessages();
  ValidationCounts v = stagedRenderer().validation();
  EXPECT_EQ(v.errors + v.warnings, 0u);
  for (const std::string& m : v.messages) ADD_FAILURE() << m;
}

TEST(Staging, TheDeviceSaysHowBuffersAreReached) {
  EXPECT_EQ(stagedRenderer().device().uploads, "staged");
  // lavapipe's memory is all host memory: its device-local buffers are mapped.
  if (test::renderer().device().type == "cpu") {
    EXPECT_EQ(test::renderer().device().uploads, "mapped");
  }
}

TEST(Staging, AlphaTestedTexturesAndEveryOutputMatchTheMappedPath) {
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.3, -1, -0.6}}, {"angular_diameter_deg", 2}},
                          Json{{"type", "point"}, {"position", {0.5, 3, 0.5}}, {"radius", 0.3}}});
  Scenario s = test::scenario("fence_and_foliage", Json{{"cards", 8}}, sun,
                              Json{{"camera", {{"eye", {0, 6, 8}}, {"target", {0, 0, 1}}, {"fov_y_deg", 60}}}});
  s.renderer.raysPerPixel = 2;
  s.renderer.adaptive.enabled = true;
  s.renderer.denoiser.enabled = true;  // its output is read back too
  expectSame(s, 2);
}

TEST(Staging, DeformedPositionsAreUploadedEveryFrame) {
  Json geometry = Json::array({Json{{"procedural", "grazing_ground"}, {"params", {{"size", 20}, {"cells", 8}, {"posts", 3}}},
                                    {"animation", {{"vertex_wave", {{"amplitude", 0.3}, {"wavelength", 4}, {"speed", 1}}}}}}});
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.4, -1, 0.2}}, {"angular_diameter_deg", 2}}});
  Scenario s = test::scenario("grazing_ground", Json::object(), sun, Json{{"geometry", geometry}, {"frames", 3}});
  ASSERT_TRUE(buildScene(s).animated());
  expectSame(s, 3);
}

}  // namespace
}  // namespace sb
