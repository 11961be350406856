#include "packet_sampling.h"

#include "packet_lanes.h"
#include "sample_set.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sb::reference {

namespace {

// glibc's __sincosf_table[0] (sysdeps/ieee754/flt-32/s_sincosf_data.c): 2/pi scaled by 2^24, pi/2,
// then the cosine and sine polynomials on [-pi/4, pi/4]. Its second entry is the first with the
// cosine negated, which is the same as negating the result (negation is exact).
constexpr double kHalfPiInverse = 0x1.45F306DC9C883p+23;
constexpr double kHalfPi = 0x1.921FB54442D18p0;
constexpr double kC0 = 0x1p0, kC1 = -0x1.ffffffd0c621cp-2, kC2 = 0x1.55553e1068f19p-5, kC3 = -0x1.6c087e89a359dp-10,
                 kC4 = 0x1.99343027bf8c3p-16;
constexpr double kS1 = -0x1.555545995a603p-3, kS2 = 0x1.1107605230bc4p-7, kS3 = -0x1.994eb3774cf24p-13;

// The cone sample of shared::sampleCone for one lane, with its sin and cos given; the same float
// operations in the same order, so the same bits.
struct ConeLane {
  float x, y, z;
};

inline ConeLane coneLane(const glm::mat3& basis, float oneMinusCosMax, float ux, float sinPhi, float cosPhi) {
  const float omc = ux * oneMinusCosMax;
  const float cosTheta = 1.0f - omc;
  const float sinTheta = std::sqrt(std::max(0.0f, omc * (2.0f - omc)));
  const float vx = cosPhi * sinTheta, vy = sinPhi * sinTheta, vz = cosTheta;
  // glm's mat3 * vec3, row by row.
  return {basis[0][0] * vx + basis[1][0] * vy + basis[2][0] * vz, basis[0][1] * vx + basis[1][1] * vy + basis[2][1] * vz,
          basis[0][2] * vx + basis[1][2] * vy + basis[2][2] * vz};
}

}  // namespace

// An AVX2 clone beside the baseline one, picked when the process starts: AVX2 lanes do the double
// arithmetic four at a time. The same operations either way (no fused multiply-adds: CMakeLists.txt),
// so the same bits.
SB_CLONES void sincosf16(const float* angle, float* sine, float* cosine) {
  for (uint32_t i = 0; i < kPacketLanes; ++i) {
    const float y = angle[i];
    // glibc compares the top 12 bits of |y|: below pi/4 no reduction, below 2^-12 sin = y, cos = 1.
    const uint32_t top = (std::bit_cast<uint32_t>(y) >> 20) & 0x7ffu;
    const bool small = top < (0x3f490fdbu >> 20);
    const bool tiny = top < (0x39800000u >> 20);
    const double x0 = y;
    // reduce_fast: the quadrant n = round(y / (pi/2)) in 8.24 fixed point, x = y - n pi/2.
    const int32_t n = small ? 0 : (static_cast<int32_t>(x0 * kHalfPiInverse) + 0x800000) >> 24;
    const double reduced = small ? x0 : x0 - static_cast<double>(n) * kHalfPi;
    const double sign = (n & 3) == 1 || (n & 3) == 2 ? -1.0 : 1.0;
    const double x = reduced * sign, x2 = reduced * reduced;
    // sincosf_poly, term for term.
    const double x4 = x2 * x2, x3 = x2 * x;
    const double c2 = kC3 + x2 * kC4, s1 = kS2 + x2 * kS3, c1 = kC0 + x2 * kC1;
    const double x5 = x3 * x2, x6 = x4 * x2;
    const double s = x + x3 * kS1, c = c1 + x4 * kC2;
    const float sinPoly = static_cast<float>(s + x5 * s1);
    const float cosPoly = static_cast<float>(c + x6 * c2) * ((n & 2) ? -1.0f : 1.0f);
    const bool swap = (n & 1) != 0;
    sine[i] = tiny ? y : swap ? cosPoly : sinPoly;
    cosine[i] = tiny ? 1.0f : swap ? sinPoly : cosPoly;
  }
}

SampleTable::SampleTable(uint32_t samples, uint32_t lightIndex, const shared::ShadowLight& light)
    : mSamples(samples),
      mStride((samples + kPacketLanes - 1) / kPacketLanes * kPacketLanes),
      mDirections(light.type == shared::kLightDirectional) {
  const uint32_t classes = rotationClasses(samples);
  const size_t size = static_cast<size_t>(classes) * mStride;
  mUx.assign(size, 0.0f), mUy.assign(size, 0.0f), mSin.assign(size, 0.0f), mCos.assign(size, 1.0f);
  if (mDirections) mDirX.assign(size, 0.0f), mDirY.assign(size, 0.0f), mDirZ.assign(size, 1.0f);
  const glm::mat3 basis = shared::basisAround(-light.direction);
  for (uint32_t c = 0; c < classes; ++c) {
    const glm::uvec2 rotation = classRotation(c, lightIndex);
    for (uint32_t first = 0; first < samples; first += kPacketLanes) {
      const size_t at = static_cast<size_t>(c) * mStride + first;
      const uint32_t lanes = std::min(kPacketLanes, samples - first);
      float phi[kPacketLanes] = {};
      for (uint32_t i = 0; i < lanes; ++i) {
        const glm::vec2 u = stratifiedSample(first + i, rotation);
        mUx[at + i] = u.x, mUy[at + i] = u.y;
        // sampleCone's `2.0f * kPi * u.y`: the constant folds first, as it does there.
        phi[i] = (2.0f * shared::kPi) * u.y;
      }
      float s[kPacketLanes], co[kPacketLanes];
      sincosf16(phi, s, co);
      for (uint32_t i = 0; i < lanes; ++i) {
        mSin[at + i] = s[i], mCos[at + i] = co[i];
        if (!mDirections) continue;
        const ConeLane d = coneLane(basis, light.oneMinusCosHalfAngle, mUx[at + i], s[i], co[i]);
        mDirX[at + i] = d.x, mDirY[at + i] = d.y, mDirZ[at + i] = d.z;
      }
    }
  }
}

SampleRow SampleTable::row(uint32_t rotationClass) const {
  const size_t at = static_cast<size_t>(rotationClass) * mStride;
  if (!mDirections) return {&mUx[at], &mUy[at], &mSin[at], &mCos[at], nullptr, nullptr, nullptr};
  return {&mUx[at], &mUy[at], &mSin[at], &mCos[at], &mDirX[at], &mDirY[at], &mDirZ[at]};
}

SB_CLONES PacketRays sampleLight16(const shared::ShadowLight& L, glm::vec3 p,
                                                                         glm::vec3 n, const SampleRow& row,
                                                                         uint32_t first) {
  PacketRays r;
  sampleLight8(L, p, n, row, first, 0, r);
  sampleLight8(L, p, n, row, first + kHalf, kHalf, r);
  return r;
}

}  // namespace sb::reference
