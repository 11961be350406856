#include "shadowbench/harness/counter_accounting.h"

#include "shadowbench/harness/regions.h"

#include <algorithm>
#include <cmath>

namespace sb {

namespace {

std::optional<double> counter(const RenderedFrame& f, const std::string& name) {
  auto it = f.counters.find(name);
  if (it == f.counters.end()) return std::nullopt;
  return it->second;
}

// |counted - expected| as a share of expected (of 1 when nothing was expected, so a stray count shows).
double miscount(double counted, double expected) { return std::abs(counted - expected) / std::max(expected, 1.0); }

}  // namespace

std::optional<CounterMismatch> counterMismatch(const Scenario& s, const RenderedFrame& f) {
  const std::optional<double> total = counter(f, "rays_cast");
  const std::vector<float>* coverage = f.buffers.find(kCoverageChannel);
  if (!total || !coverage) return std::nullopt;
  const double coveredCount = static_cast<double>(coveredPixels(*coverage));
  // Phase 1 asks one sample per casting pixel with adaptive sampling, rays_per_pixel without
  // (frame_uniforms.cpp); the rest of the rays channel is phase 2's.
  const double phase1PerPixel = s.renderer.adaptive.enabled ? 1.0 : std::max(1.0, static_cast<double>(s.renderer.raysPerPixel));
  CounterMismatch worst;
  auto consider = [&](double share, std::string what) {
    if (share > worst.share) worst = {share, std::move(what)};
  };
  double castSum = 0.0, phase1Asked = 0.0, phase2Asked = 0.0;
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    const std::string suffix = ".light" + std::to_string(light);
    const std::vector<float>* rays = f.buffers.find(channelName(LightChannel::Rays, light));
    const std::optional<double> cast = counter(f, "rays_cast" + suffix);
    const std::optional<double> below = counter(f, "samples_below_horizon" + suffix);
    if (!rays || !cast || !below) {
      consider(1.0, "light " + std::to_string(light) + " has no rays channel or no rays_cast / samples_below_horizon counter");
      continue;
    }
    double asked = 0.0, casting = 0.0;
    for (float r : *rays) {
      if (r > 0.0f) {
        asked += r;
        ++casting;
      }
    }
    double skipped = 0.0;
    for (const auto& [reason, code] : kSkipReasons) skipped += counter(f, skipCounterName(reason, light)).value_or(0.0);
    consider(miscount(*cast + *below, asked), "rays_cast" + suffix + " + samples_below_horizon" + suffix + " against the rays channel's sum");
    consider(miscount(skipped + casting, coveredCount), "skipped pixels + casting pixels of light " + std::to_string(light) + " against covered pixels");
    castSum += *cast;
    phase1Asked += casting * phase1PerPixel;
    phase2Asked += std::max(0.0, asked - casting * phase1PerPixel);
  }
  consider(miscount(*total, castSum), "rays_cast against the sum of rays_cast.light<i>");
  // Phase 1's rays cast lie between all rays less every phase-2 sample asked, and phase 1's asked.
  const double retrace = s.renderer.debug.retrace;
  const double retraced = counter(f, "rays_retraced").value_or(0.0);
  const double low = std::floor(retrace) * std::max(0.0, *total - phase2Asked);
  const double high = std::ceil(retrace) * std::min(*total, phase1Asked);
  if (retraced < low || retraced > high)
    consider(miscount(retraced, retraced < low ? low : high), "rays_retraced outside [floor, ceil] of debug.retrace times the phase-1 rays");
  return worst;
}

}  // namespace sb
