#include "primary_rays.h"

#include "filters.h"

#include <glm/ext/matrix_transform.hpp>

#include <limits>

namespace sb::reference {

PrimaryCamera::PrimaryCamera(const CameraView& camera, uint32_t width, uint32_t height)
    : mEye(camera.pose.eye), mWidth(width), mHeight(height) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::dvec3 eye(camera.pose.eye);
  glm::dmat4 rotation = glm::lookAtRH(eye, glm::dvec3(camera.pose.target), glm::dvec3(camera.pose.up));
  rotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  mClipFromEyeRelative = glm::dmat4(clipFromView(camera.pose, aspect, camera.nearZ, camera.farZ)) * rotation;
  mEyeRelativeFromClip = glm::inverse(mClipFromEyeRelative);
}

PrimaryRay PrimaryCamera::ray(uint32_t x, uint32_t y) const {
  const glm::dvec2 ndc((x + 0.5) / mWidth * 2.0 - 1.0, (y + 0.5) / mHeight * 2.0 - 1.0);
  const glm::dvec4 nearH = mEyeRelativeFromClip * glm::dvec4(ndc, 0.0, 1.0);
  const glm::dvec4 farH = mEyeRelativeFromClip * glm::dvec4(ndc, 1.0, 1.0);
  // From the eye (exact in float: it is the scenario's) through the near and far planes' points.
  const glm::dvec3 nearP = glm::dvec3(nearH) / nearH.w, farP = glm::dvec3(farH) / farH.w;
  return {mEye, glm::vec3(glm::normalize(farP)), static_cast<float>(glm::length(nearP)), static_cast<float>(glm::length(farP))};
}

float PrimaryCamera::depth(glm::vec3 p) const {
  const glm::dvec4 clip = mClipFromEyeRelative * glm::dvec4(glm::dvec3(p) - glm::dvec3(mEye), 1.0);
  return static_cast<float>(clip.z / clip.w);
}

GBuffer tracePrimary(const EmbreeScene& scene, const CameraView& camera, uint32_t width, uint32_t height,
                     Progress& progress) {
  const size_t pixels = static_cast<size_t>(width) * height;
  GBuffer g{width, height, std::vector<float>(pixels, 0.0f), std::vector<float>(pixels, 1.0f),
            std::vector<glm::vec3>(pixels, glm::vec3(0.0f)), std::vector<glm::vec3>(pixels, glm::vec3(0.0f))};
  const PrimaryCamera view(camera, width, height);
  forEachTile(width, height, progress, [&](uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1) {
    QueryContext context(Query::Primary);
    for (uint32_t y = y0; y < y1; ++y) {
      for (uint32_t x = x0; x < x1; ++x) {
        const PrimaryRay r = view.ray(x, y);
        const glm::vec3 dir = r.direction;
        RTCRayHit rh{};
        rh.ray.org_x = r.origin.x;
        rh.ray.org_y = r.origin.y;
        rh.ray.org_z = r.origin.z;
        rh.ray.dir_x = dir.x;
        rh.ray.dir_y = dir.y;
        rh.ray.dir_z = dir.z;
        rh.ray.tnear = r.tNear;
        rh.ray.tfar = r.tFar;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene.handle(), &context.rtc, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;

        const size_t i = static_cast<size_t>(y) * width + x;
        const uint32_t instance = rh.hit.instID[0];
        const WorldTriangle tri = scene.triangle(instance, rh.hit.primID);
        const float u = rh.hit.u, v = rh.hit.v;
        // On the triangle itself, not origin + t dir, so P carries no error along the view ray.
        const glm::vec3 p = (1.0f - u - v) * tri.p0 + u * tri.p1 + v * tri.p2;
        glm::vec3 n = scene.geometricNormal(instance, rh.hit.primID);
        if (glm::dot(n, dir) > 0.0f) n = -n;
        g.coverage[i] = 1.0f;
        g.depth[i] = view.depth(p);
        g.position[i] = p;
        g.normal[i] = n;
      }
    }
  });
  return g;
}

}  // namespace sb::reference
