#pragma once
// The random pairs of a pixel's light samples: the first two dimensions of the Sobol sequence, a
// (0, 2)-sequence (every power-of-two prefix is stratified in every elementary interval), shifted
// per pixel and light by a Cranley-Patterson rotation from a small set drawn with the shared PCG
// hash (sampleRotation). The shift is added in 32-bit fixed point (a toroidal shift mod 1), then
// shared::unitFloat keeps 24 bits, so the pairs are in [0, 1) exactly as the renderer's randomSquare
// gives them to shared::sampleLight.
#include "shared/sampling.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace sb::reference {

inline uint32_t reverseBits(uint32_t v) {
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
  v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
  return (v >> 16) | (v << 16);
}

// Sobol's second dimension (Kollig and Keller, "Efficient Multidimensional Sampling", 2002).
inline uint32_t sobolSecond(uint32_t index) {
  uint32_t r = 0;
  for (uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1) {
    if (index & 1u) r ^= v;
  }
  return r;
}

// How many rotations a pass draws from (below): a power of two, fewer for long sample sets, so the
// pass's table of samples (packet_sampling.h: about 28 bytes a sample) stays near 3.5 MiB.
inline uint32_t rotationClasses(uint32_t samples) {
  uint32_t k = 1024;
  while (k > 16 && static_cast<uint64_t>(k) * samples > (1u << 17)) k >>= 1;
  return k;
}

// The Cranley-Patterson rotation of class c: one of rotationClasses(N) per light, so every sample a
// pass can take is worked out once a pass (SampleTable) instead of once a ray.
inline glm::uvec2 classRotation(uint32_t rotationClass, uint32_t light) {
  const uint32_t a = shared::pcgHash(rotationClass ^ shared::pcgHash(light + 0x9E3779B9u));
  return {a, shared::pcgHash(a)};
}

struct PixelRotation {
  glm::uvec2 rotation;     // added to the Sobol points
  uint32_t rotationClass;  // the SampleTable row it belongs to
};

// Depends on the pixel and the light, so neither neighbours nor lights share an error (two pixels
// share a rotation with odds 1 in rotationClasses(N), and even then their points and so their rays
// differ); not on the frame, so a still view gives the same reference every frame (docs/metrics.md:
// the reference's own temporal variation is zero for a still view).
inline PixelRotation sampleRotation(uint32_t pixelIndex, uint32_t light, uint32_t samples) {
  const uint32_t h = shared::pcgHash(pixelIndex ^ shared::pcgHash(light + 0x7F4A7C15u));
  const uint32_t c = h & (rotationClasses(samples) - 1u);
  return {classRotation(c, light), c};
}

inline glm::uvec2 sobolPoint(uint32_t index) { return {reverseBits(index), sobolSecond(index)}; }

inline glm::vec2 rotatedSample(glm::uvec2 point, glm::uvec2 rotation) {
  return {shared::unitFloat(point.x + rotation.x), shared::unitFloat(point.y + rotation.y)};
}

inline glm::vec2 stratifiedSample(uint32_t index, glm::uvec2 rotation) { return rotatedSample(sobolPoint(index), rotation); }

}  // namespace sb::reference
