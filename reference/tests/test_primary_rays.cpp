// The reference's primary rays are camera-relative, like the renderer's raster: a camera moved 2^16 m
// from the origin gives every pixel the same direction, bit for bit, as at the origin, from the eye
// itself, and the directions are the pinhole camera's. Rays built from a clip-from-world matrix in
// float carried the eye's translation, and their directions moved by about 1e-4 there.
#include "primary_rays.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace sb::reference::test {
namespace {

CameraView cameraAt(glm::vec3 offset) {
  return {CameraPose{offset + glm::vec3(6, 3, 9), offset + glm::vec3(0, 0.5f, 0), {0, 1, 0}, 50.0f}, 0.05f, 500.0f};
}

bool sameBits(glm::vec3 a, glm::vec3 b) {
  return std::bit_cast<uint32_t>(a.x) == std::bit_cast<uint32_t>(b.x) && std::bit_cast<uint32_t>(a.y) == std::bit_cast<uint32_t>(b.y) &&
         std::bit_cast<uint32_t>(a.z) == std::bit_cast<uint32_t>(b.z);
}

TEST(PrimaryRays, FarFromTheOriginEveryPixelHasTheSameDirection) {
  constexpr uint32_t kWidth = 96, kHeight = 64;
  const PrimaryCamera home(cameraAt({0, 0, 0}), kWidth, kHeight);
  const glm::vec3 offset(65536.0f, 0.0f, -65536.0f);
  const CameraView farView = cameraAt(offset);
  const PrimaryCamera far(farView, kWidth, kHeight);
  uint32_t differ = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const PrimaryRay a = home.ray(x, y), b = far.ray(x, y);
      differ += !sameBits(a.direction, b.direction) || a.tNear != b.tNear || a.tFar != b.tFar;
      ASSERT_TRUE(sameBits(b.origin, farView.pose.eye));
    }
  }
  EXPECT_EQ(differ, 0u);
  // A point in front of the camera has the same depth, give or take its own float spacing at 2^16.
  EXPECT_NEAR(home.depth({0, 0.5f, 0}), far.depth(offset + glm::vec3(0, 0.5f, 0)), 1e-7);
}

TEST(PrimaryRays, DirectionsAreThePinholeCamerasThroughPixelCentres) {
  constexpr uint32_t kWidth = 96, kHeight = 64;
  const CameraView view = cameraAt({0, 0, 0});
  const PrimaryCamera camera(view, kWidth, kHeight);
  // The camera's basis: forward, right, and up as Vulkan's image rows run downwards.
  const glm::dvec3 f = glm::normalize(glm::dvec3(view.pose.target) - glm::dvec3(view.pose.eye));
  const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(view.pose.up)));
  const glm::dvec3 u = glm::cross(r, f);
  const double t = std::tan(glm::radians(static_cast<double>(view.pose.fovYDeg)) / 2.0);
  const double aspect = static_cast<double>(kWidth) / kHeight;
  double worst = 0.0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const double sx = ((x + 0.5) / kWidth * 2.0 - 1.0) * t * aspect, sy = ((y + 0.5) / kHeight * 2.0 - 1.0) * t;
      const glm::dvec3 expected = glm::normalize(f + sx * r - sy * u);
      worst = std::max(worst, glm::length(glm::dvec3(camera.ray(x, y).direction) - expected));
    }
  }
  // The projection is the renderer's float matrix: its own rounding, about 1e-7, is what is left.
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace sb::reference::test
