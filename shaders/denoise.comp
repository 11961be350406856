#version 460
// The spatial shadow denoiser (the talk's, fed visibility, hitT, normals, depth and the light): a
// separable cross-bilateral Gaussian whose width follows the penumbra the light and the blocker
// distance make, so hard contact shadows stay sharp and wide penumbrae get wide kernels.
// - Blocker distance: the mean hitT of the rays that hit something in a 7x7 window (pixels with no
//   blocked ray nearby are fully lit: nothing to filter, they pass through).
// - Penumbra width in world units: 2 d tan(half-angle) for a directional light, 2 r d / (D - d) for a
//   sphere (point, spot) of radius r at distance D, a rectangle as a sphere of half its longer side.
// - Kernel radius in pixels: half that width over the pixel's footprint at its distance from the eye,
//   capped at frame.denoiseRadius. Gaussian with sigma = radius / 2.
// - Edge stopping (frame.denoiseEdgeStopping): a neighbour's weight falls with its distance from the
//   pixel's tangent plane (relative to the pixel's distance from the eye, over depthSigma) and with the
//   angle between the normals (1 - cos over normalSigma). Without it (the control), shadows bleed
//   across depth edges.
// Pixels without rays (no surface, or skipped: V = 0 by rule) neither change nor count. pc.camera is
// the pass: 0 works out each pixel's radius and filters visibility along x into the scratch plane
// (with the radius beside it), 1 filters that along y into denoised with the same radius.
#extension GL_GOOGLE_include_directive : require
#define SB_WRITES_DENOISED
#include "bindings.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

const int kBlockerWindow = 3;

// Mean distance to the blockers around the pixel; 0 when none of its neighbours' rays hit anything.
float blockerDistance(ivec2 pixel, uint planeBase) {
  float sum = 0.0;
  float count = 0.0;
  for (int dy = -kBlockerWindow; dy <= kBlockerWindow; ++dy) {
    for (int dx = -kBlockerWindow; dx <= kBlockerWindow; ++dx) {
      ivec2 q = pixel + ivec2(dx, dy);
      if (q.x < 0 || q.y < 0 || q.x >= int(frame.width) || q.y >= int(frame.height)) continue;
      float t = hitT[planeBase + uint(q.y) * frame.width + uint(q.x)];
      if (t < kNoBlocker) {
        sum += t;
        count += 1.0;
      }
    }
  }
  return count > 0.0 ? sum / count : 0.0;
}

float penumbraWidth(ShadowLight L, vec3 p, float d) {
  if (L.type == kLightDirectional) {
    float omc = L.oneMinusCosHalfAngle;
    return 2.0 * d * sqrt(max(0.0, omc * (2.0 - omc))) / (1.0 - omc);
  }
  float r = L.type == kLightRect ? 0.5 * max(L.size.x, L.size.y) : L.radius;
  float toLight = length(L.position - p);
  return 2.0 * r * d / max(toLight - d, 1e-3);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(frame.width) || pixel.y >= int(frame.height)) return;
  uint pixels = frame.width * frame.height;
  uint planeBase = pc.light * pixels;
  uint idx = uint(pixel.y) * frame.width + uint(pixel.x);
  bool second = pc.camera == 1u;
  float centre = second ? scratch[planeBase + idx].x : visibility[planeBase + idx];
  float result = centre;
  float radius = 0.0;
  vec4 nc = normals[idx];
  if (nc.w != 0.0 && rays[planeBase + idx] > 0.0) {
    vec3 p = positions[idx].xyz;
    vec3 n = nc.xyz;
    float eyeDistance = max(length(p - frame.eye.xyz), 1e-4);
    if (second) {
      radius = scratch[planeBase + idx].y;
    } else {
      float d = blockerDistance(pixel, planeBase);
      radius = d > 0.0 ? 0.5 * penumbraWidth(lights[pc.light], p, d) / (eyeDistance * frame.pixelSpread) : 0.0;
      radius = min(radius, float(frame.denoiseRadius));
    }
    int taps = int(ceil(radius));
    if (taps > 0) {
      float sigma = max(0.5 * radius, 0.5);
      ivec2 step = second ? ivec2(0, 1) : ivec2(1, 0);
      float sum = centre;
      float weights = 1.0;
      for (int k = -taps; k <= taps; ++k) {
        if (k == 0) continue;
        ivec2 q = pixel + k * step;
        if (q.x < 0 || q.y < 0 || q.x >= int(frame.width) || q.y >= int(frame.height)) continue;
        uint qi = uint(q.y) * frame.width + uint(q.x);
        vec4 qn = normals[qi];
        if (qn.w == 0.0 || rays[planeBase + qi] == 0.0) continue;
        float w = exp(-float(k * k) / (2.0 * sigma * sigma));
        if (frame.denoiseEdgeStopping != 0u) {
          float plane = abs(dot(n, positions[qi].xyz - p)) / eyeDistance;
          w *= exp(-plane / frame.denoiseDepthSigma);
          w *= exp(-(1.0 - max(dot(n, qn.xyz), 0.0)) / frame.denoiseNormalSigma);
        }
        sum += w * (second ? scratch[planeBase + qi].x : visibility[planeBase + qi]);
        weights += w;
      }
      result = sum / weights;
    }
  }
  if (second) {
    denoised[planeBase + idx] = result;
  } else {
    scratch[planeBase + idx] = vec2(result, radius);
  }
}
