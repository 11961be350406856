#pragma once
// shared::sampleLight for the 16 samples of one shaded point at a time, bit-identical to calling it 16
// times (tested over the light types and many points), only faster. The shared function's sin and cos
// are a libm call per sample, and its cone is worked out again for every sample; on a simple scene
// that cost the visibility pass more than Embree's traversal. Here:
// - SampleTable works out, once a pass, everything about a sample that does not depend on the shaded
//   point: the random pair of every sample of every rotation class (sample_set.h), the sin and cos of
//   its angle, and for a directional light (the same cone from every point) its direction;
// - sampleLight16 does the per-point work once (the sphere's distance and basis) and the per-sample
//   rest as straight-line code over 16 lanes that the compiler vectorises (an AVX2 clone is picked at
//   run time where the CPU has it).
//
// sincosf16 is glibc's sincosf (the ARM Optimized Routines algorithm: one reduction by pi/2 and two
// polynomials in double) written without branches. It is bit-identical to the C library's sincosf on
// every angle the samples can give, 2 pi times a 24-bit unitFloat (all 2^24 of them are checked in
// test_packet_sampling.cpp, against whatever sincosf this machine's libm has), not beyond.
#include "shared/sampling.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace sb::reference {

inline constexpr uint32_t kPacketLanes = 16;

// The per-sample functions are built twice, for AVX2 and for the x86-64 baseline, and the CPU picks
// one when the process starts. SHADOWBENCH_BASELINE_ONLY builds the baseline alone, so that a test
// binary can check the baseline's bits on a machine that would pick AVX2.
#ifdef SHADOWBENCH_BASELINE_ONLY
#define SB_CLONES
#else
#define SB_CLONES __attribute__((target_clones("avx2", "default")))
#endif

// Eight lanes as one value (GCC's vector extension: one AVX2 register, or two SSE ones), so the
// per-sample code stays in registers whatever the compiler's vectoriser makes of a loop; elementwise
// IEEE arithmetic, the same bits as the scalar code. (Sixteen-lane values were split lane by lane
// without AVX-512.)
// Passing these by value is a different ABI in AVX code (one ymm register) and in baseline code (memory):
// an AVX2 clone that calls a baseline-built helper taking or returning one reads garbage. So every
// function with a Float8 or Int8 parameter or result is SB_LANES, always inlined into the clone that
// calls it, at every optimisation level: an unoptimised build does not inline a plain `inline`, and its
// calls crossed the two ABIs (issue 21: ASan's SEGV in load8 under the Debug build). With nothing passed
// across a call, GCC's -Wpsabi note about that ABI change does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
#define SB_LANES __attribute__((always_inline)) inline
using Float8 = float __attribute__((vector_size(32)));
using Int8 = int32_t __attribute__((vector_size(32)));
inline constexpr uint32_t kHalf = 8;

SB_LANES Float8 load8(const float* p) {
  Float8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
SB_LANES void store8(float* p, Float8 v) { std::memcpy(p, &v, sizeof v); }
SB_LANES void store8(int* p, Int8 v) { std::memcpy(p, &v, sizeof v); }

struct PacketRays {
  alignas(32) float dirX[kPacketLanes];
  alignas(32) float dirY[kPacketLanes];
  alignas(32) float dirZ[kPacketLanes];
  alignas(32) float tMax[kPacketLanes];  // negative: blocked without tracing, as shared::sampleLight says
};

// For angles 2 pi * k / 2^24, k < 2^24 (what sampleCone computes from a unitFloat).
void sincosf16(const float* angle, float* sine, float* cosine);

// One rotation class's samples, indexed by sample: the random pair (ux, uy), sin and cos of sampleCone's
// angle 2 pi uy, and, for a directional light only, sampleCone's direction.
struct SampleRow {
  const float *ux, *uy, *sinPhi, *cosPhi;
  const float *dirX, *dirY, *dirZ;
};

// Rows padded to a multiple of 16 samples (with the pair (0, 0)), so a packet never reads past one.
class SampleTable {
 public:
  SampleTable(uint32_t samples, uint32_t lightIndex, const shared::ShadowLight& light);
  uint32_t samples() const { return mSamples; }
  SampleRow row(uint32_t rotationClass) const;

 private:
  uint32_t mSamples, mStride;
  bool mDirections;
  std::vector<float> mUx, mUy, mSin, mCos, mDirX, mDirY, mDirZ;
};

// The rays of samples first .. first + 15 of `row` from p with normal n. All 16 lanes are computed
// (straight-line code is cheaper than a shorter loop): past the row's samples they are meaningless.
PacketRays sampleLight16(const shared::ShadowLight& light, glm::vec3 p, glm::vec3 n, const SampleRow& row,
                         uint32_t first);

}  // namespace sb::reference
