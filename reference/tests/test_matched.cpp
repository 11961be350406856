// Matched mode: the renderer's G-buffer in, its origins (shared::offsetRayOrigin with its
// normal_offset) for the shadow rays, the G-buffer passed through, and a cache key that follows every
// byte of the G-buffer.
#include "test_support.h"

#include "shadowbench/reference/reference_cache.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace sb::reference::test {
namespace {

// straight_edge_blocker (ground y = 0, blocker y = 1 over x <= 0, |z| <= 5) under a hard sun straight
// down; the G-buffer is made by hand, 4 x 1 pixels.
Scenario matchedScenario(float normalOffset) {
  Scenario s = scenarioWith({procedural("straight_edge_blocker")}, {directional({0, -1, 0}, 0.0f)},
                            topDownCamera(0.0f, 0.0f, 10.0f, 30.0f), 4, 1, 16);
  s.reference.mode = ReferenceMode::Matched;
  s.renderer.normalOffset = normalOffset;
  return s;
}

MatchedGBuffer handMade() {
  MatchedGBuffer g;
  g.width = 4;
  g.height = 1;
  g.coverage = {1, 1, 1, 0};
  g.depth = {0.25f, 0.5f, 0.75f, 1.0f};
  g.position = {{-5, 0, 0},        // under the blocker
                {5, 0, 0},         // in the open
                {5, -0.005f, 0},   // 5 mm below the ground, as a far-off depth buffer may put it
                {0, 0, 0}};        // background
  g.normal = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, 0}};
  return g;
}

TEST(Matched, EachModeRefusesTheOther) {
  const Scenario matched = matchedScenario(0.01f);
  EXPECT_THROW(ReferenceRenderer(matched).render(0), std::runtime_error);
  Scenario independent = matched;
  independent.reference.mode = ReferenceMode::Independent;
  EXPECT_THROW(ReferenceRenderer(independent).renderMatched(0, handMade()), std::runtime_error);
  MatchedGBuffer small = handMade();
  small.width = 2;
  EXPECT_THROW(ReferenceRenderer(matched).renderMatched(0, small), std::invalid_argument);
}

TEST(Matched, ShadowRaysStartWhereTheRenderersDo) {
  // With a 1 cm offset the point 5 mm below the ground starts above it and is lit; with 1 mm it
  // starts below the ground, which blocks it. The reference's own offset (256 ulps) would block both.
  const ReferenceFrame wide = ReferenceRenderer(matchedScenario(0.01f)).renderMatched(0, handMade());
  EXPECT_EQ(wide.lights[0].visibility, (std::vector<float>{0, 1, 1, 0}));
  const ReferenceFrame narrow = ReferenceRenderer(matchedScenario(0.001f)).renderMatched(0, handMade());
  EXPECT_EQ(narrow.lights[0].visibility, (std::vector<float>{0, 1, 0, 0}));
  // hitT: from the origin 1 cm above the ground to the blocker at y = 1 (the ray is exactly vertical).
  EXPECT_FLOAT_EQ(wide.lights[0].hitT[0], 0.99f);
  EXPECT_EQ(wide.lights[0].hitT[1], kNoBlocker);
}

TEST(Matched, TheGBufferPassesThrough) {
  const MatchedGBuffer g = handMade();
  const ReferenceFrame f = ReferenceRenderer(matchedScenario(0.01f)).renderMatched(0, g);
  EXPECT_EQ(f.coverage, g.coverage);
  EXPECT_EQ(f.depth, g.depth);
  EXPECT_EQ(f.position, g.position);
  EXPECT_EQ(f.normal, g.normal);
}

TEST(Matched, TheCacheKeyFollowsEveryByteOfTheGBuffer) {
  const Scenario s = matchedScenario(0.01f);
  const MatchedGBuffer g = handMade();
  const std::string key = matchedReferenceKey(s, 0, g);
  EXPECT_EQ(matchedReferenceKey(s, 0, g), key);
  EXPECT_NE(matchedReferenceKey(s, 1, g), key);
  EXPECT_NE(matchedReferenceKey(matchedScenario(0.001f), 0, g), key);
  MatchedGBuffer moved = g;
  moved.position[1].x = std::nextafter(moved.position[1].x, 6.0f);  // one ulp
  EXPECT_NE(matchedReferenceKey(s, 0, moved), key);
  MatchedGBuffer turned = g;
  turned.normal[0].z = std::nextafter(0.0f, 1.0f);
  EXPECT_NE(matchedReferenceKey(s, 0, turned), key);
  MatchedGBuffer deeper = g;
  deeper.depth[2] = std::nextafter(deeper.depth[2], 1.0f);
  EXPECT_NE(matchedReferenceKey(s, 0, deeper), key);
}

TEST(Matched, TheCacheStoresOneEntryPerFrameAndGBuffer) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sb-matched-cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const ReferenceCache cache(dir);
  const Scenario s = matchedScenario(0.01f);
  const CacheEntry first = cache.getMatched(s, 0, handMade());
  EXPECT_FALSE(first.fromCache);
  ASSERT_EQ(first.frames.size(), 1u);
  EXPECT_EQ(first.frames[0].frame, 0u);
  EXPECT_TRUE(cache.getMatched(s, 0, handMade()).fromCache);
  MatchedGBuffer other = handMade();
  other.position[0].x = -4.0f;
  EXPECT_FALSE(cache.getMatched(s, 0, other).fromCache);
  // The independent entry point cannot answer a matched scenario: it has no G-buffer.
  EXPECT_THROW(cache.get(s), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(Matched, AKeptRendererServesLaterFramesWithTheSameResult) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sb-matched-kept-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const ReferenceCache cache(dir);
  const Scenario s = matchedScenario(0.01f);
  std::unique_ptr<ReferenceRenderer> kept;
  EXPECT_FALSE(cache.getMatched(s, 0, handMade(), kept).fromCache);
  ASSERT_TRUE(kept);
  const ReferenceRenderer* made = kept.get();
  MatchedGBuffer other = handMade();
  other.position[0].x = -4.0f;
  const CacheEntry second = cache.getMatched(s, 0, other, kept);
  EXPECT_FALSE(second.fromCache);
  EXPECT_EQ(kept.get(), made) << "the second frame should reuse the first's scene";
  // Byte for byte what a renderer of its own gives.
  const ReferenceFrame fresh = ReferenceRenderer(s).renderMatched(0, other);
  const ReferenceFrame reused = kept->renderMatched(0, other);
  EXPECT_EQ(fresh.lights.at(0).visibility, reused.lights.at(0).visibility);
  EXPECT_EQ(fresh.lights.at(0).stdError, reused.lights.at(0).stdError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sb::reference::test
