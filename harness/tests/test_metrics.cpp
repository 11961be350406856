// Image and temporal metrics and region masks on hand-made images with known answers.
#include "shadowbench/harness/image_metrics.h"
#include "shadowbench/harness/temporal_metrics.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

constexpr uint32_t W = 32, H = 32;
constexpr size_t N = static_cast<size_t>(W) * H;

RegionMask all() {
  std::vector<float> ones(N, 1.0f);
  return regionMask(Region::All, ones, ones, ones, W, H);
}

TEST(ImageMetrics, IdenticalImagesHaveZeroErrorAndNullPsnrWithAReason) {
  std::vector<float> a(N, 0.5f);
  MetricMap m = imageMetrics(a, a, all(), W, H);
  EXPECT_EQ(*m["rmse"].value, 0.0);
  EXPECT_EQ(*m["max_abs_error"].value, 0.0);
  EXPECT_FALSE(m["psnr"].value);
  EXPECT_NE(m["psnr"].note.find("identical"), std::string::npos);
}

TEST(ImageMetrics, UniformErrorGivesClosedForms) {
  std::vector<float> ref(N, 0.25f), test(N, 0.35f);
  MetricMap m = imageMetrics(test, ref, all(), W, H);
  EXPECT_NEAR(*m["rmse"].value, 0.1, 1e-6);
  EXPECT_NEAR(*m["psnr"].value, 20.0, 1e-4);  // 10 log10(1 / 0.01)
  EXPECT_NEAR(*m["mean_abs_error"].value, 0.1, 1e-6);
  EXPECT_NEAR(*m["max_abs_error"].value, 0.1, 1e-6);
  EXPECT_EQ(*m["over_tolerance_share"].value, 1.0);
  EXPECT_NEAR(*m["worst_tile_rmse"].value, 0.1, 1e-6);
}

TEST(ImageMetrics, WorstTileFindsALocalError) {
  std::vector<float> ref(N, 0.0f), test(N, 0.0f);
  for (uint32_t y = 16; y < 32; ++y)
    for (uint32_t x = 0; x < 16; ++x) test[y * W + x] = 0.5f;  // one 16x16 tile of four
  MetricMap m = imageMetrics(test, ref, all(), W, H);
  EXPECT_NEAR(*m["worst_tile_rmse"].value, 0.5, 1e-6);
  EXPECT_NEAR(*m["rmse"].value, 0.25, 1e-6);  // sqrt(0.25 / 4)
  EXPECT_NEAR(*m["over_tolerance_share"].value, 0.25, 1e-9);
}

TEST(ImageMetrics, SmallRegionGivesNullsNotNumbers) {
  std::vector<float> v(N, 1.0f), coverage(N, 0.0f), depth(N, 1.0f);
  for (size_t i = 0; i < 63; ++i) coverage[i] = 1.0f;
  RegionMask m = regionMask(Region::All, v, coverage, depth, W, H);
  EXPECT_EQ(m.count, 63u);
  MetricMap metrics = imageMetrics(v, v, m, W, H);
  for (const auto& [name, value] : metrics) {
    EXPECT_FALSE(value.value) << name;
    EXPECT_NE(value.note.find("fewer than 64"), std::string::npos) << name;
  }
}

TEST(Regions, LitUmbraPenumbraFromTheReferenceAndBackgroundExcluded) {
  std::vector<float> v(N), coverage(N, 1.0f), depth(N, 5.0f);
  for (size_t i = 0; i < N; ++i) v[i] = i < 400 ? 1.0f : i < 700 ? 0.0f : 0.5f;
  coverage[0] = 0.0f;  // background
  EXPECT_EQ(regionMask(Region::Lit, v, coverage, depth, W, H).count, 399u);
  EXPECT_EQ(regionMask(Region::Umbra, v, coverage, depth, W, H).count, 300u);
  EXPECT_EQ(regionMask(Region::Penumbra, v, coverage, depth, W, H).count, N - 700);
  EXPECT_EQ(regionMask(Region::All, v, coverage, depth, W, H).count, N - 1);
}

TEST(Regions, DepthEdgeBandFollowsADepthStep) {
  std::vector<float> v(N, 1.0f), coverage(N, 1.0f), depth(N, 5.0f);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 16; x < W; ++x) depth[y * W + x] = 9.0f;  // a vertical step between x = 15 and 16
  RegionOptions o;
  o.depthEdgeBand = 2;
  RegionMask m = regionMask(Region::DepthEdge, v, coverage, depth, W, H, o);
  // Columns 15 and 16 are the edge; the band adds 2 on each side: columns 13..18.
  EXPECT_EQ(m.count, 6u * H);
  EXPECT_TRUE(m.inside[5 * W + 13]);
  EXPECT_FALSE(m.inside[5 * W + 12]);
  EXPECT_TRUE(m.inside[5 * W + 18]);
  EXPECT_FALSE(m.inside[5 * W + 19]);
}

// Contact: shadowed pixels whose nearest blocker is within the distance; lit ones never, whatever
// their hitT, and none at all without the reference's hitT.
TEST(Regions, ContactIsTheShadowWithANearBlocker) {
  std::vector<float> v(N), coverage(N, 1.0f), depth(N, 5.0f), hitT(N);
  for (size_t i = 0; i < N; ++i) {
    v[i] = i < 300 ? 1.0f : i < 600 ? 0.0f : 0.5f;
    hitT[i] = i % 2 == 0 ? 0.1f : 3.0f;  // every other pixel's blocker is near
  }
  hitT[0] = 0.01f;  // lit with a near hitT: no shadow, no contact
  RegionOptions o;
  EXPECT_EQ(regionMask(Region::Contact, v, coverage, depth, W, H, o, nullptr, &hitT).count, (N - 300) / 2);
  o.contactDistance = 5.0f;
  EXPECT_EQ(regionMask(Region::Contact, v, coverage, depth, W, H, o, nullptr, &hitT).count, N - 300);
  EXPECT_EQ(regionMask(Region::Contact, v, coverage, depth, W, H, o).count, 0u);
}

TEST(Regions, DepthEdgesAreFoundInNdcDepthOfTheCamera) {
  // A surface at 10 m beside one at 12 m, written as the renderers write depth: Vulkan NDC of a
  // 5 cm .. 1000 m projection, where the two differ by about 0.02%.
  const float n = 0.05f, f = 1000.0f;
  auto ndc = [&](float z) { return f * (z - n) / (z * (f - n)); };
  std::vector<float> v(N, 1.0f), coverage(N, 1.0f), depth(N, ndc(10.0f));
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 16; x < W; ++x) depth[y * W + x] = ndc(12.0f);
  RegionOptions o;
  o.depthEdgeBand = 2;
  // Read as distances, the step is far below 5%: no edge.
  EXPECT_EQ(regionMask(Region::DepthEdge, v, coverage, depth, W, H, o).count, 0u);
  o.nearZ = n;
  o.farZ = f;
  EXPECT_EQ(regionMask(Region::DepthEdge, v, coverage, depth, W, H, o).count, 6u * H);
}

TEST(TemporalMetrics, StillFramesHaveNoFlicker) {
  std::vector<std::vector<float>> frames(8, std::vector<float>(N, 0.3f));
  TemporalStats s = temporalStats(frames, all());
  EXPECT_EQ(*s.stdMean.value, 0.0);
  EXPECT_EQ(*s.changeMean.value, 0.0);
}

TEST(TemporalMetrics, AlternatingPixelsGiveKnownFlickerAndExcess) {
  std::vector<std::vector<float>> frames(8, std::vector<float>(N, 0.0f));
  for (size_t f = 0; f < 8; f += 2) std::fill(frames[f].begin(), frames[f].begin() + N / 2, 1.0f);
  TemporalStats r = temporalStats(frames, all());
  EXPECT_NEAR(*r.stdMean.value, 0.25, 1e-9);   // half the pixels alternate 0/1 (std 0.5), half are still
  EXPECT_NEAR(*r.stdP99.value, 0.5, 1e-9);
  EXPECT_NEAR(*r.changeMean.value, 0.5, 1e-9);
  EXPECT_EQ(r.stdPerPixel[0], 0.5f);
  std::vector<std::vector<float>> still(8, std::vector<float>(N, 0.0f));
  MetricMap m = temporalMetrics(r, temporalStats(still, all()));
  EXPECT_NEAR(*m["temporal_std_excess"].value, 0.25, 1e-9);
}

TEST(TemporalMetrics, OneFrameIsNullWithAReason) {
  TemporalStats s = temporalStats({std::vector<float>(N, 0.0f)}, all());
  EXPECT_FALSE(s.stdMean.value);
  EXPECT_NE(s.stdMean.note.find("two frames"), std::string::npos);
}

TEST(MetricValue, NonFiniteBecomesNull) {
  EXPECT_FALSE(MetricValue::of(std::nan("")).value);
  EXPECT_FALSE(MetricValue::of(1.0 / 0.0).value);
  EXPECT_EQ(*MetricValue::of(2.5).value, 2.5);
}

}  // namespace
}  // namespace sb
