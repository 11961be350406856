// Per-pass timestamps: every pass of the frame graph that runs is timed, on the GPU.
#include "test_scenes.h"

namespace sb {
namespace {

using test::Json;

TEST(Timing, EveryPassIsTimed) {
  Scenario s = test::scenario("straight_edge_blocker", Json{{"edge_x", 0.25}}, test::hardSunDown());
  s.renderer.depthMode = DepthMode::Unjittered;
  s.jitter = JitterSequence::Halton23;  // the non-jittered G-buffer pass runs only under jitter
  Scene scene = buildScene(s);
  FrameResult first = test::renderer().renderFrame(s, scene, 0);
  EXPECT_TRUE(first.passMs.count("blas")) << "a new scene builds its BLASes";
  EXPECT_GT(first.counters.blasBuilt, 0u);
  EXPECT_GT(first.counters.blasBytes, 0u);
  EXPECT_GT(first.counters.tlasBytes, 0u);
  FrameResult plain = test::renderer().renderFrame(s, scene, 0);
  EXPECT_FALSE(plain.passMs.count("blas")) << "static BLASes are reused, not rebuilt";
  for (const char* pass : {"tlas", "gbuffer", "gbuffer_unjittered", "shadows"}) {
    ASSERT_TRUE(plain.passMs.count(pass)) << pass;
    EXPECT_GT(plain.passMs[pass], 0.0) << pass;
    EXPECT_LT(plain.passMs[pass], 5000.0) << pass;
  }
  test::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb
