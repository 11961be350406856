#include "shadowbench/reference/occlusion_bench.h"

#include "embree_device.h"
#include "embree_scene.h"
#include "filters.h"

#include <array>
#include <limits>

namespace sb::reference {

namespace {

// Embree marks an occluded ray by setting its tfar to -inf.
constexpr float kOccluded = -std::numeric_limits<float>::infinity();

RTCRay toRtc(const OcclusionRay& r) {
  RTCRay ray{};
  ray.org_x = r.origin.x, ray.org_y = r.origin.y, ray.org_z = r.origin.z;
  ray.dir_x = r.direction.x, ray.dir_y = r.direction.y, ray.dir_z = r.direction.z;
  ray.tnear = 0.0f;
  ray.tfar = r.tMax;
  ray.mask = 0xFFFFFFFFu;
  return ray;
}

}  // namespace

struct OcclusionBench::Impl {
  Impl(const Scene& scene, const FrameGeometry& frame, std::vector<OcclusionRay> r) : embree(scene, frame) {
    setDenormalsToZero();
    for (const OcclusionRay& o : r) rays.push_back(toRtc(o));
    packets.resize((rays.size() + 15) / 16);
    valid.resize(packets.size());
    for (size_t i = 0; i < packets.size(); ++i) {
      for (uint32_t lane = 0; lane < 16; ++lane) {
        const size_t k = i * 16 + lane;
        valid[i][lane] = k < rays.size() ? -1 : 0;
        const RTCRay& ray = k < rays.size() ? rays[k] : rays[0];
        RTCRay16& p = packets[i];
        p.org_x[lane] = ray.org_x, p.org_y[lane] = ray.org_y, p.org_z[lane] = ray.org_z;
        p.dir_x[lane] = ray.dir_x, p.dir_y[lane] = ray.dir_y, p.dir_z[lane] = ray.dir_z;
        p.tnear[lane] = ray.tnear, p.tfar[lane] = ray.tfar, p.mask[lane] = ray.mask;
        p.id[lane] = lane, p.flags[lane] = 0, p.time[lane] = 0.0f;
      }
    }
    work = packets;
  }

  EmbreeScene embree;
  std::vector<RTCRay> rays;
  std::vector<RTCRay16> packets, work;  // as built, and as the last trace left them
  std::vector<std::array<int, 16>> valid;
};

OcclusionBench::OcclusionBench(const Scene& scene, const FrameGeometry& frame, std::vector<OcclusionRay> rays)
    : mImpl(std::make_unique<Impl>(scene, frame, std::move(rays))) {}

OcclusionBench::~OcclusionBench() = default;

size_t OcclusionBench::rays() const { return mImpl->rays.size(); }

size_t OcclusionBench::traceOneByOne() {
  ShadowRayState state;
  QueryContext context(Query::Shadow, &state);
  size_t blocked = 0;
  for (const RTCRay& r : mImpl->rays) {
    RTCRay ray = r;  // an occluded query overwrites tfar
    state = ShadowRayState{};
    rtcOccluded1(mImpl->embree.handle(), &context.rtc, &ray);
    blocked += ray.tfar == kOccluded ? 1 : 0;
  }
  return blocked;
}

void OcclusionBench::resetPackets() { mImpl->work = mImpl->packets; }

void OcclusionBench::tracePackets16() {
  ShadowRayState states[16];
  QueryContext context(Query::Shadow, states);
  for (size_t i = 0; i < mImpl->work.size(); ++i) {
    for (ShadowRayState& st : states) st = ShadowRayState{};
    rtcOccluded16(mImpl->valid[i].data(), mImpl->embree.handle(), &context.rtc, &mImpl->work[i]);
  }
}

size_t OcclusionBench::blockedInPackets() const {
  size_t blocked = 0;
  for (size_t i = 0; i < mImpl->work.size(); ++i)
    for (uint32_t lane = 0; lane < 16; ++lane) blocked += mImpl->valid[i][lane] && mImpl->work[i].tfar[lane] == kOccluded;
  return blocked;
}

}  // namespace sb::reference
