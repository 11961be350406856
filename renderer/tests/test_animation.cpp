// Deformed meshes: a vertex wave keeps the vertex count, so frames after the first refit the BLAS (in
// the memory of the first build) instead of rebuilding it, and the shadow follows the new vertices.
#include "test_scenes.h"

namespace sb {
namespace {

using test::Json;

TEST(Animation, DeformedMeshIsRefittedAndTraced) {
  Json geometry = Json::array({Json{{"procedural", "grazing_ground"}, {"params", {{"size", 20}, {"cells", 8}, {"posts", 3}}},
                                    {"animation", {{"vertex_wave", {{"amplitude", 0.3}, {"wavelength", 4}, {"speed", 1}}}}}}});
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.4, -1, 0.2}}, {"angular_diameter_deg", 0}}});
  Scenario s = test::scenario("grazing_ground", Json::object(), sun, Json{{"geometry", geometry}, {"frames", 3}});
  Scene scene = buildScene(s);
  ASSERT_TRUE(scene.animated());
  FrameResult f0 = test::renderer().renderFrame(s, scene, 0);
  FrameResult f1 = test::renderer().renderFrame(s, scene, 1);
  FrameResult f2 = test::renderer().renderFrame(s, scene, 2);
  EXPECT_GT(f1.counters.blasRefit + f2.counters.blasRefit, 0u);
  EXPECT_GT(f1.counters.raysTraced, 0u);
  EXPECT_NE(f0.depth, f2.depth) << "the wave should move the rasterised ground";
  test::expectNoValidationMessages();
}

TEST(Animation, BlasRefitOffRebuildsTheDeformedMeshEveryFrame) {
  Json geometry = Json::array({Json{{"procedural", "grazing_ground"}, {"params", {{"size", 20}, {"cells", 8}, {"posts", 3}}},
                                    {"animation", {{"vertex_wave", {{"amplitude", 0.3}, {"wavelength", 4}, {"speed", 1}}}}}}});
  Json sun = Json::array({Json{{"type", "directional"}, {"direction", {0.4, -1, 0.2}}, {"angular_diameter_deg", 0}}});
  auto frames = [&](bool refit) {
    Scenario s = test::scenario("grazing_ground", Json::object(), sun,
                                Json{{"geometry", geometry}, {"frames", 3}, {"renderer", {{"debug", {{"blas_refit", refit}}}}}});
    Scene scene = buildScene(s);
    std::vector<FrameResult> out;
    for (uint32_t k = 0; k < 3; ++k) out.push_back(test::renderer().renderFrame(s, scene, k));
    return out;
  };
  const std::vector<FrameResult> refitted = frames(true), rebuilt = frames(false);
  EXPECT_EQ(refitted[2].counters.blasBuilt, 0u);
  EXPECT_GT(refitted[2].counters.blasRefit, 0u);
  EXPECT_GT(rebuilt[2].counters.blasBuilt, 0u);
  EXPECT_EQ(rebuilt[2].counters.blasRefit, 0u);
  // The same vertices give the same shadow whichever way their BLAS was made.
  EXPECT_EQ(refitted[2].depth, rebuilt[2].depth);
  EXPECT_EQ(refitted[2].lights.at(0).visibility, rebuilt[2].lights.at(0).visibility);
  test::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb
