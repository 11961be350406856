// Depth modes (the talk's TAA-jitter problem): with Halton jitter on a still camera over flat ground,
// positions rebuilt from the jittered depth move between frames; from an extra non-jittered depth pass
// (unjittered) or from depth rebuilt with its screen-space derivatives (reconstructed) they do not.
#include "test_scenes.h"

#include <cmath>

namespace sb {
namespace {

using test::Json;

// Largest movement of the rebuilt world position over 4 jittered frames, over pixels covered in every
// frame whose 3x3 neighbourhood is covered too (silhouette pixels excluded).
float maxMovement(DepthMode mode, float* meanOut) {
  Scenario s = test::scenario("translucent_panes", Json{{"layers", 0}}, test::hardSunDown(),
                              Json{{"camera", {{"eye", {0, 2, 6}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}},
                                   {"jitter", {{"sequence", "halton23"}, {"length", 8}}},
                                   {"frames", 4}});
  s.renderer.depthMode = mode;
  Scene scene = buildScene(s);
  std::vector<FrameResult> frames;
  for (uint32_t k = 0; k < 4; ++k) frames.push_back(test::renderer().renderFrame(s, scene, k));
  const FrameResult& f0 = frames[0];
  float worst = 0.0f;
  double sum = 0.0;
  size_t n = 0;
  for (int y = 1; y + 1 < static_cast<int>(f0.height); ++y) {
    for (int x = 1; x + 1 < static_cast<int>(f0.width); ++x) {
      bool inside = true;
      for (const FrameResult& f : frames) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) inside = inside && f.coverage[test::pixelIndex(f, x + dx, y + dy)] > 0.0f;
        }
      }
      if (!inside) continue;
      size_t p = test::pixelIndex(f0, x, y);
      for (size_t k = 1; k < frames.size(); ++k) {
        float d = glm::length(frames[k].position[p] - f0.position[p]);
        worst = std::max(worst, d);
        sum += d;
        ++n;
      }
    }
  }
  EXPECT_GT(n, 1000u);
  *meanOut = n ? static_cast<float>(sum / n) : 0.0f;
  return worst;
}

TEST(DepthModes, JitteredOriginsMove) {
  float mean = 0.0f;
  float worst = maxMovement(DepthMode::Jittered, &mean);
  EXPECT_GT(mean, 5e-3f) << "worst " << worst;
  test::expectNoValidationMessages();
}

TEST(DepthModes, UnjitteredOriginsStayStill) {
  float mean = 0.0f;
  float worst = maxMovement(DepthMode::Unjittered, &mean);
  EXPECT_EQ(worst, 0.0f) << "mean " << mean;
  test::expectNoValidationMessages();
}

TEST(DepthModes, ReconstructedOriginsStayStill) {
  float mean = 0.0f;
  float worst = maxMovement(DepthMode::Reconstructed, &mean);
  // Exact inside a primitive up to float rounding of the derivatives: far below the jitter's movement.
  EXPECT_LT(worst, 2e-3f) << "mean " << mean;
  EXPECT_LT(mean, 2e-4f) << "worst " << worst;
  test::expectNoValidationMessages();
}

// Without jitter the raster's depth is the non-jittered one: the unjittered mode draws the G-buffer
// once and traces, bit for bit, the rays a second, non-jittered G-buffer pass would give it (which
// is what the jittered mode's single pass gives too, with a camera jittered by nothing).
TEST(DepthModes, WithoutJitterTheRastersDepthIsTheNonJitteredOne) {
  Scenario s = test::scenario("translucent_panes", Json{{"layers", 0}}, test::hardSunDown(),
                              Json{{"camera", {{"eye", {0, 2, 6}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}}, {"frames", 2}});
  Scene scene = buildScene(s);
  s.renderer.depthMode = DepthMode::Unjittered;
  const FrameResult once = test::renderer().renderFrame(s, scene, 1);
  EXPECT_FALSE(once.passMs.count("gbuffer_unjittered")) << "no jitter: the G-buffer is drawn once";
  s.renderer.depthMode = DepthMode::Jittered;
  const FrameResult single = test::renderer().renderFrame(s, scene, 1);
  ASSERT_EQ(once.lights.size(), 1u);
  EXPECT_EQ(once.lights[0].visibility, single.lights[0].visibility);
  EXPECT_EQ(once.lights[0].hitT, single.lights[0].hitT);
  EXPECT_EQ(once.depth, single.depth);
  EXPECT_EQ(once.motion, single.motion);
  ASSERT_EQ(once.position.size(), single.position.size());
  for (size_t i = 0; i < once.position.size(); ++i) ASSERT_EQ(once.position[i], single.position[i]) << i;
  s.renderer.depthMode = DepthMode::Unjittered;
  s.jitter = JitterSequence::Halton23;
  EXPECT_TRUE(test::renderer().renderFrame(s, scene, 1).passMs.count("gbuffer_unjittered")) << "under jitter it is drawn again";
  test::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb

namespace sb {
namespace {

// Motion vectors: with a moving camera over still ground, a pixel's motion is its centre minus where
// its surface point projected with last frame's camera.
TEST(MotionVectors, MatchTheCamerasProjection) {
  // null removes the base scenario's still pose (RFC 7386), leaving the path.
  Json camera = {{"eye", nullptr}, {"target", nullptr}, {"fov_y_deg", nullptr},
                 {"path", Json::array({Json{{"t", 0}, {"eye", {0, 2, 6}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}},
                                       Json{{"t", 1}, {"eye", {1, 2.5, 6}}, {"target", {0.5, 0, 0}}, {"fov_y_deg", 60}}})}};
  Scenario s = test::scenario("translucent_panes", Json{{"layers", 0}}, test::hardSunDown(), Json{{"camera", camera}, {"frames", 4}});
  ASSERT_TRUE(s.camera.moving());
  s.renderer.depthMode = DepthMode::Unjittered;
  Scene scene = buildScene(s);
  FrameResult f = test::renderer().renderFrame(s, scene, 2);
  CameraPose prev = s.camera.at(s.timeOfFrame(1));
  float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  glm::mat4 prevClip = clipFromView(prev, aspect, s.camera.nearZ, s.camera.farZ) * viewFromWorld(prev);
  size_t checked = 0;
  float worst = 0.0f;
  for (int y = 1; y + 1 < static_cast<int>(f.height); ++y) {
    for (int x = 1; x + 1 < static_cast<int>(f.width); ++x) {
      size_t p = test::pixelIndex(f, x, y);
      if (f.coverage[p] == 0.0f) continue;
      glm::vec4 c = prevClip * glm::vec4(f.position[p], 1.0f);
      glm::vec2 before = (glm::vec2(c) / c.w * 0.5f + 0.5f) * glm::vec2(f.width, f.height);
      glm::vec2 expected = glm::vec2(x + 0.5f, y + 0.5f) - before;
      worst = std::max(worst, glm::length(f.motion[p] - expected));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, 0.02f);
  test::expectNoValidationMessages();
}

}  // namespace
}  // namespace sb
