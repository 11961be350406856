#version 460
// Ray-traced shadows through ray queries (VK_KHR_ray_query), the optional variant: shadow_common.glsl
// does a pixel's work as in shadow.rgen, and this file traces each ray inline, deciding every candidate
// hit by the rules the anyhit shaders apply (opaque.rahit, alpha.rahit, translucent.rahit), picked by the
// instance's SBT record offset exactly as the pipeline picks the hit group. Every geometry is built
// non-opaque, so every hit arrives here as a candidate. Compiled once per light type and phase.
#extension GL_EXT_ray_query : require
#extension GL_GOOGLE_include_directive : require
#include "shadow_common.glsl"
#include "material.glsl"
#include "layers.glsl"

// 8x8 pixels a workgroup: the tile the seeds repeat over by default, and a square so neighbours' rays
// stay together.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

ShadowPayload traceShadow(vec3 origin, vec3 direction, float tMax) {
  ShadowPayload p;
  p.visibility = 1.0;
  p.hitT = kNoBlocker;
  p.layerCount = 0u;
  rayQueryEXT q;
  // The pipeline's flags but SkipClosestHit (a ray query has no closest-hit shader): the first
  // confirmed blocker ends the query. tMin 0: the normal offset keeps the ray off its own surface.
  rayQueryInitializeEXT(q, tlas, gl_RayFlagsTerminateOnFirstHitEXT, 0xFF, origin, 0.0, direction, tMax);
  while (rayQueryProceedEXT(q)) {
    uint mesh = rayQueryGetIntersectionInstanceCustomIndexEXT(q, false);
    uint m = meshes[mesh].material;
    uint group = rayQueryGetIntersectionInstanceShaderBindingTableRecordOffsetEXT(q, false);
    float t = rayQueryGetIntersectionTEXT(q, false);
    if (group != kHitGroupOpaque) {
      float alpha = materialAlpha(m, meshUv(mesh, uint(rayQueryGetIntersectionPrimitiveIndexEXT(q, false)),
                                            rayQueryGetIntersectionBarycentricsEXT(q, false)));
      if (group == kHitGroupAlphaTested) {
        if (frame.alphaTest != 0u && alpha < materials[m].alphaCutoff) continue;  // ignored: a hole
      } else {
        if (alpha < materials[m].alphaCutoff) continue;  // a hole in the pane: no layer
        uint instance = uint(rayQueryGetIntersectionInstanceIdEXT(q, false));
        if (!countTranslucentLayer(p, instance, t)) continue;  // a layer, and light left: go on
      }
    }
    // A blocker: opaque, an alpha-tested hit that passes, or the layer that leaves no light.
    p.visibility = 0.0;
    p.hitT = t;
    rayQueryConfirmIntersectionEXT(q);
  }
  return p;
}

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= frame.width || pixel.y >= frame.height) return;  // the last workgroups overhang
  shadowPixel(pixel);
}
