#version 460
// The hybrid (the talk's slide 90): each pixel's visibility is the rays' up to a view depth and the
// shadow maps' beyond it, blended linearly across a band so that no seam shows where one hands over to
// the other. The weight depends on the view depth alone, so a surface keeps its share while the
// camera turns. docs/shadow-maps.md, "The hybrid". One dispatch per light (PushConstants::light).
#extension GL_GOOGLE_include_directive : require
#define SB_WRITES_HYBRID
#include "bindings.glsl"
#include "shading_position.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

// The maps' share at a view depth: 0 up to the distance, 1 from the band's far end on. A zero-width
// band is a step, the seam the hybrid scenarios' control shows.
float mapShare(ShadowMapLight S, float viewDepth) {
  if (S.blendWidth <= 0.0) return viewDepth > S.rayTracedDistance ? 1.0 : 0.0;
  return clamp((viewDepth - S.rayTracedDistance) / S.blendWidth, 0.0, 1.0);
}

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= frame.width || pixel.y >= frame.height) return;
  uint idx = pixel.y * frame.width + pixel.x;
  uint plane = pc.light * frame.width * frame.height + idx;
  float rays = visibility[plane];
  ShadowMapLight S = smLights[pc.light];
  if (S.blends == 0u || normals[idx].w == 0.0) {  // no hybrid for this light, or no surface (V 0 in both)
    hybrid[plane] = rays;
    return;
  }
  float w = mapShare(S, dot(shadingEyeRelative(pixel, idx), S.forward.xyz));
  // Before the band the rays and beyond it the maps, to the bit: mix may be a + w (b - a), which at
  // w = 1 rounds away from b.
  float maps = shadowmap[plane];
  hybrid[plane] = w <= 0.0 ? rays : w >= 1.0 ? maps : mix(rays, maps, w);
}
