// The shadow pass's per-pixel work, shared by the ray-tracing pipeline (shadow.rgen) and the ray-query
// variant (shadow_query.comp), so the two differ only in how one ray is traced. Each includer sets
// SB_PHASE and SB_LIGHT_TYPE, enables its ray extension, defines traceShadow and calls shadowPixel.
// Ray-traced shadows, one raygen per light type (SB_LIGHT_TYPE, so the light sampling folds to one
// branch) and per phase (SB_PHASE):
//  phase 1: every covered pixel takes frame.raysPerPixel samples (1 when adaptive) and writes V, hitT and
//           the rays taken, plus its phase-1 (V, hitT) for phase 2;
//  phase 2 (adaptive): up to 2 more samples where the 8 neighbours' phase-1 results disagree. The decision
//           reads the neighbours only, not the pixel itself, so V stays unbiased (docs/definitions.md,
//           "Adaptive rays"); the talk's variant that reads the centre too is
//           frame.adaptiveIncludeCenter (biased).
#ifndef SB_SHADOW_COMMON_GLSL
#define SB_SHADOW_COMMON_GLSL
#extension GL_GOOGLE_include_directive : require
#define SB_WRITES_SHADOWS
#include "bindings.glsl"
#include "shading_position.glsl"

layout(set = 0, binding = kBindTlas) uniform accelerationStructureEXT tlas;

// How a shadow ray is traced: the ray-tracing pipeline (shadow.rgen: traceRayEXT and the anyhit
// shaders) or a ray query (shadow_query.comp: the same rules inline). Either returns the payload.
ShadowPayload traceShadow(vec3 origin, vec3 direction, float tMax);

ShadowLight currentLight() {
  ShadowLight L = lights[pc.light];
  L.type = SB_LIGHT_TYPE;  // the host picks this raygen by the light's type; a constant folds the branches
  return L;
}

#if SB_PHASE == 1
#ifdef SB_MINIMAL
// renderer_bench's floor for this pass (BM_ShadowPassMinimal, ShadowTracing::Minimal): the same phase-1
// rays through the same hit groups and payload, and nothing else. No culling (a pixel facing away or
// out of reach still samples; below-horizon samples are dropped as phase 1 drops them), no
// adaptivity, no counters, no retrace, no hitT, rays, phase-1 or position writes: V alone.
void shadowPixel(uvec2 pixel) {
  uint idx = pixel.y * frame.width + pixel.x;
  vec4 nc = normals[idx];
  if (nc.w == 0.0) return;
  vec3 p = shadingPosition(pixel, idx);
  vec3 n = nc.xyz;
  ShadowLight L = currentLight();
  vec3 origin = offsetRayOrigin(p, n, frame.normalOffset);
  uint seed = pixelSeed(pixel, frame.tileSize, frame.frameIndex, frame.seedFrameIndex, frame.seedBase);
  float sum = 0.0;
  for (uint i = 0u; i < frame.raysPerPixel; ++i) {
    ShadowRay r = sampleLight(L, p, n, randomSquare(seed, i));
    if (r.tMax < 0.0) continue;
    ShadowPayload hit = traceShadow(origin, r.direction, r.tMax);
    sum += hit.visibility;
  }
  visibility[pc.light * frame.width * frame.height + idx] = sum / float(frame.raysPerPixel);
}
#else
void noRays(uint plane) {
  visibility[plane] = 0.0;
  hitT[plane] = kNoBlocker;
  rays[plane] = 0.0;
  phase1[plane] = vec2(-1.0, kNoBlocker);
}

void shadowPixel(uvec2 pixel) {
  uint idx = pixel.y * frame.width + pixel.x;
  uint plane = pc.light * frame.width * frame.height + idx;
  vec4 nc = normals[idx];
  // A pixel without rays writes V 0, no blocker and no rays; one with rays writes its results once, at
  // the end (every buffer element is written exactly once: on lavapipe a store costs).
  if (nc.w == 0.0) {  // no surface: V = 0 by definition, nothing to trace
    positions[idx] = vec4(0.0);
    noRays(plane);
    return;
  }
  vec3 p = shadingPosition(pixel, idx);
  vec3 n = nc.xyz;
  positions[idx] = vec4(p, 1.0);
  ShadowLight L = currentLight();
  uint reason = skipReason(L, p, n);
  if (reason != 0u) {  // the talk's "no rays for pixels that face away" (and out of range / cone)
    atomicAdd(counters[pc.light * kCounterCount + reason], 1u);
    noRays(plane);
    return;
  }
  vec3 origin = offsetRayOrigin(p, n, frame.normalOffset);
  uint seed = pixelSeed(pixel, frame.tileSize, frame.frameIndex, frame.seedFrameIndex, frame.seedBase);
  // debug.retrace: a hash of the pixel's 8x8 block picks the blocks that take the fractional extra
  // trace, the same every frame, so the extra work is steady. Whole blocks, not scattered pixels: a
  // SIMD group pays for a trace if any of its lanes takes one, and a fifth of scattered pixels would
  // slow nearly every group.
  uvec2 block = pixel / 8u;
  float extraTraces = floor(frame.retrace);
  if (float(pcgHash(block.x + block.y * 65536u + 0x5DEECE66u) >> 8) < fract(frame.retrace) * 16777216.0) extraTraces += 1.0;
  uint retraces = uint(extraTraces);
  float sum = 0.0;
  float nearest = kNoBlocker;
  uint traced = 0u;
  for (uint i = 0u; i < frame.raysPerPixel; ++i) {
    ShadowRay r = sampleLight(L, p, n, randomSquare(seed, i));
    if (r.tMax < 0.0) continue;  // below the horizon: a blocked sample, counted as V = 0
    ShadowPayload hit = traceShadow(origin, r.direction, r.tMax);
    for (uint k = 0u; k < retraces; ++k) {
      // The same ray again. Its answer is kept only where visibility is below -1 - retrace, which it
      // never is; a bound the compiler cannot know (a uniform) keeps the trace live, where a constant
      // would let range analysis prove the branch dead and drop the trace. V and hitT stay the first
      // trace's (a GPU may accept a different blocker the second time).
      ShadowPayload again = traceShadow(origin, r.direction, r.tMax);
      if (again.visibility < -1.0 - frame.retrace) hit = again;
    }
    ++traced;
    sum += hit.visibility;
    nearest = min(nearest, hit.hitT);
  }
  atomicAdd(counters[pc.light * kCounterCount + kCounterRaysTraced], traced);
  if (retraces > 0u) atomicAdd(counters[pc.light * kCounterCount + kCounterRaysRetraced], traced * retraces);
  atomicAdd(counters[pc.light * kCounterCount + kCounterSamplesBelowHorizon], frame.raysPerPixel - traced);
  float v = sum / float(frame.raysPerPixel);
  visibility[plane] = v;
  hitT[plane] = nearest;
  rays[plane] = float(frame.raysPerPixel);
  phase1[plane] = vec2(v, nearest);
}
#endif  // SB_MINIMAL
#else
// Phase 2: extra rays where the neighbourhood disagrees. One more ray when one criterion fires
// (visibility range above visibilityThreshold, or hitT spread above hitTThreshold relative to the
// farthest hit), two when both do; V = (V0 + V1) / 2 or (V0 + V1 + V2) / 3 as the talk shows.
void shadowPixel(uvec2 pixel) {
  uint idx = pixel.y * frame.width + pixel.x;
  uint plane = pc.light * frame.width * frame.height + idx;
  vec2 self = phase1[plane];
  if (self.x < 0.0 || frame.adaptivePhase2Never != 0u) return;  // no surface, skipped, or forced off
  float vMin = 1.0, vMax = 0.0, tMin = kNoBlocker, tMax = 0.0;
  uint hits = 0u, samples = 0u;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0 && frame.adaptiveIncludeCenter == 0u) continue;
      ivec2 q = ivec2(pixel) + ivec2(dx, dy);
      if (q.x < 0 || q.y < 0 || q.x >= int(frame.width) || q.y >= int(frame.height)) continue;
      vec2 s = phase1[pc.light * frame.width * frame.height + uint(q.y) * frame.width + uint(q.x)];
      if (s.x < 0.0) continue;  // a neighbour without rays says nothing about the light
      ++samples;
      vMin = min(vMin, s.x);
      vMax = max(vMax, s.x);
      if (s.y < kNoBlocker) {
        ++hits;
        tMin = min(tMin, s.y);
        tMax = max(tMax, s.y);
      }
    }
  }
  uint extra = 0u;
  if (samples > 0u && vMax - vMin > frame.visibilityThreshold) ++extra;
  if (hits > 1u && tMax - tMin > frame.hitTThreshold * tMax) ++extra;
  if (extra == 0u) return;
  vec3 p = positions[idx].xyz;
  vec3 n = normals[idx].xyz;
  ShadowLight L = currentLight();
  vec3 origin = offsetRayOrigin(p, n, frame.normalOffset);
  uint seed = pixelSeed(pixel, frame.tileSize, frame.frameIndex, frame.seedFrameIndex, frame.seedBase);
  float sum = self.x;
  float nearest = self.y;
  uint traced = 0u;
  for (uint i = 1u; i <= extra; ++i) {  // sample indices continue after phase 1's sample 0
    ShadowRay r = sampleLight(L, p, n, randomSquare(seed, i));
    if (r.tMax < 0.0) continue;
    ShadowPayload hit = traceShadow(origin, r.direction, r.tMax);
    ++traced;
    sum += hit.visibility;
    nearest = min(nearest, hit.hitT);
  }
  atomicAdd(counters[pc.light * kCounterCount + kCounterRaysTraced], traced);
  atomicAdd(counters[pc.light * kCounterCount + kCounterSamplesBelowHorizon], extra - traced);
  visibility[plane] = sum / float(1u + extra);
  hitT[plane] = nearest;
  rays[plane] = float(1u + extra);
}
#endif
#endif
