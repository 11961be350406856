#pragma once
// Independent mode's G-buffer: one primary ray through each pixel centre of the non-jittered camera
// (conventions in shadowbench/reference/reference.h).
#include "embree_scene.h"
#include "tiles.h"

#include "shadowbench/reference/reference.h"
#include "shadowbench/scene/camera.h"

#include <vector>

namespace sb::reference {

// The shading points of a frame, whichever mode made them: independent mode traces them here,
// matched mode takes the renderer's (the same struct, so the shadow pass reads either alike).
using GBuffer = MatchedGBuffer;

struct CameraView {
  CameraPose pose;
  float nearZ = 0.05f;
  float farZ = 1000.0f;
};

struct PrimaryRay {
  glm::vec3 origin, direction;  // direction of unit length
  float tNear, tFar;            // the near and far planes along it
};

// The rays through pixel centres, camera-relative as the renderer's raster is (docs/architecture.md):
// the renderer's float projection, the view's rotation alone, every product and inverse in double,
// and rays from the eye itself. A clip-from-world matrix in float carries the eye's translation and
// cancels away the precision of pixels far from the origin (1e4 m and beyond); here the direction
// of a pixel does not depend on where the camera is at all.
class PrimaryCamera {
 public:
  PrimaryCamera(const CameraView& camera, uint32_t width, uint32_t height);
  PrimaryRay ray(uint32_t x, uint32_t y) const;
  // NDC depth, Vulkan's 0..1, of a world point.
  float depth(glm::vec3 p) const;

 private:
  glm::vec3 mEye;
  uint32_t mWidth, mHeight;
  glm::dmat4 mClipFromEyeRelative, mEyeRelativeFromClip;
};

GBuffer tracePrimary(const EmbreeScene& scene, const CameraView& camera, uint32_t width, uint32_t height,
                     Progress& progress);

}  // namespace sb::reference
