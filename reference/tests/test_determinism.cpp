// The reference is bit-identical between runs and between thread counts, translucent and alpha
// filters included, and renders only the frames a scenario asks for.
#include "test_support.h"

#include "shadowbench/reference/frame_image.h"

#include <gtest/gtest.h>

#include <cstring>

namespace sb::reference::test {
namespace {

Scenario mixedScenario() {
  // A soft sun through translucent panes, foliage cards and a fence: every filter path.
  GeometrySpec panes = procedural("translucent_panes", {{"hole", 1}});
  GeometrySpec fence = procedural("fence_and_foliage");
  fence.transform.translation = {0.0f, 0.0f, 6.0f};
  Scenario s = scenarioWith({panes, fence}, {directional({0.3f, -1.0f, 0.2f}, 8.0f), sphere({1, 5, 3}, 0.5f)},
                            {}, 48, 32, 48);
  s.camera.keys.push_back({0.0, CameraPose{{0, 8, 14}, {0, 0, 2}, {0, 1, 0}, 60.0f}});
  return s;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void expectIdentical(const ReferenceFrame& a, const ReferenceFrame& b) {
  const ChannelImage x = toChannelImage(a), y = toChannelImage(b);
  ASSERT_EQ(x.names, y.names);
  for (size_t c = 0; c < x.names.size(); ++c) EXPECT_TRUE(sameBits(x.channels[c], y.channels[c])) << x.names[c];
  EXPECT_EQ(a.lights[0].meanStdError, b.lights[0].meanStdError);
}

TEST(Determinism, TwoRendersAreBitIdentical) {
  const Scenario s = mixedScenario();
  const ReferenceFrame a = ReferenceRenderer(s).render(0);
  const ReferenceFrame b = ReferenceRenderer(s).render(0);
  expectIdentical(a, b);
  // The view is not trivial: shadowed, partly lit and lit pixels.
  int partial = 0;
  for (float v : a.lights[0].visibility) partial += v > 0.0f && v < 1.0f;
  EXPECT_GT(partial, 20);
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
  const Scenario s = mixedScenario();
  // Separate renderers, so the Embree scene is built under each thread count too.
  expectIdentical(ReferenceRenderer(s).render(0, {.threads = 1}), ReferenceRenderer(s).render(0, {.threads = 2}));
}

TEST(Frames, OnlyTheListedFramesOrAll) {
  Scenario s = mixedScenario();
  s.frames = 5;
  EXPECT_EQ(referenceFrames(s), (std::vector<uint32_t>{0, 1, 2, 3, 4}));
  s.reference.frames = {1, 3};
  EXPECT_EQ(referenceFrames(s), (std::vector<uint32_t>{1, 3}));
}

// The frame index reaches neither the samples nor the scene of a still view. (This once failed in a
// build tree whose reference_renderer.cpp.o had been compiled from a source edited while the compiler
// ran: it passed a ShadowSettings that still carried the frame index where shadow_pass.cpp.o, rebuilt,
// read the light index, so each frame rotated the samples differently.)
TEST(Frames, AStillViewGivesTheSameReferenceEveryFrame) {
  Scenario s = mixedScenario();
  s.frames = 3;
  ReferenceRenderer renderer(s);
  const ReferenceFrame f0 = renderer.render(0);
  const ReferenceFrame f2 = renderer.render(2);
  expectIdentical(f0, f2);
}

TEST(Frames, AnAnimatedSceneIsTracedAtEachFramesTime) {
  // A hard sun, so V does not depend on the samples: frame 1 (t = 1 s) of a blocker
  // moving 1 m along x equals a still blocker placed 1 m along x.
  GeometrySpec moving = procedural("straight_edge_blocker");
  Transform shifted;
  shifted.translation = {1.0f, 0.0f, 0.0f};
  moving.animation.rigid = {{0.0, Transform{}}, {1.0, shifted}};
  Scenario animated = scenarioWith({moving}, {directional({0.5f, -1.0f, 0.0f}, 0.0f)}, topDownCamera(1.5f, 0.0f, 6.0f, 30.0f),
                                   32, 32, 4);
  animated.frames = 2;
  animated.frameRate = 1.0;
  GeometrySpec still = procedural("straight_edge_blocker");
  still.transform = shifted;
  Scenario placed = animated;
  placed.geometry = {still};
  ReferenceRenderer renderer(animated);
  const ReferenceFrame f0 = renderer.render(0), f1 = renderer.render(1);
  const ReferenceFrame expected = ReferenceRenderer(placed).render(0);
  EXPECT_TRUE(sameBits(f1.lights[0].visibility, expected.lights[0].visibility));
  EXPECT_FALSE(sameBits(f0.lights[0].visibility, f1.lights[0].visibility));
  EXPECT_EQ(f1.time, 1.0);
}

TEST(Channels, TheExrHoldsEveryNamedChannel) {
  Scenario s = mixedScenario();
  s.width = 8;
  s.height = 4;
  const ChannelImage image = toChannelImage(ReferenceRenderer(s).render(0));
  EXPECT_EQ(image.names, (std::vector<std::string>{"V.0", "V_stderr.0", "hitT.0", "culled.0", "V.1", "V_stderr.1", "hitT.1", "culled.1",
                                                   "coverage", "depth", "N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z"}));
  for (const auto& c : image.channels) EXPECT_EQ(c.size(), 32u);
}

TEST(Camera, DepthAndNormalsFollowTheDocumentedConventions) {
  // Straight down at the ground from 10 m: NDC depth of a point at view distance d is
  // f (d - n) / (d (f - n)) (Vulkan, depth 0..1), and the normal faces the camera.
  Scenario s = scenarioWith({procedural("ground_with_pillars", {{"pillars", 1}, {"pillar_height", 0.1}})},
                            {directional({0, -1, 0}, 0.0f)}, topDownCamera(3.0f, 3.0f, 10.0f, 30.0f), 16, 16, 1);
  const ReferenceFrame f = ReferenceRenderer(s).render(0);
  const double n = s.camera.nearZ, far = s.camera.farZ;
  for (size_t i = 0; i < f.coverage.size(); ++i) {
    ASSERT_EQ(f.coverage[i], 1.0f);
    EXPECT_EQ(f.normal[i], glm::vec3(0, 1, 0));
    const double d = 10.0;  // view-space depth, the same across the image for a plane facing the camera
    EXPECT_NEAR(f.depth[i], far * (d - n) / (d * (far - n)), 1e-6);
  }
  // Pixel (x, y) looks through its centre: x to +x, y (down the image) to +z.
  const glm::vec3 first = f.position[0], last = f.position[f.position.size() - 1];
  const double halfWidth = 10.0 * std::tan(glm::radians(15.0)) * (1.0 - 1.0 / 16.0);
  EXPECT_NEAR(first.x, 3.0 - halfWidth, 1e-4);
  EXPECT_NEAR(first.z, 3.0 - halfWidth, 1e-4);
  EXPECT_NEAR(last.x, 3.0 + halfWidth, 1e-4);
  EXPECT_NEAR(last.z, 3.0 + halfWidth, 1e-4);
}

}  // namespace
}  // namespace sb::reference::test
