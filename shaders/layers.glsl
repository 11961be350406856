// The translucent-layer rule on a shadow ray's payload (the talk's TranslucentAnyHit,
// docs/definitions.md, "Visibility, defined"), shared by translucent.rahit and the ray-query variant
// (shadow_query.comp) so the two count layers the same way.
#ifndef SB_LAYERS_GLSL
#define SB_LAYERS_GLSL
#include "bindings.glsl"

// Counts a translucent hit at distance t on `instance` (alpha already at or above the cutoff) as one
// layer, unless it is a layer already counted: the same instance within kSameSurface of a counted
// distance is the same pane met again through an edge its triangles share (host_device.h). Returns
// true when the ray is fully blocked: accept the hit and end the search.
bool countTranslucentLayer(inout ShadowPayload p, uint instance, float t) {
  uint remembered = min(p.layerCount, kLayerSlots);
  for (uint i = 0u; i < remembered; ++i) {
    if (p.layerInstance[i] == instance && abs(p.layerT[i] - t) <= kSameSurface * t) return false;
  }
  if (p.layerCount < kLayerSlots) {
    p.layerInstance[p.layerCount] = instance;
    p.layerT[p.layerCount] = t;
  }
  ++p.layerCount;
  p.visibility = translucentLayer(p.visibility, frame.translucentLayerWeight);
  if (p.visibility == 0.0) {
    p.hitT = t;
    return true;
  }
  return false;
}
#endif
