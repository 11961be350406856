#include "passes/shadow_maps/shadow_map_views.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace sb::passes {

namespace {

// Rows x, y, z of a rotation whose z is `axis`: light space for a directional light.
glm::dmat3 basisAlong(glm::dvec3 axis) {
  glm::dvec3 z = glm::normalize(axis);
  glm::dvec3 helper = std::abs(z.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  glm::dvec3 y = glm::cross(z, x);
  return glm::transpose(glm::dmat3(x, y, z));  // rows x, y, z
}

// An orthographic view: light-space x, y in [cx - r, cx + r] to clip [-1, 1], z in [zmin, zmax] to
// depth [0, 1], applied to world - eye. In double: R * eye may be 1e4 m, and cancels against the centre.
shared::ShadowMapView orthographicView(const glm::dmat3& rows, glm::dvec3 eye, double cx, double cy, double r, double zmin,
                                       double zmax, uint32_t resolution) {
  const glm::dvec3 e = rows * eye;
  const double depth = zmax - zmin;
  glm::dmat4 m(0.0);  // column-major: m[column][row]
  for (int c = 0; c < 3; ++c) {
    m[c][0] = rows[c][0] / r;
    m[c][1] = rows[c][1] / r;
    m[c][2] = rows[c][2] / depth;
  }
  m[3][0] = (e.x - cx) / r;
  m[3][1] = (e.y - cy) / r;
  m[3][2] = (e.z - zmin) / depth;
  m[3][3] = 1.0;
  shared::ShadowMapView v{};
  v.clipFromEyeRelative = glm::mat4(m);
  v.depthScale = static_cast<float>(depth);
  v.depthOffset = 0.0f;
  v.texelWorld = static_cast<float>(2.0 * r / resolution);
  v.tanHalfFov = 0.0f;
  return v;
}

// A perspective view from `from` along `axis`, of half-angle `halfAngle`, applied to world - eye.
shared::ShadowMapView perspectiveView(glm::dvec3 from, glm::dvec3 axis, glm::dvec3 up, double halfAngle, double nearZ, double farZ,
                                      glm::dvec3 eye, uint32_t resolution) {
  glm::dmat4 view = glm::lookAtRH(from, from + axis, up);
  glm::dmat4 fromEyeRelative = view * glm::translate(glm::dmat4(1.0), eye);
  glm::dmat4 proj = glm::perspectiveRH_ZO(2.0 * halfAngle, 1.0, nearZ, farZ);
  shared::ShadowMapView v{};
  v.clipFromEyeRelative = glm::mat4(proj * fromEyeRelative);
  v.depthScale = static_cast<float>(nearZ);
  v.depthOffset = static_cast<float>(farZ);
  v.tanHalfFov = static_cast<float>(std::tan(halfAngle));
  v.texelWorld = static_cast<float>(2.0 * std::tan(halfAngle) / resolution);
  return v;
}

// The light-space depth of the geometry's bounds nearest the light, to extend a cascade towards it.
double nearestDepth(const glm::dmat3& rows, const Bounds& b) {
  if (b.empty()) return 0.0;
  double lo = 1e300;
  for (int i = 0; i < 8; ++i) lo = std::min(lo, (rows * glm::dvec3(b.corner(i))).z);
  return lo;
}

// max_distance 0: the cascades end where the geometry does, the farthest view depth of its bounds' corners
// (within the far plane), rounded up to an eighth of its power of two so that a moving camera changes
// the splits, and with them the cascades' sizes, only now and then.
float fittedDistance(const Scenario& s, glm::dvec3 eye, glm::dvec3 forward, const Bounds& b) {
  double d = 0.0;
  if (!b.empty())
    for (int i = 0; i < 8; ++i) d = std::max(d, glm::dot(glm::dvec3(b.corner(i)) - eye, forward));
  d = std::clamp(d, 2.0 * s.camera.nearZ, static_cast<double>(s.camera.farZ));
  const double step = std::exp2(std::floor(std::log2(d))) / 8.0;
  return static_cast<float>(std::min(std::ceil(d / step) * step, static_cast<double>(s.camera.farZ)));
}

void addCascades(const Scenario& s, const CameraPose& pose, const Light& l, const Bounds& scene, ShadowMapFrame& out,
                 shared::ShadowMapLight& sl) {
  const ShadowMapSettings& sm = s.renderer.shadowMaps;
  const glm::dvec3 eye(pose.eye), forward = glm::normalize(glm::dvec3(pose.target) - eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(pose.up))), up = glm::cross(right, forward);
  const double tanY = std::tan(glm::radians(static_cast<double>(pose.fovYDeg)) / 2.0);
  const double tanX = tanY * s.width / s.height;
  const float farZ = sm.maxDistance > 0.0f ? std::min(sm.maxDistance, s.camera.farZ) : fittedDistance(s, eye, forward, scene);
  const std::vector<float> splits = cascadeSplits(s.camera.nearZ, farZ, sm.cascades, sm.splitLambda);
  const glm::dmat3 rows = basisAlong(glm::dvec3(l.direction));
  const double sceneNear = nearestDepth(rows, scene);
  sl.kind = shared::kShadowMapCascades;
  sl.viewCount = sm.cascades;
  sl.maxDistance = farZ;
  sl.lightSize = static_cast<float>(std::tan(glm::radians(static_cast<double>(l.angularDiameterDeg)) / 2.0));
  double a = s.camera.nearZ;
  for (uint32_t c = 0; c < sm.cascades; ++c) {
    const double b = splits[c];
    sl.cascadeFar[static_cast<int>(c)] = static_cast<float>(b);
    double cx, cy, cz, r;
    if (sm.stabilize) {
      // A sphere fixed by the slice alone, its radius rounded up so float noise cannot change it, and its
      // centre snapped to whole texels of a grid fixed in light space: a moving or turning camera then
      // moves the map by whole texels and never resizes it, so edges do not crawl.
      SliceSphere sphere = sliceSphere(a, b, tanX, tanY);
      r = std::ceil(sphere.radius * 64.0) / 64.0;
      glm::dvec3 centre = rows * (eye + forward * sphere.centreDepth);
      const double texel = 2.0 * r / sm.resolution;
      cx = std::floor(centre.x / texel) * texel;
      cy = std::floor(centre.y / texel) * texel;
      cz = centre.z;
    } else {
      // The slice's corners' own light-space rectangle: tight, but it changes size and position with every
      // turn of the camera, by fractions of a texel (the shimmer stabilisation removes).
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for (int i = 0; i < 8; ++i) {
        double d = (i & 4) ? b : a;
        glm::dvec3 p = eye + forward * d + right * (((i & 1) ? 1.0 : -1.0) * d * tanX) + up * (((i & 2) ? 1.0 : -1.0) * d * tanY);
        glm::dvec3 q = rows * p;
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], q[k]);
          hi[k] = std::max(hi[k], q[k]);
        }
      }
      cx = (lo[0] + hi[0]) / 2.0;
      cy = (lo[1] + hi[1]) / 2.0;
      r = std::max(hi[0] - lo[0], hi[1] - lo[1]) / 2.0;
      cz = (lo[2] + hi[2]) / 2.0;
      r = std::max(r, 1e-6);
    }
    // Depth from the nearest caster towards the light to the far side of the slice: a blocker outside the
    // slice still shades it.
    const double zmax = cz + r;
    const double zmin = std::min(cz - r, sceneNear) - 1e-3 * r;
    out.views.push_back(orthographicView(rows, eye, cx, cy, r, zmin, zmax, sm.resolution));
    a = b;
  }
}

void addPerspective(const Scenario& s, const CameraPose& pose, const Light& l, ShadowMapFrame& out, shared::ShadowMapLight& sl) {
  const ShadowMapSettings& sm = s.renderer.shadowMaps;
  const glm::dvec3 eye(pose.eye), from(l.position);
  const double farZ = std::max(static_cast<double>(l.range), 1e-3);
  // Near enough for any blocker worth a shadow, far enough that a 32-bit depth keeps a millimetre at the
  // far plane of a 100 m light (depth error grows as far^2 / near).
  const double nearZ = farZ * 1e-3;
  const float halfAngleDeg = l.type == LightType::Spot ? l.outerConeDeg : l.type == LightType::Rect ? l.coneDeg : 90.0f;
  sl.lightSize = l.type == LightType::Rect ? 0.5f * glm::length(l.size) : l.radius;
  if (l.type != LightType::Point && halfAngleDeg <= kMaxPerspectiveHalfAngleDeg) {
    glm::dvec3 axis = glm::normalize(glm::dvec3(l.direction));
    glm::dvec3 up = std::abs(axis.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    sl.kind = shared::kShadowMapPerspective;
    sl.viewCount = 1;
    out.views.push_back(perspectiveView(from, axis, up, glm::radians(static_cast<double>(halfAngleDeg)), nearZ, farZ, eye, sm.resolution));
    return;
  }
  // Faces in the order the lookup picks them by the major axis: +x, -x, +y, -y, +z, -z.
  static const std::array<glm::dvec3, 6> axes = {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0),
                                                 glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1)};
  sl.kind = shared::kShadowMapCube;
  sl.viewCount = 6;
  for (const glm::dvec3& axis : axes) {
    glm::dvec3 up = std::abs(axis.y) > 0.5 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    out.views.push_back(perspectiveView(from, axis, up, glm::radians(45.0), nearZ, farZ, eye, sm.resolution));
  }
}

}  // namespace

std::vector<float> cascadeSplits(float nearZ, float farZ, uint32_t count, float lambda) {
  std::vector<float> out;
  const double n = nearZ, f = std::max(farZ, nearZ);
  for (uint32_t i = 1; i <= count; ++i) {
    double t = static_cast<double>(i) / count;
    double uniform = n + (f - n) * t;
    double logarithmic = n * std::pow(f / n, t);
    out.push_back(static_cast<float>(lambda * logarithmic + (1.0 - lambda) * uniform));
  }
  if (!out.empty()) out.back() = static_cast<float>(f);  // the last cascade ends exactly where the maps do
  return out;
}

SliceSphere sliceSphere(double a, double b, double tanHalfX, double tanHalfY) {
  // Centre at depth z on the axis, as far from a near corner as from a far one, with k2 = tanX^2 + tanY^2:
  // a^2 k2 + (z - a)^2 = b^2 k2 + (b - z)^2, so z = (a + b)(1 + k2) / 2.
  const double k2 = tanHalfX * tanHalfX + tanHalfY * tanHalfY;
  double z = (a + b) * (1.0 + k2) / 2.0;
  if (z > b) z = b;  // a wide slice: the far plane's circle holds the near corners too
  return {z, std::sqrt(b * b * k2 + (b - z) * (b - z))};
}

ShadowMapFrame shadowMapViews(const Scenario& s, uint32_t frame, const std::vector<Light>& lights, const Bounds& scene) {
  ShadowMapFrame out;
  const CameraPose pose = s.camera.at(s.timeOfFrame(frame));
  for (const Light& l : lights) {
    shared::ShadowMapLight sl{};
    sl.firstView = static_cast<uint32_t>(out.views.size());
    sl.resolution = s.renderer.shadowMaps.resolution;
    sl.depthBias = s.renderer.shadowMaps.depthBias;
    sl.slopeBias = s.renderer.shadowMaps.slopeBias;
    // The camera's axis: the cascades' split depths and the hybrid's band are view depths along it.
    sl.forward = glm::vec4(glm::vec3(glm::normalize(glm::dvec3(pose.target) - glm::dvec3(pose.eye))), 0.0f);
    if (s.renderer.shadowMaps.hybrid()) {
      const size_t i = out.lights.size();
      sl.blends = 1;
      sl.rayTracedDistance = s.renderer.shadowMaps.distanceOf(i);
      sl.blendWidth = s.renderer.shadowMaps.blendWidthOf(i);
    }
    if (l.type == LightType::Directional) addCascades(s, pose, l, scene, out, sl);
    else addPerspective(s, pose, l, out, sl);
    out.lights.push_back(sl);
  }
  return out;
}

}  // namespace sb::passes
