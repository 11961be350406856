#pragma once
// The eight-lane half of sampleLight16 (packet_sampling.h), in a header of its own so that both the
// sampler and the visibility pass compile it into their AVX2 and baseline clones. Compiled without
// contraction into fused multiply-adds on either side (CMakeLists.txt), so the same bits as
// shared::sampleLight.
#include "packet_sampling.h"

#include <algorithm>
#include <cmath>

namespace sb::reference {

SB_LANES Float8 sqrt8(Float8 x) {
  for (uint32_t i = 0; i < kHalf; ++i) x[i] = std::sqrt(x[i]);
  return x;
}

SB_LANES Float8 max0(Float8 x) { return x > 0.0f ? x : Float8{}; }  // std::max(0.0f, x), NaN and -0 included

// Lanes `lane` .. lane + 7 of sampleLight16 (samples first .. first + 7). Inline, so the visibility
// pass's own clones inline it too: a call between them left its values to be stored and read back.
SB_LANES void sampleLight8(const shared::ShadowLight& L, glm::vec3 p, glm::vec3 n, const SampleRow& row, uint32_t first,
                  uint32_t lane, PacketRays& r) {
  const Float8 ux = load8(row.ux + first), uy = load8(row.uy + first);
  Float8 dx, dy, dz, t;
  if (L.type == shared::kLightRect) {
    // shared::sampleLight's rect case, operation for operation: glm adds left to right, and
    // length(d) is sqrt((x x + y y) + z z).
    const Float8 a = (ux - 0.5f) * L.size.x, b = (uy - 0.5f) * L.size.y;
    const Float8 qx = (L.position.x + a * L.right.x + b * L.up.x) - p.x;
    const Float8 qy = (L.position.y + a * L.right.y + b * L.up.y) - p.y;
    const Float8 qz = (L.position.z + a * L.right.z + b * L.up.z) - p.z;
    t = sqrt8(qx * qx + qy * qy + qz * qz);
    dx = qx / t, dy = qy / t, dz = qz / t;
  } else if (L.type == shared::kLightDirectional) {
    // The same cone from every point: the table has the directions.
    dx = load8(row.dirX + first), dy = load8(row.dirY + first), dz = load8(row.dirZ + first);
    t = Float8{} + shared::kRayInfinity;
  } else {
    // Spot and point: the sphere seen from p, as in shared::sampleLight.
    const glm::vec3 d = L.position - p;
    const float dist = glm::length(d);
    const glm::vec3 axis = d / dist;
    if (L.radius <= 0.0f || dist <= L.radius) {
      dx = Float8{} + axis.x, dy = Float8{} + axis.y, dz = Float8{} + axis.z;
      t = Float8{} + (L.radius <= 0.0f ? dist : 0.0f);
    } else {
      const float sinMax2 = (L.radius * L.radius) / (dist * dist);
      const float omc = sinMax2 / (1.0f + std::sqrt(std::max(0.0f, 1.0f - sinMax2)));
      const float r2 = L.radius * L.radius, dist2 = dist * dist;
      const glm::mat3 B = shared::basisAround(axis);
      // coneLane, eight wide.
      const Float8 o = ux * omc;
      const Float8 cosTheta = 1.0f - o;
      const Float8 sinTheta = sqrt8(max0(o * (2.0f - o)));
      const Float8 vx = load8(row.cosPhi + first) * sinTheta, vy = load8(row.sinPhi + first) * sinTheta, vz = cosTheta;
      dx = B[0][0] * vx + B[1][0] * vy + B[2][0] * vz;
      dy = B[0][1] * vx + B[1][1] * vy + B[2][1] * vz;
      dz = B[0][2] * vx + B[1][2] * vy + B[2][2] * vz;
      const Float8 cosT = dx * axis.x + dy * axis.y + dz * axis.z;
      const Float8 h = r2 - dist2 * (1.0f - cosT * cosT);
      t = dist * cosT - sqrt8(max0(h));
    }
  }
  // Below p's horizon: blocked without tracing.
  t = dx * n.x + dy * n.y + dz * n.z <= 0.0f ? Float8{} - 1.0f : t;
  store8(r.dirX + lane, dx), store8(r.dirY + lane, dy), store8(r.dirZ + lane, dz), store8(r.tMax + lane, t);
}

}  // namespace sb::reference
