// Shadow-ray sampling shared by the GLSL shaders and the C++ reference, so both estimate visibility
// with the same distributions (docs/definitions.md, "Visibility, defined"). Written in the common
// subset of GLSL 4.6 and C++20 with glm: no references, no out parameters, no bool in structs.
#ifndef SB_SHARED_SAMPLING_H
#define SB_SHARED_SAMPLING_H

#ifdef __cplusplus
#include <glm/glm.hpp>

#include <cstdint>
namespace sb::shared {
using namespace glm;
using uint = uint32_t;
#define SB_FN inline
#define SB_CONST inline constexpr
#else
#define SB_FN
#define SB_CONST const
#endif

SB_CONST float kPi = 3.14159265358979323846f;
// Rays with no end (directional lights) stop here; far beyond any scene a float can place.
SB_CONST float kRayInfinity = 1e30f;
// hitT where no ray found a blocker, in the renderer's buffers and the reference's alike (one value,
// so a consumer never has to know which wrote a buffer; docs/definitions.md, "hitT"). As far as a ray
// goes: a nearest-blocker minimum starts from it, and "no blocker" reads as "infinitely far".
SB_CONST float kNoBlocker = kRayInfinity;

SB_CONST uint kLightDirectional = 0u;
SB_CONST uint kLightSpot = 1u;
SB_CONST uint kLightPoint = 2u;
SB_CONST uint kLightRect = 3u;

// One light as the shaders read it (std430: 80 bytes, checked on the C++ side).
struct ShadowLight {
  vec3 position;    // spot, point: sphere centre; rect: rectangle centre
  float range;      // spot, point, rect: no light beyond this distance from `position`
  vec3 direction;   // directional: where the light travels; spot: cone axis; rect: emitting normal
  float cosCone;    // spot: cos(outer cone); rect: cos(cone); no light outside it
  vec3 right;       // rect: unit vector along its width
  float radius;     // spot, point: emitting sphere radius (0: a hard shadow)
  vec3 up;          // rect: unit vector along its height
  float oneMinusCosHalfAngle;  // directional: 1 - cos(angular diameter / 2), kept apart for precision
  vec2 size;        // rect: width, height
  uint type;        // kLight*
  uint pad0;
};

struct ShadowRay {
  vec3 direction;  // unit
  float tMax;      // where the ray ends; negative when the sample is blocked without tracing
};

// PCG hash (Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 2020).
SB_FN uint pcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// The talk's seed: the pixel position modulo a tile, so a tile of neighbours samples the light
// together; the frame index joins only when asked (flicker scenarios leave it out).
SB_FN uint pixelSeed(uvec2 pixel, uint tileSize, uint frameIndex, uint useFrameIndex, uint seedBase) {
  uvec2 t = pixel % uvec2(tileSize);
  uint s = pcgHash(t.x + t.y * tileSize + pcgHash(seedBase));
  if (useFrameIndex != 0u) s = pcgHash(s ^ (frameIndex * 0x9E3779B9u));
  return s;
}

// 24 random bits as a float in [0, 1).
SB_FN float unitFloat(uint x) { return float(x >> 8u) * (1.0f / 16777216.0f); }

// The two random numbers of ray `sampleIndex` of a pixel.
SB_FN vec2 randomSquare(uint seed, uint sampleIndex) {
  uint a = pcgHash(seed ^ pcgHash(sampleIndex + 0x68E31DA4u));
  uint b = pcgHash(a);
  return vec2(unitFloat(a), unitFloat(b));
}

// An orthonormal basis whose third column is the unit vector n (Duff et al., JCGT 2017).
SB_FN mat3 basisAround(vec3 n) {
  float s = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  float b = n.x * n.y * a;
  return mat3(vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x), vec3(b, s + n.y * n.y * a, -n.y), n);
}

// A direction uniform in solid angle over the cone around the unit `axis` with
// 1 - cos(half-angle) = oneMinusCosMax.
SB_FN vec3 sampleCone(vec3 axis, float oneMinusCosMax, vec2 u) {
  float omc = u.x * oneMinusCosMax;  // 1 - cos(theta), uniform: equal solid angle per step
  float cosTheta = 1.0f - omc;
  float sinTheta = sqrt(max(0.0f, omc * (2.0f - omc)));
  float phi = 2.0f * kPi * u.y;
  return basisAround(axis) * vec3(cos(phi) * sinTheta, sin(phi) * sinTheta, cosTheta);
}

// 1 when the light can reach p at all: its centre is above p's horizon, p is within range and
// inside the cone. Elsewhere V = 0 and no ray is cast (the talk's skipped pixels).
SB_FN uint lightReaches(ShadowLight L, vec3 p, vec3 n) {
  if (L.type == kLightDirectional) return dot(n, -L.direction) > 0.0f ? 1u : 0u;
  vec3 d = L.position - p;
  float dist = length(d);
  if (dist > L.range || dot(n, d) <= 0.0f) return 0u;
  if ((L.type == kLightSpot || L.type == kLightRect) && dot(-d, L.direction) < L.cosCone * dist) return 0u;
  return 1u;
}

// The reason lightReaches gave 0, for the skipped-ray counters: 1 faces away, 2 out of range,
// 3 outside the cone; 0 when the light reaches p.
SB_FN uint skipReason(ShadowLight L, vec3 p, vec3 n) {
  if (L.type == kLightDirectional) return dot(n, -L.direction) > 0.0f ? 0u : 1u;
  vec3 d = L.position - p;
  float dist = length(d);
  if (dot(n, d) <= 0.0f) return 1u;
  if (dist > L.range) return 2u;
  if ((L.type == kLightSpot || L.type == kLightRect) && dot(-d, L.direction) < L.cosCone * dist) return 3u;
  return 0u;
}

// A shadow ray from p towards the light for the random pair u. Directional: uniform over the sun's
// cone, unbounded. Spot and point: uniform over the cone the sphere subtends, ending at the sphere.
// Rect: a point uniform over the rectangle. Samples below p's horizon come back blocked.
SB_FN ShadowRay sampleLight(ShadowLight L, vec3 p, vec3 n, vec2 u) {
  ShadowRay r;
  if (L.type == kLightDirectional) {
    r.direction = sampleCone(-L.direction, L.oneMinusCosHalfAngle, u);
    r.tMax = kRayInfinity;
  } else if (L.type == kLightRect) {
    vec3 q = L.position + (u.x - 0.5f) * L.size.x * L.right + (u.y - 0.5f) * L.size.y * L.up;
    vec3 d = q - p;
    r.tMax = length(d);
    r.direction = d / r.tMax;
  } else {
    vec3 d = L.position - p;
    float dist = length(d);
    vec3 axis = d / dist;
    if (L.radius <= 0.0f || dist <= L.radius) {
      // A point light, or p inside the sphere: one direction, to the centre.
      r.direction = axis;
      r.tMax = L.radius <= 0.0f ? dist : 0.0f;
    } else {
      float sinMax2 = (L.radius * L.radius) / (dist * dist);
      // 1 - cos(theta_max) = 1 - sqrt(1 - s^2) = s^2 / (1 + sqrt(1 - s^2)), without cancellation.
      float omc = sinMax2 / (1.0f + sqrt(max(0.0f, 1.0f - sinMax2)));
      r.direction = sampleCone(axis, omc, u);
      // The near intersection with the sphere: t = D cos - sqrt(r^2 - D^2 sin^2).
      float cosT = dot(r.direction, axis);
      float h = L.radius * L.radius - dist * dist * (1.0f - cosT * cosT);
      r.tMax = dist * cosT - sqrt(max(0.0f, h));
    }
  }
  if (dot(r.direction, n) <= 0.0f) r.tMax = -1.0f;
  return r;
}

// The talk's TranslucentAnyHit: a layer takes `weight` (1/3) of the light; below 0.01 the ray is
// fully blocked. Returns the new visibility; 0 means accept the hit and end the search.
SB_FN float translucentLayer(float visibility, float weight) {
  float v = visibility - weight;
  return v < 0.01f ? 0.0f : v;
}

SB_CONST float kTranslucentLayerWeight = 1.0f / 3.0f;

// Nearest texel with repeat wrap, no mips: how both renderers read alpha for the alpha test.
SB_FN ivec2 texelCoord(vec2 uv, ivec2 size) {
  vec2 f = uv - floor(uv);
  return min(ivec2(f * vec2(size)), size - ivec2(1));
}

#ifdef __cplusplus
static_assert(sizeof(ShadowLight) == 80, "ShadowLight must match its std430 layout");
}  // namespace sb::shared
#endif
#undef SB_FN
#undef SB_CONST

#endif  // SB_SHARED_SAMPLING_H
