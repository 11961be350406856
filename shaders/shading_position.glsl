// Where a pixel's surface is, rebuilt from the shading depth: what the shadow rays start from and what
// the shadow-map lookup projects into the light's views. Needs bindings.glsl.
#ifndef SB_SHADING_POSITION_GLSL
#define SB_SHADING_POSITION_GLSL

// World position of the shading depth at the pixel centre. Reconstructed mode rebuilds the non-jittered
// depth-buffer value from the jittered one and its screen-space derivatives: the jittered image is the
// non-jittered one moved by +jitter pixels, so d0(c) = d(c + j) ~ d(c) + ddx * j.x + ddy * j.y, exact
// inside one planar triangle (the depth-buffer value is affine in screen space there). Camera-relative:
// the inverse camera has no translation, so the rebuilt offset from the eye is good to its own size
// times the float epsilon, and one rounding of eye + offset is all that the distance from the world's
// origin costs (host_device.h).
vec3 shadingEyeRelative(uvec2 pixel, uint idx) {
  float d = depth[idx];
  if (frame.depthMode == kDepthReconstructed) {
    vec4 m = motion[idx];
    d += m.z * frame.jitterPixels.x + m.w * frame.jitterPixels.y;
  }
  vec2 ndc = (vec2(pixel) + 0.5) / frame.size * 2.0 - 1.0;
  vec4 r = frame.eyeRelativeFromClipShading * vec4(ndc, d, 1.0);
  return r.xyz / r.w;
}

vec3 shadingPosition(uvec2 pixel, uint idx) { return frame.eye.xyz + shadingEyeRelative(pixel, idx); }

#endif
