// The visibility pass's packet sampler gives the bits shared::sampleLight gives: sincosf16 against the
// C library's sin and cos on every angle a sample can have, and sampleLight16 against the shared
// function for every light type over many points, normals and samples, with the sines and cosines
// from the pass's SampleTable; and the rotation classes spread pixels evenly.
#include "packet_sampling.h"
#include "sample_set.h"
#include "test_support.h"

#include "shadowbench/scene/shadow_light.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

namespace sb::reference::test {
namespace {

TEST(PacketSampling, SinCosMatchTheCLibraryOnEveryAngleASampleCanHave) {
  // sampleCone's angle is 2 pi times a unitFloat: k / 2^24 for k < 2^24. All of them.
  uint32_t wrong = 0, firstWrong = 0;
  for (uint32_t k0 = 0; k0 < (1u << 24); k0 += kPacketLanes) {
    float angle[kPacketLanes], s[kPacketLanes], c[kPacketLanes];
    for (uint32_t i = 0; i < kPacketLanes; ++i) angle[i] = (2.0f * shared::kPi) * shared::unitFloat((k0 + i) << 8);
    sincosf16(angle, s, c);
    for (uint32_t i = 0; i < kPacketLanes; ++i) {
      const bool same = std::bit_cast<uint32_t>(s[i]) == std::bit_cast<uint32_t>(std::sin(angle[i])) &&
                        std::bit_cast<uint32_t>(c[i]) == std::bit_cast<uint32_t>(std::cos(angle[i]));
      if (!same && wrong++ == 0) firstWrong = k0 + i;
    }
  }
  EXPECT_EQ(wrong, 0u) << "first at k = " << firstWrong;
}

void expectSameAsShared(const shared::ShadowLight& light, const char* what) {
  constexpr uint32_t kSamples = 43;  // a short last packet too
  const SampleTable table(kSamples, 0, light);
  uint32_t compared = 0, below = 0;
  for (uint32_t pixel = 0; pixel < 400; ++pixel) {
    // Points over a 40 m square and a little above the ground, normals spread over the upper hemisphere
    // and some below it, so the horizon rule is exercised too.
    const uint32_t h = shared::pcgHash(pixel * 7u + 1u);
    const glm::vec3 p(shared::unitFloat(h) * 40.0f - 20.0f, shared::unitFloat(shared::pcgHash(h)) * 2.0f,
                      shared::unitFloat(shared::pcgHash(h + 1u)) * 40.0f - 20.0f);
    const glm::vec3 n = glm::normalize(glm::vec3(shared::unitFloat(shared::pcgHash(h + 2u)) - 0.5f, 0.3f,
                                                 shared::unitFloat(shared::pcgHash(h + 3u)) - 0.5f) *
                                       (pixel % 10 == 0 ? -1.0f : 1.0f));
    const PixelRotation rotation = sampleRotation(pixel, 0, kSamples);
    const SampleRow row = table.row(rotation.rotationClass);
    for (uint32_t first = 0; first < kSamples; first += kPacketLanes) {
      const uint32_t lanes = std::min(kPacketLanes, kSamples - first);
      const PacketRays rays = sampleLight16(light, p, n, row, first);
      for (uint32_t i = 0; i < lanes; ++i) {
        // The table's pair is the pixel's rotated Sobol point.
        const glm::vec2 u = stratifiedSample(first + i, rotation.rotation);
        ASSERT_EQ(row.ux[first + i], u.x) << what << " pixel " << pixel;
        ASSERT_EQ(row.uy[first + i], u.y) << what << " pixel " << pixel;
        const shared::ShadowRay r = shared::sampleLight(light, p, n, u);
        ASSERT_EQ(std::bit_cast<uint32_t>(rays.dirX[i]), std::bit_cast<uint32_t>(r.direction.x)) << what << " pixel " << pixel;
        ASSERT_EQ(std::bit_cast<uint32_t>(rays.dirY[i]), std::bit_cast<uint32_t>(r.direction.y)) << what << " pixel " << pixel;
        ASSERT_EQ(std::bit_cast<uint32_t>(rays.dirZ[i]), std::bit_cast<uint32_t>(r.direction.z)) << what << " pixel " << pixel;
        ASSERT_EQ(std::bit_cast<uint32_t>(rays.tMax[i]), std::bit_cast<uint32_t>(r.tMax)) << what << " pixel " << pixel;
        ++compared;
        below += r.tMax < 0.0f;
      }
    }
  }
  // Both sides of the horizon rule are compared.
  EXPECT_GT(below, 0u) << what << ": no sample below the horizon";
  EXPECT_LT(below, compared) << what << ": every sample below the horizon";
}

TEST(PacketSampling, SixteenSamplesAreTheSharedFunctionsToTheBit) {
  for (float diameter : {0.0f, 0.53f, 8.0f, 30.0f}) {
    expectSameAsShared(toShadowLight(directional({0.3f, -1.0f, 0.2f}, diameter)), "directional");
  }
  for (float radius : {0.0f, 0.5f, 3.0f}) expectSameAsShared(toShadowLight(sphere({1.0f, 6.0f, 2.0f}, radius)), "point");
  // A sphere around some of the points: they take the inside rule (one ray of length 0).
  expectSameAsShared(toShadowLight(sphere({0.0f, 0.5f, 0.0f}, 4.0f)), "point around the points");
  Light spot = sphere({-2.0f, 5.0f, 1.0f}, 0.3f);
  spot.type = LightType::Spot;
  spot.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.0f));
  spot.outerConeDeg = 60.0f;
  expectSameAsShared(toShadowLight(spot), "spot");
  expectSameAsShared(toShadowLight(rect({0.0f, 5.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {2.0f, 1.0f})), "rect");
}

TEST(PacketSampling, RotationClassesAreSpreadOverPixelsAndLights) {
  // 64 samples: 1024 classes. Over 2^16 pixels each class should hold about 64 of them.
  EXPECT_EQ(rotationClasses(64), 1024u);
  EXPECT_EQ(rotationClasses(1024), 128u);
  EXPECT_EQ(rotationClasses(1u << 22), 16u);
  std::vector<uint32_t> count(1024, 0);
  uint32_t sameAsNeighbour = 0, sameAcrossLights = 0;
  for (uint32_t pixel = 0; pixel < (1u << 16); ++pixel) {
    const PixelRotation r = sampleRotation(pixel, 0, 64);
    ++count[r.rotationClass];
    sameAsNeighbour += r.rotation == sampleRotation(pixel + 1, 0, 64).rotation;
    sameAcrossLights += r.rotation == sampleRotation(pixel, 1, 64).rotation;
  }
  const auto [least, most] = std::minmax_element(count.begin(), count.end());
  EXPECT_GT(*least, 30u);
  EXPECT_LT(*most, 110u);
  // About 1 in 1024 by chance.
  EXPECT_LT(sameAsNeighbour, 200u);
  EXPECT_LT(sameAcrossLights, 200u);
}

}  // namespace
}  // namespace sb::reference::test
