// Soft shadows converge to the reference (issue 4's proof): for each light type (directional with an
// angular diameter, spot and point with a radius, rect) over an opaque, an alpha-tested and a
// translucent blocker, the renderer's V averaged over frames whose seeds change (seed with the frame
// index) tends to the Embree reference's V with the error of an unbiased Monte Carlo mean.
//
// What is checked, over the penumbra P (interior pixels whose reference samples disagree, with reference
// V in [0.05, 0.95] so that every pixel's mean has at least a few lit and blocked rays and its error is
// close to normal), with N frames (set A) and 4N further frames (set B), R rays a frame:
// 1. Error falls as 1/sqrt(frames): RMSE_A / RMSE_B is 2 for an unbiased estimate, a little less
//    because the reference has its own (small) error D = mean stdError^2, so the expected ratio lies in
//    [sqrt((a + D) / (a / 4 + D)), 2] with a = mean over P of a frame's variance / N. Each MSE is a mean
//    of |P| independent squared errors (tile_size is the image width, so no two pixels share a seed),
//    so its standard deviation is sqrt(sum (var_p + se_p^2)^2 (2 + k_p)) / |P|, with k_p = (1 - 6q) / (n q),
//    q = V(1 - V), the excess kurtosis of a mean of n 0/1 rays; the ratio's log must lie within 4 of its
//    standard deviations of that interval.
// 2. The means sit within their noise of the reference: sum over P of (mean - ref)^2 / (sigma_p^2 + se_p^2)
//    is at most |P| + 4 sqrt(sum (2 + k_p)) (a chi-square with |P| degrees of freedom, at 4 sigma), where
//    sigma_p^2 = V(1 - V) / (R frames) bounds the variance of the mean (a ray's value lies in [0, 1]
//    with mean V: equality for opaque and alpha-tested hits, an upper bound for translucent layers),
//    and stdError over-estimates the reference's error (its samples are stratified): both make the
//    test conservative, so a failure is a real bias.
// A renderer that sampled the light with another distribution, or counted layers differently,
// converges elsewhere: its error stops falling (ratio towards 1) and the chi-square grows with frames.
#include "proof_support.h"

#include <cmath>

namespace sb {
namespace {

using proof::Json;

constexpr uint32_t kFramesA = 16;   // N
constexpr uint32_t kRaysPerFrame = 4;
constexpr uint32_t kReferenceSamples = 4096;
constexpr double kSigmas = 4.0;

enum class Blocker { Opaque, AlphaTested, Translucent };
enum class Kind { Directional, Spot, Point, Rect };

struct BlockerScene {
  Json geometry, camera;
  glm::vec3 lightAt;   // the light's position (spot, point, rect)
  glm::vec3 lightDir;  // where it shines
};

BlockerScene blockerScene(Blocker b) {
  switch (b) {
    case Blocker::Opaque:  // a quad at y = 1 over x < 0; the camera, beside it, looks down at the edge's penumbra
      return {Json::array({Json{{"procedural", "straight_edge_blocker"}}}),
              {{"eye", {1.0, 0.9, 0}}, {"target", {-0.1, 0, 0}}, {"fov_y_deg", 45}},
              {0.5f, 3.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
    case Blocker::AlphaTested:  // the fence's lattice panel (alpha-tested) at z = 0, lit from +z
      return {Json::array({Json{{"procedural", "fence_and_foliage"}, {"params", {{"cards", 0}, {"fence_length", 4}}}}}),
              {{"eye", {0, 2.5, -3.0}}, {"target", {0, 0, -0.8}}, {"fov_y_deg", 50}},
              {0.0f, 3.0f, 2.5f}, {0.0f, -3.0f, -3.3f}};
    case Blocker::Translucent:  // two stacked panes with a hole each; translucent panes are not rastered
      return {Json::array({Json{{"procedural", "translucent_panes"},
                                {"params", {{"layers", 2}, {"hole", 1}, {"x_start", -2}, {"step", 1.5}, {"pane_half_depth", 1}}}}}),
              {{"eye", {-0.5, 4, 2.5}}, {"target", {-0.5, 0, 0}}, {"fov_y_deg", 50}},
              {-0.5f, 4.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
  }
  return {};
}

Json light(Kind k, const BlockerScene& s) {
  Json at = {s.lightAt.x, s.lightAt.y, s.lightAt.z};
  Json dir = {s.lightDir.x, s.lightDir.y, s.lightDir.z};
  switch (k) {
    case Kind::Directional: return {{"type", "directional"}, {"direction", dir}, {"angular_diameter_deg", 12}};
    // A cone narrow enough that part of the view is outside it (V = 0 by rule, no rays).
    case Kind::Spot: return {{"type", "spot"}, {"position", at}, {"direction", dir}, {"outer_cone_deg", 40}, {"radius", 0.3}};
    case Kind::Point: return {{"type", "point"}, {"position", at}, {"radius", 0.3}};
    case Kind::Rect: return {{"type", "rect"}, {"position", at}, {"direction", dir}, {"size", {0.6, 0.6}}};
  }
  return {};
}

std::string name(Blocker b) { return b == Blocker::Opaque ? "opaque" : b == Blocker::AlphaTested ? "alpha_tested" : "translucent"; }
std::string name(Kind k) {
  return k == Kind::Directional ? "directional" : k == Kind::Spot ? "spot" : k == Kind::Point ? "point" : "rect";
}

class Convergence : public ::testing::TestWithParam<std::tuple<Blocker, Kind>> {};

TEST_P(Convergence, ErrorFallsAsOneOverSqrtFramesAndMeansSitWithinTheirNoise) {
  auto [blocker, kind] = GetParam();
  BlockerScene su = blockerScene(blocker);
  Scenario s = proof::scenario(su.geometry, Json::array({light(kind, su)}), su.camera, Json{{"frames", 5 * kFramesA}, {"resolution", {96, 96}}});
  s.renderer.seedFrameIndex = true;
  s.renderer.tileSize = s.width;  // every pixel its own seed: independent pixel errors
  s.renderer.raysPerPixel = kRaysPerFrame;
  // The reference starts its rays a few ulps off the surface (reference/src/shadow_pass.cpp); the
  // renderer's default 1 cm offset would move the penumbra of a light 3 m away by ~2.5 mm here, a bias
  // the statistics below see. 0.1 mm is still hundreds of float spacings at these coordinates.
  s.renderer.normalOffset = 1e-4f;
  Scene scene = buildScene(s);
  reference::ReferenceFrame ref = proof::referenceFrame(s, scene, kReferenceSamples);
  proof::PixelMoments a = proof::accumulate(s, scene, 0, kFramesA);
  proof::PixelMoments b = proof::accumulate(s, scene, kFramesA, 4 * kFramesA);
  FrameResult shape = proof::renderer().renderFrame(s, scene, 0);
  std::vector<uint8_t> interior = proof::interiorMask(shape, ref);
  const reference::LightBuffers& r = ref.lights.at(0);

  double mseA = 0, mseB = 0, varA = 0, varB = 0, refErr = 0, sdA = 0, sdB = 0, chiA = 0, chiB = 0;
  double chiVarA = 0, chiVarB = 0;
  size_t n = 0;
  for (size_t p = 0; p < interior.size(); ++p) {
    const double v = r.visibility[p];
    if (!interior[p] || r.stdError[p] <= 0.0f || v < 0.05 || v > 0.95) continue;
    ++n;
    const double se2 = static_cast<double>(r.stdError[p]) * r.stdError[p];
    const double q = v * (1.0 - v);
    const double kurtA = (1.0 - 6.0 * q) / (q * kRaysPerFrame * a.frames);
    const double kurtB = (1.0 - 6.0 * q) / (q * kRaysPerFrame * b.frames);
    const double eA = a.mean(p) - v, eB = b.mean(p) - v;
    // A frame's variance from all 5N frames (the two sets have the same distribution).
    const double frameVar = (a.variance(p) * (a.frames - 1) + b.variance(p) * (b.frames - 1)) / (a.frames + b.frames - 2);
    const double vA = frameVar / a.frames, vB = frameVar / b.frames;
    mseA += eA * eA;
    mseB += eB * eB;
    varA += vA;
    varB += vB;
    refErr += se2;
    sdA += (2.0 + kurtA) * (vA + se2) * (vA + se2);
    sdB += (2.0 + kurtB) * (vB + se2) * (vB + se2);
    chiVarA += 2.0 + kurtA;
    chiVarB += 2.0 + kurtB;
    const double bound = q / kRaysPerFrame;  // a frame's variance at most
    chiA += eA * eA / (bound / a.frames + se2);
    chiB += eB * eB / (bound / b.frames + se2);
  }
  std::printf("%s/%s: %zu penumbra pixels\n", name(blocker).c_str(), name(kind).c_str(), n);
  ASSERT_GE(n, 64u) << "too few penumbra pixels for statistics (docs/metrics.md: regions under 64 pixels are not computed)";
  mseA /= n, mseB /= n, varA /= n, varB /= n, refErr /= n;
  sdA = std::sqrt(sdA) / n, sdB = std::sqrt(sdB) / n;
  const double ratio = std::sqrt(mseA / mseB);
  const double lo = std::sqrt((varA + refErr) / (varB + refErr));
  const double sdLog = 0.5 * std::hypot(sdA / (varA + refErr), sdB / (varB + refErr));
  const double logRatio = std::log(ratio);
  const double chiLimitA = n + kSigmas * std::sqrt(chiVarA), chiLimitB = n + kSigmas * std::sqrt(chiVarB);
  std::string figures = "penumbra pixels " + std::to_string(n) + ", RMSE " + std::to_string(std::sqrt(mseA)) + " at " +
                        std::to_string(kFramesA) + " frames, " + std::to_string(std::sqrt(mseB)) + " at " +
                        std::to_string(4 * kFramesA) + ", ratio " + std::to_string(ratio) + " (expected " +
                        std::to_string(lo) + " .. 2, sd of log " + std::to_string(sdLog) + "), chi-square " +
                        std::to_string(chiA) + " / " + std::to_string(chiB) + " over limits " + std::to_string(chiLimitA) + " / " + std::to_string(chiLimitB);
  RecordProperty("figures", figures);
  std::printf("%s/%s: %s\n", name(blocker).c_str(), name(kind).c_str(), figures.c_str());
  EXPECT_GE(logRatio, std::log(lo) - kSigmas * sdLog) << figures;
  EXPECT_LE(logRatio, std::log(2.0) + kSigmas * sdLog) << figures;
  EXPECT_LE(chiA, chiLimitA) << "the " << kFramesA << "-frame means are farther from the reference than their noise: " << figures;
  EXPECT_LE(chiB, chiLimitB) << "the " << 4 * kFramesA << "-frame means are farther from the reference than their noise: " << figures;
  proof::expectNoValidationMessages();
}

INSTANTIATE_TEST_SUITE_P(LightsAndBlockers, Convergence,
                         ::testing::Combine(::testing::Values(Blocker::Opaque, Blocker::AlphaTested, Blocker::Translucent),
                                            ::testing::Values(Kind::Directional, Kind::Spot, Kind::Point, Kind::Rect)),
                         [](const auto& info) { return name(std::get<0>(info.param)) + "_" + name(std::get<1>(info.param)); });

}  // namespace
}  // namespace sb
