#include "shadow_pass.h"

#include "filters.h"
#include "packet_lanes.h"
#include "sample_set.h"

#include "shared/ray_origin.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <cstdlib>

namespace sb::reference {

namespace {

constexpr uint32_t kPacket = 16;

float offsetCoordinate(float p, float n) {
  constexpr float kOrigin = 1.0f / 32.0f;
  constexpr float kFloatScale = 1.0f / 65536.0f;
  constexpr float kIntScale = 256.0f;
  if (std::fabs(p) < kOrigin) return p + kFloatScale * n;
  const auto ulps = static_cast<int32_t>(kIntScale * n);
  return std::bit_cast<float>(std::bit_cast<int32_t>(p) + (p < 0.0f ? -ulps : ulps));
}

struct ShadedPoint {
  glm::vec3 p, n;
  glm::vec3 origin;  // where the rays start
  glm::vec3 from;    // the point sampleLight is given (the renderer samples from p, not its origin)
  PixelRotation rotation;
};

uint32_t sampleCount(const ShadowSettings& s) { return std::max(1u, s.samples); }

// The shaded point of pixel i, or false where V = 0 by rule (background, or the light cannot reach).
bool shadedPoint(const GBuffer& g, size_t i, const shared::ShadowLight& light, const ShadowSettings& s, ShadedPoint& out) {
  if (g.coverage[i] == 0.0f) return false;
  out.p = g.position[i];
  out.n = g.normal[i];
  if (shared::lightReaches(light, out.p, out.n) == 0u) return false;
  if (s.origins == Origins::Renderer) {
    out.origin = shared::offsetRayOrigin(out.p, out.n, s.normalOffset);
    out.from = out.p;
  } else {
    out.origin = offsetOrigin(out.p, out.n);
    out.from = out.origin;
  }
  out.rotation = sampleRotation(static_cast<uint32_t>(i), s.light, sampleCount(s));
  return true;
}

// The packet fields that stay the same for all of a tile's rays.
void initPacket(RTCRay16& ray) {
  for (uint32_t lane = 0; lane < kPacket; ++lane) {
    ray.tnear[lane] = 0.0f;
    ray.mask[lane] = 0xFFFFFFFFu;
    ray.id[lane] = lane;
    ray.flags[lane] = 0;
    ray.time[lane] = 0.0f;
  }
}

void setOrigin(RTCRay16& ray, glm::vec3 origin) {
  for (uint32_t lane = 0; lane < kPacket; ++lane) {
    ray.org_x[lane] = origin.x;
    ray.org_y[lane] = origin.y;
    ray.org_z[lane] = origin.z;
  }
}

struct PixelEstimate {
  double mean, variance;
};

// One pixel's samples, 16 to a packet, in vector values (packet_sampling.h; an AVX2 clone beside the
// baseline one, picked when the process starts). Each lane keeps its own sums and the lanes are added
// in a fixed order. Without translucent geometry every traced sample is 0 or 1, so the sums are counts.
SB_CLONES PixelEstimate pixelVisibility(
    RTCScene scene, bool translucent, QueryContext& context, ShadowRayState* states, RTCRay16& ray,
    const ShadedPoint& sp, const shared::ShadowLight& light, const SampleTable& table) {
  static_assert(kPacket == 2 * kHalf);
  constexpr Int8 kLane = {0, 1, 2, 3, 4, 5, 6, 7};
  const Float8 kNegativeInfinity = Float8{} - std::numeric_limits<float>::infinity();
  alignas(64) int valid[kPacket];
  Int8 open = {};  // per lane of a half, counting down: true is -1
  double sum[kPacket] = {}, sumSquares[kPacket] = {};
  setOrigin(ray, sp.origin);
  const SampleRow row = table.row(sp.rotation.rotationClass);
  const uint32_t samples = table.samples();
  for (uint32_t first = 0; first < samples; first += kPacket) {
    // shared::sampleLight sixteen at a time, to the bit (packet_sampling.h).
    PacketRays r;
    sampleLight8(light, sp.from, sp.n, row, first, 0, r);
    sampleLight8(light, sp.from, sp.n, row, first + kHalf, kHalf, r);
    Int8 used[2];
    for (uint32_t h = 0; h < 2; ++h) {
      const uint32_t at = h * kHalf;
      // Below the horizon or past the end: blocked without tracing.
      used[h] = (kLane + static_cast<int32_t>(first + at) < static_cast<int32_t>(samples)) & (load8(r.tMax + at) >= 0.0f);
      store8(valid + at, used[h]);
      store8(ray.dir_x + at, used[h] ? load8(r.dirX + at) : Float8{});
      store8(ray.dir_y + at, used[h] ? load8(r.dirY + at) : Float8{} + 1.0f);
      store8(ray.dir_z + at, used[h] ? load8(r.dirZ + at) : Float8{});
      store8(ray.tfar + at, used[h] ? load8(r.tMax + at) : Float8{} - 1.0f);
    }
    if (translucent) {
      for (uint32_t lane = 0; lane < kPacket; ++lane) {
        states[lane].visibility = 1.0f;
        states[lane].layerCount = 0;  // the layers past the count are never read
      }
    }
    rtcOccluded16(valid, scene, &context.rtc, &ray);
    for (uint32_t h = 0; h < 2; ++h) {
      // Embree sets tfar to -inf for an occluded ray; a translucent layer left its share in v.
      const Int8 unblocked = used[h] & (load8(ray.tfar + h * kHalf) != kNegativeInfinity);
      if (!translucent) {
        open += unblocked;
        continue;
      }
      for (uint32_t i = 0; i < kHalf; ++i) {
        const uint32_t lane = h * kHalf + i;
        const double d = unblocked[i] ? static_cast<double>(states[lane].visibility) : 0.0;
        sum[lane] += d;
        sumSquares[lane] += d * d;
      }
    }
  }
  double total = 0.0, totalSquares = 0.0;
  if (translucent) {
    for (uint32_t lane = 0; lane < kPacket; ++lane) total += sum[lane], totalSquares += sumSquares[lane];
  } else {
    int32_t count = 0;
    for (uint32_t i = 0; i < kHalf; ++i) count -= open[i];
    total = totalSquares = count;
  }
  const double n = samples;
  const double mean = total / n;
  return {mean, n > 1 ? std::max(0.0, (totalSquares - total * mean) / (n - 1)) : 0.0};
}

}  // namespace

glm::vec3 offsetOrigin(glm::vec3 p, glm::vec3 n) {
  return {offsetCoordinate(p.x, n.x), offsetCoordinate(p.y, n.y), offsetCoordinate(p.z, n.z)};
}

void traceVisibility(const EmbreeScene& scene, const GBuffer& g, const shared::ShadowLight& light,
                     const ShadowSettings& s, Progress& progress, LightBuffers& out) {
  const size_t pixels = static_cast<size_t>(g.width) * g.height;
  out.visibility.assign(pixels, 0.0f);
  out.stdError.assign(pixels, 0.0f);
  const SampleTable table(sampleCount(s), s.light, light);
  forEachTile(g.width, g.height, progress, [&](uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1) {
    ShadowRayState states[kPacket];
    // INCOHERENT although a packet holds one pixel's samples: with the COHERENT flag, Embree 3.13.5's
    // rtcOccluded16 now and then never returned on these scenes (seen here, in traversal).
    QueryContext context(Query::Shadow, states);
    alignas(64) RTCRay16 ray;
    initPacket(ray);
    for (uint32_t y = y0; y < y1; ++y) {
      for (uint32_t x = x0; x < x1; ++x) {
        const size_t i = static_cast<size_t>(y) * g.width + x;
        ShadedPoint sp;
        if (!shadedPoint(g, i, light, s, sp)) continue;
        const PixelEstimate e = pixelVisibility(scene.handle(), scene.hasTranslucent(), context, states, ray, sp, light, table);
        out.visibility[i] = static_cast<float>(e.mean);
        out.stdError[i] = static_cast<float>(std::sqrt(e.variance / table.samples()));
      }
    }
  });
  // Serial and in pixel order, so the statistics are as deterministic as the pixels.
  double total = 0.0;
  size_t count = 0;
  out.maxStdError = 0.0f;
  for (size_t i = 0; i < pixels; ++i) {
    if (g.coverage[i] == 0.0f || shared::lightReaches(light, g.position[i], g.normal[i]) == 0u) continue;
    total += out.stdError[i];
    ++count;
    out.maxStdError = std::max(out.maxStdError, out.stdError[i]);
  }
  out.meanStdError = count ? static_cast<float>(total / static_cast<double>(count)) : 0.0f;
}

void traceHitT(const EmbreeScene& scene, const GBuffer& g, const shared::ShadowLight& light,
               const ShadowSettings& s, Progress& progress, LightBuffers& out) {
  out.hitT.assign(static_cast<size_t>(g.width) * g.height, kNoBlocker);
  const uint32_t n = std::min(s.hitTSamples, sampleCount(s));
  if (n == 0) return;
  forEachTile(g.width, g.height, progress, [&](uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1) {
    QueryContext context(Query::NearestBlocker);
    for (uint32_t y = y0; y < y1; ++y) {
      for (uint32_t x = x0; x < x1; ++x) {
        const size_t i = static_cast<size_t>(y) * g.width + x;
        ShadedPoint sp;
        if (!shadedPoint(g, i, light, s, sp)) continue;
        float nearest = std::numeric_limits<float>::infinity();
        // Single rays: a few a pixel, where a 16-wide packet would run mostly empty.
        for (uint32_t k = 0; k < n; ++k) {
          const shared::ShadowRay r = shared::sampleLight(light, sp.from, sp.n, stratifiedSample(k, sp.rotation.rotation));
          if (r.tMax < 0.0f) continue;
          RTCRayHit rh{};
          rh.ray.org_x = sp.origin.x;
          rh.ray.org_y = sp.origin.y;
          rh.ray.org_z = sp.origin.z;
          rh.ray.dir_x = r.direction.x;
          rh.ray.dir_y = r.direction.y;
          rh.ray.dir_z = r.direction.z;
          rh.ray.tnear = 0.0f;
          rh.ray.tfar = r.tMax;
          rh.ray.mask = 0xFFFFFFFFu;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(scene.handle(), &context.rtc, &rh);
          if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) nearest = std::min(nearest, rh.ray.tfar);
        }
        if (nearest != std::numeric_limits<float>::infinity()) out.hitT[i] = nearest;
      }
    }
  });
}

}  // namespace sb::reference
