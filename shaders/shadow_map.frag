#version 460
// Shadow-map depth, fragment stage: depth only. An alpha-tested caster discards below its cutoff, as
// the alpha anyhit rejects the hit (and, with debug.alpha_test off, blocks everywhere as that anyhit
// then does). Translucent casters are not drawn: a depth map holds one opaque surface per texel and
// cannot count layers (docs/shadow-maps.md).
#extension GL_GOOGLE_include_directive : require
#include "material.glsl"

layout(location = 0) in vec2 inUv;
layout(location = 1) flat in uint inMaterial;

void main() {
  GpuMaterial m = materials[inMaterial];
  if (m.kind == kMaterialAlphaTested && frame.alphaTest != 0u && materialAlpha(inMaterial, inUv) < m.alphaCutoff) discard;
}
