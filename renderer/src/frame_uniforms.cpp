#include "frame_uniforms.h"

#include <cmath>

namespace sb {

glm::mat4 jitteredProjection(const glm::mat4& p, glm::vec2 offsetPixels, glm::vec2 size) {
  glm::mat4 out = p;
  glm::vec2 a = 2.0f * offsetPixels / size;
  // Row r of the clip transform is (p[0][r], p[1][r], p[2][r], p[3][r]) in glm's column-major storage;
  // x' = x + a.x * w means row 0 += a.x * row 3 (and row 1 for y).
  for (int c = 0; c < 4; ++c) {
    out[c][0] += a.x * p[c][3];
    out[c][1] += a.y * p[c][3];
  }
  return out;
}

namespace {

// The camera's rotation alone: view from (world - eye). The translation that viewFromWorld carries is
// left out so that the shaders subtract the eye from positions instead (host_device.h says why). In
// double so that the rotation and the inverses below round once, when they are stored as float.
glm::dmat4 viewFromEyeRelative(const CameraPose& pose) {
  glm::dmat4 v = glm::lookAtRH(glm::dvec3(pose.eye), glm::dvec3(pose.target), glm::dvec3(pose.up));
  v[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  return v;
}

glm::mat4 projection(const Scenario& s, const CameraPose& pose) {
  float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  return clipFromView(pose, aspect, s.camera.nearZ, s.camera.farZ);
}

}  // namespace

shared::FrameUniforms frameUniforms(const Scenario& s, uint32_t frame) {
  const RendererSettings& r = s.renderer;
  shared::FrameUniforms u{};
  double t = s.timeOfFrame(frame);
  CameraPose pose = s.camera.at(t);
  glm::vec2 size(static_cast<float>(s.width), static_cast<float>(s.height));
  glm::vec2 jitter = s.jitterOfFrame(frame);
  glm::mat4 proj = projection(s, pose);
  glm::mat4 projJittered = jitteredProjection(proj, jitter, size);
  glm::dmat4 view = viewFromEyeRelative(pose);
  u.clipFromEyeRelative[shared::kCameraJittered] = glm::mat4(glm::dmat4(projJittered) * view);
  u.clipFromEyeRelative[shared::kCameraUnjittered] = glm::mat4(glm::dmat4(proj) * view);
  // Last frame's camera from the scenario itself, so motion does not depend on the order frames render in.
  CameraPose prev = frame > 0 ? s.camera.at(s.timeOfFrame(frame - 1)) : pose;
  u.prevClipFromEyeRelative = glm::mat4(glm::dmat4(projection(s, prev)) * viewFromEyeRelative(prev));
  u.eye = glm::vec4(pose.eye, 1.0f);
  u.prevEye = glm::vec4(prev.eye, 1.0f);
  u.depthMode = r.depthMode == DepthMode::Jittered     ? shared::kDepthJittered
                : r.depthMode == DepthMode::Unjittered ? shared::kDepthUnjittered
                                                       : shared::kDepthReconstructed;
  // Jittered mode rebuilds positions with the camera the depth came from (the jittered one); the others
  // have a non-jittered depth (drawn, or reconstructed) and use the non-jittered camera. The inverse of
  // a rotation times a projection, with no large translation in it: its error is relative to the
  // distance from the eye, not to the distance from the world's origin.
  glm::dmat4 projShading(u.depthMode == shared::kDepthJittered ? projJittered : proj);
  u.eyeRelativeFromClipShading = glm::mat4(glm::transpose(view) * glm::inverse(projShading));
  u.jitterPixels = jitter;
  u.size = size;
  u.width = s.width;
  u.height = s.height;
  u.frameIndex = frame;
  u.tileSize = std::max(r.tileSize, 1u);
  u.raysPerPixel = r.adaptive.enabled ? 1u : std::max(r.raysPerPixel, 1u);
  u.seedFrameIndex = r.seedFrameIndex ? 1u : 0u;
  u.seedBase = s.seeds.base;
  u.normalOffset = r.normalOffset;
  u.alphaTest = r.debug.alphaTest ? 1u : 0u;
  u.translucentLayerWeight = r.debug.translucentLayerWeight;
  u.adaptiveIncludeCenter = r.adaptive.includeCenter ? 1u : 0u;
  u.visibilityThreshold = r.adaptive.visibilityThreshold;
  u.hitTThreshold = r.adaptive.hitTThreshold;
  u.adaptivePhase2Never = r.debug.adaptivePhase2Never ? 1u : 0u;
  u.retrace = r.debug.retrace;
  u.lightCount = static_cast<uint32_t>(s.lights.size());
  u.pixelSpread = static_cast<float>(2.0 * std::tan(glm::radians(static_cast<double>(pose.fovYDeg)) / 2.0) / s.height);
  u.denoiseRadius = r.denoiser.radius;
  u.denoiseEdgeStopping = r.denoiser.edgeStopping ? 1u : 0u;
  u.denoiseDepthSigma = r.denoiser.depthSigma;
  u.denoiseNormalSigma = r.denoiser.normalSigma;
  return u;
}

}  // namespace sb
