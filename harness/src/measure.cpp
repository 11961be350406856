#include "shadowbench/harness/measure.h"

#include "shadowbench/harness/blend_seam.h"
#include "shadowbench/harness/counter_accounting.h"
#include "shadowbench/harness/flip.h"
#include "shadowbench/harness/frame_loop.h"
#include "shadowbench/harness/lag.h"
#include "shadowbench/harness/reprojection.h"
#include "shadowbench/harness/temporal_metrics.h"
#include "shadowbench/vocabulary/metric_catalogue.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <optional>

namespace sb {

namespace {

std::string lightSuffix(uint32_t light) { return "/light" + std::to_string(light); }

// The renderer's channel for a buffer, or null when it wrote none.
const std::vector<float>* bufferChannel(const ChannelImage& img, BufferName b, uint32_t light) {
  // None for final (no writer yet; the parser refuses gates on it) and accumulated (not a frame's
  // buffer: see accumulatedMetrics).
  const std::optional<LightChannel> c = sb::bufferChannel(b);
  return c ? img.find(channelName(*c, light)) : nullptr;
}

// The regions of this scenario and light: its reference's depths are NDC depths of its camera, and the
// blend regions are where MeasureOptions::bands (else the scenario itself) puts the light's band.
RegionOptions regionOptions(const Scenario& s, const MeasureOptions& o, uint32_t light) {
  RegionOptions r = o.regions;
  r.nearZ = s.camera.nearZ;
  r.farZ = s.camera.farZ;
  const ShadowMapSettings& sm = (o.bands ? *o.bands : s).renderer.shadowMaps;
  if (sm.hybrid()) r.blend = RegionOptions::Band{sm.distanceOf(light), sm.distanceOf(light) + sm.blendWidthOf(light)};
  return r;
}

// Every region, less the blend regions where no band is measured: they would be empty, and their
// metrics a column of nulls on every scenario without the hybrid.
std::vector<Region> measuredRegions(const Scenario& s, const MeasureOptions& o) {
  std::vector<Region> out;
  const bool band = (o.bands ? *o.bands : s).renderer.shadowMaps.hybrid();
  for (const auto& e : regionNames())
    if (band || !isBlendRegion(e.value)) out.push_back(e.value);
  return out;
}

// Averages per-frame values, or takes the largest for the metrics that are maxima by definition.
void accumulate(MetricMap& out, const std::string& key, const std::vector<MetricValue>& perFrame, bool isMax) {
  double acc = isMax ? -1e300 : 0.0;
  size_t n = 0;
  for (const MetricValue& v : perFrame) {
    if (!v.value) {
      out[key] = v;  // one frame without a value makes the metric null, with that frame's reason
      return;
    }
    acc = isMax ? std::max(acc, *v.value) : acc + *v.value;
    ++n;
  }
  out[key] = n == 0 ? MetricValue::none("no frame has a reference") : MetricValue::of(isMax ? acc : acc / static_cast<double>(n));
}

// Whether MeasureOptions::only wants a key of a metric `of` accepts, on `buffer` (any when none).
template <typename Of>
bool wants(const MeasureOptions& o, Of of, std::optional<BufferName> buffer = std::nullopt) {
  if (!o.only) return true;
  for (const std::string& key : *o.only) {
    const std::string_view k(key);
    const size_t slash = k.find('/');
    if (!of(k.substr(0, slash))) continue;
    if (!buffer || (slash != std::string_view::npos && k.substr(slash + 1).starts_with(std::string(toString(*buffer)) + "/"))) return true;
  }
  return false;
}

bool wants(const MeasureOptions& o, std::initializer_list<std::string_view> metrics) {
  return wants(o, [&](std::string_view name) { return std::find(metrics.begin(), metrics.end(), name) != metrics.end(); });
}

bool isImageMetric(std::string_view name) {
  const MetricInfo* info = findMetric(name);
  return info && info->kind == MetricKind::Image;
}

bool isFlipMetric(std::string_view name) { return isImageMetric(name) && name.starts_with("flip_"); }

// Every per-region image metric of `buffer` (against another renderer buffer, where given: FLIP is
// then not taken) null with the reason, so a gate on any of them is inconclusive with it.
void noImageMetrics(MetricMap& out, const std::vector<Region>& regions, BufferName buffer, uint32_t light,
                    std::optional<BufferName> against, const std::string& why) {
  for (Region region : regions)
    for (const MetricInfo& info : metricCatalogue())
      if (info.kind == MetricKind::Image && info.perRegion && !(against && isFlipMetric(info.name)))
        out[metricKey(info.name, buffer, region, light, against)] = MetricValue::none(why);
}

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// The reference's half of FLIP, done again only when a frame's reference differs in its bytes from
// the last one's: a still view's references are the same image at every frame.
struct FlipReferenceCache {
  const std::vector<float>* from = nullptr;
  std::optional<FlipReference> prepared;

  const FlipReference& of(const std::vector<float>& v, uint32_t w, uint32_t h, const FlipOptions& o) {
    if (!from || !sameBytes(*from, v)) {
      prepared.emplace(greyFromLinear(v, w, h), o);
      from = &v;
    }
    return *prepared;
  }
};

// The regions' masks, made again only when a frame's reference V, coverage or depth differ in their
// bytes from the last one's.
struct RegionMaskCache {
  std::vector<Region> list;  // the regions measured, in the order of `masks`
  RegionOptions options;
  uint32_t light = 0;        // whose hitT makes the contact region
  const std::vector<float> *v = nullptr, *coverage = nullptr, *depth = nullptr, *rendered = nullptr, *hitT = nullptr;
  std::vector<RegionMask> masks;

  // `frame`: the rendered frame the masks are for, whose own depth bounds the blend regions too.
  const std::vector<RegionMask>& of(const std::vector<float>& refV, const ChannelImage& ref, const Scenario& s, const ChannelImage& frame) {
    const std::vector<float>& c = ref.at(kCoverageChannel);
    const std::vector<float>& d = ref.at(kDepthChannel);
    const std::vector<float>* r = options.blend ? frame.find(kDepthChannel) : nullptr;
    const std::vector<float>* t = ref.find(channelName(LightChannel::HitT, light));
    auto same = [](const std::vector<float>* a, const std::vector<float>* b) { return a == b || (a && b && sameBytes(*a, *b)); };
    if (!v || !sameBytes(*v, refV) || !sameBytes(*coverage, c) || !sameBytes(*depth, d) || !same(r, rendered) || !same(t, hitT)) {
      masks.clear();
      for (Region region : list) masks.push_back(regionMask(region, refV, c, d, s.width, s.height, options, r, t));
      v = &refV, coverage = &c, depth = &d, rendered = r, hitT = t;
    }
    return masks;
  }
};

// Per light, what the sections derive from a reference frame, shared between them: the image
// metrics' frames, the accumulated buffer and the temporal statistics all start from the same
// reference in a still view.
struct ReferenceDerived {
  FlipReferenceCache flip;
  RegionMaskCache regions;
};

void imageMetricsAllRegions(const Scenario& s, const Measurements& m, const MeasureOptions& o, std::vector<ReferenceDerived>& derived,
                            MetricMap& out) {
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    FlipReferenceCache& flipReference = derived[light].flip;
    RegionMaskCache& regions = derived[light].regions;
    for (BufferName buffer : {BufferName::Visibility, BufferName::Denoised, BufferName::Shadowmap, BufferName::Raytraced}) {
      const bool ppd = buffer == BufferName::Visibility && wants(o, {"flip_ppd"});
      if (!wants(o, isImageMetric, buffer) && !ppd) continue;
      const bool flip = wants(o, isFlipMetric, buffer) || ppd;
      std::map<std::string, std::vector<MetricValue>> perFrame;  // key -> one value per referenced frame
      bool wrote = true;
      for (const auto& [k, ref] : m.references) {
        if (k >= m.frames.size()) continue;
        const std::vector<float>* test = bufferChannel(m.frames[k].buffers, buffer, light);
        const std::vector<float>* refV = ref.buffers.find(channelName(LightChannel::Visibility, light));
        if (!test || !refV) {
          wrote = false;
          break;
        }
        // FLIP's error map is one per frame; the regions only choose which pixels are pooled.
        std::vector<float> flipMap;
        if (flip) flipMap = flipErrorMap(flipReference.of(*refV, s.width, s.height, o.flip), greyFromLinear(*test, s.width, s.height));
        const std::vector<RegionMask>& masks = regions.of(*refV, ref.buffers, s, m.frames[k].buffers);
        for (size_t r = 0; r < regions.list.size(); ++r) {
          const Region region = regions.list[r];
          const RegionMask& mask = masks[r];
          for (auto& [name, value] : imageMetrics(*test, *refV, mask, s.width, s.height, o.image))
            perFrame[metricKey(name, buffer, region, light)].push_back(value);
          if (!flip) continue;
          for (auto& [name, value] : flipMetrics(flipMap, mask, o.flip)) {
            if (name == "flip_ppd") out["flip_ppd"] = value;
            else perFrame[metricKey(name, buffer, region, light)].push_back(value);
          }
        }
      }
      if (!wrote) {
        if (buffer != BufferName::Visibility) continue;
        noImageMetrics(out, regions.list, buffer, light, std::nullopt, "the renderer or the reference wrote no visibility for this light");
        continue;
      }
      for (auto& [key, values] : perFrame) {
        const MetricInfo* info = findMetric(key.substr(0, key.find('/')));
        accumulate(out, key, values, info && info->aggregation == Aggregation::MaxOverFrames);
      }
    }
  }
}

// Which renderer buffers are compared with which, beside the reference: the hybrid's three (the blend
// against each technique, and the techniques against each other) and whatever a gate asks `against`.
std::vector<std::pair<BufferName, BufferName>> againstPairs(const Scenario& s, const MeasureOptions& o) {
  std::vector<std::pair<BufferName, BufferName>> pairs;
  auto add = [&](BufferName b, BufferName a) {
    if (std::find(pairs.begin(), pairs.end(), std::pair{b, a}) != pairs.end()) return;
    const std::string token = "/" + std::string(toString(b)) + "-against-" + std::string(toString(a)) + "/";
    if (o.only && std::none_of(o.only->begin(), o.only->end(), [&](const std::string& k) { return k.find(token) != std::string::npos; }))
      return;
    pairs.emplace_back(b, a);
  };
  if (s.renderer.shadowMaps.hybrid()) {
    add(BufferName::Visibility, BufferName::Raytraced);
    add(BufferName::Visibility, BufferName::Shadowmap);
    add(BufferName::Shadowmap, BufferName::Raytraced);
  }
  for (const GateSpec& g : s.gates)
    if (g.against) add(g.buffer, *g.against);
  return pairs;
}

// Image metrics of one renderer buffer against another, in the reference's regions, at the frames with
// a reference; FLIP stays a comparison with the reference.
void againstMetrics(const Scenario& s, const Measurements& m, const MeasureOptions& o, std::vector<ReferenceDerived>& derived,
                    MetricMap& out) {
  const auto pairs = againstPairs(s, o);
  for (uint32_t light = 0; light < s.lights.size() && !pairs.empty(); ++light) {
    RegionMaskCache& regions = derived[light].regions;
    for (const auto& [buffer, against] : pairs) {
      std::map<std::string, std::vector<MetricValue>> perFrame;
      std::optional<std::string> missing;
      for (const auto& [k, ref] : m.references) {
        if (k >= m.frames.size()) continue;
        const std::vector<float>* test = bufferChannel(m.frames[k].buffers, buffer, light);
        const std::vector<float>* other = bufferChannel(m.frames[k].buffers, against, light);
        const std::vector<float>* refV = ref.buffers.find(channelName(LightChannel::Visibility, light));
        if (!test || !other || !refV) {
          missing = std::string("frame ") + std::to_string(k) + " has no " + std::string(toString(!test ? buffer : !other ? against : BufferName::Visibility)) +
                    (refV ? "" : " in its reference") + " for this light";
          break;
        }
        const std::vector<RegionMask>& masks = regions.of(*refV, ref.buffers, s, m.frames[k].buffers);
        for (size_t r = 0; r < regions.list.size(); ++r)
          for (auto& [name, value] : imageMetrics(*test, *other, masks[r], s.width, s.height, o.image))
            perFrame[metricKey(name, buffer, regions.list[r], light, against)].push_back(value);
      }
      if (missing) {
        noImageMetrics(out, regions.list, buffer, light, against, *missing);
        continue;
      }
      for (auto& [key, values] : perFrame) {
        const MetricInfo* info = findMetric(key.substr(0, key.find('/')));
        accumulate(out, key, values, info && info->aggregation == Aggregation::MaxOverFrames);
      }
    }
  }
}

// The hybrid's seam: how abruptly `visibility` goes from the rays' V to the maps' across the band.
void blendSeams(const Scenario& s, const Measurements& m, const MeasureOptions& o, std::vector<ReferenceDerived>& derived, MetricMap& out) {
  if (!wants(o, {"blend_seam"})) return;
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    const std::optional<RegionOptions::Band>& band = derived[light].regions.options.blend;
    if (!band) continue;
    BlendProfile profile(*band);
    std::optional<std::string> missing;
    for (const auto& [k, ref] : m.references) {
      if (k >= m.frames.size()) continue;
      const ChannelImage& f = m.frames[k].buffers;
      const std::vector<float>* hybrid = bufferChannel(f, BufferName::Visibility, light);
      const std::vector<float>* rays = bufferChannel(f, BufferName::Raytraced, light);
      const std::vector<float>* maps = bufferChannel(f, BufferName::Shadowmap, light);
      if (!hybrid || !rays || !maps) {
        missing = "frame " + std::to_string(k) + " has no " + (!hybrid ? "visibility" : !rays ? "raytraced" : "shadowmap") +
                  " buffer for this light: the band's profile needs the hybrid and both techniques";
        break;
      }
      // Binned by the renderer's own depth where it wrote one: the weights are the renderer's.
      const std::vector<float>* depth = f.find(kDepthChannel);
      const std::vector<float>* coverage = f.find(kCoverageChannel);
      if (!depth || !coverage) depth = &ref.buffers.at(kDepthChannel), coverage = &ref.buffers.at(kCoverageChannel);
      profile.add(*hybrid, *rays, *maps, *coverage, viewDepths(*depth, derived[light].regions.options));
    }
    out[metricKey("blend_seam", BufferName::Visibility, Region::All, light)] = missing ? MetricValue::none(*missing) : profile.seam();
  }
}

// The mean of the timed frames against the reference, for a still scenario: the converged estimate,
// whose error is the renderer's bias (a light sampled at the wrong size, a miscounted layer) with
// the noise of single frames averaged away.
void accumulatedMetrics(const Scenario& s, const Measurements& m, const MeasureOptions& o, std::vector<ReferenceDerived>& derived,
                        MetricMap& out) {
  if (m.references.empty() || m.frames.empty() || !wants(o, isImageMetric, BufferName::Accumulated)) return;
  const bool flip = wants(o, isFlipMetric, BufferName::Accumulated);
  const ReferenceFrame& ref = m.references.begin()->second;
  bool still = s.still();
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    std::string channel = channelName(LightChannel::Visibility, light);
    const std::vector<float>* refV = ref.buffers.find(channel);
    std::vector<double> sum;
    size_t frames = 0;
    for (const RenderedFrame& f : m.frames) {
      const std::vector<float>* v = f.buffers.find(channel);
      if (!v) break;
      sum.resize(v->size(), 0.0);
      for (size_t i = 0; i < v->size(); ++i) sum[i] += (*v)[i];
      ++frames;
    }
    if (!still || !refV || frames < m.frames.size()) {
      MetricValue why = MetricValue::none(!still ? "the view changes: frames cannot be averaged"
                                                 : "a frame or the reference has no visibility for this light");
      for (Region region : derived[light].regions.list)
        for (const char* name : {"rmse", "mean_abs_error", "max_abs_error", "flip_mean"})
          out[metricKey(name, BufferName::Accumulated, region, light)] = why;
      continue;
    }
    std::vector<float> mean(sum.size());
    for (size_t i = 0; i < sum.size(); ++i) mean[i] = static_cast<float>(sum[i] / static_cast<double>(frames));
    std::vector<float> flipMap;
    if (flip) flipMap = flipErrorMap(derived[light].flip.of(*refV, s.width, s.height, o.flip), greyFromLinear(mean, s.width, s.height));
    const std::vector<RegionMask>& masks = derived[light].regions.of(*refV, ref.buffers, s, m.frames.front().buffers);
    for (size_t r = 0; r < derived[light].regions.list.size(); ++r) {
      const Region region = derived[light].regions.list[r];
      const RegionMask& mask = masks[r];
      for (auto& [name, value] : imageMetrics(mean, *refV, mask, s.width, s.height, o.image))
        out[metricKey(name, BufferName::Accumulated, region, light)] = value;
      if (!flip) continue;
      for (auto& [name, value] : flipMetrics(flipMap, mask, o.flip))
        if (name != "flip_ppd") out[metricKey(name, BufferName::Accumulated, region, light)] = value;
    }
  }
}

// The buffers the temporal statistics follow: the rays' visibility always, the shadow maps' where the
// scenario renders them (cascade shimmer is theirs).
constexpr BufferName kTemporalBuffers[] = {BufferName::Visibility, BufferName::Shadowmap};

bool isTemporalStat(std::string_view name) {
  return name == "temporal_std_mean" || name == "temporal_std_p99" || name == "temporal_change_mean" || name == "temporal_std_excess";
}

void temporal(const Scenario& s, const Measurements& m, const MeasureOptions& o, std::vector<ReferenceDerived>& derived, MetricMap& out) {
  if (m.references.empty() || m.frames.size() < 2) return;
  if (!wants(o, isTemporalStat)) return;
  const ReferenceFrame& first = m.references.begin()->second;
  bool still = s.still();
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    const std::vector<float>* refV = first.buffers.find(channelName(LightChannel::Visibility, light));
    if (!refV) continue;
    std::vector<std::vector<float>> refFrames;
    for (const auto& [k, r] : m.references)
      if (const auto* c = r.buffers.find(channelName(LightChannel::Visibility, light))) refFrames.push_back(*c);
    const std::vector<RegionMask>& masks = derived[light].regions.of(*refV, first.buffers, s, m.frames.front().buffers);
    for (BufferName buffer : kTemporalBuffers) {
      if (!wants(o, isTemporalStat, buffer)) continue;
      std::vector<std::vector<float>> frames;
      for (const RenderedFrame& f : m.frames) {
        if (const auto* c = bufferChannel(f.buffers, buffer, light)) frames.push_back(*c);
      }
      if (buffer != BufferName::Visibility && frames.size() < m.frames.size()) continue;  // not written this run
      for (size_t r = 0; r < derived[light].regions.list.size(); ++r) {
        const Region region = derived[light].regions.list[r];
        const RegionMask& mask = masks[r];
        TemporalStats renderer = temporalStats(frames, mask);
        TemporalStats reference;
        if (refFrames.size() >= 2) {
          reference = temporalStats(refFrames, mask);
        } else if (still) {
          // A still view's reference does not change: its own flicker is zero by construction.
          reference.stdMean = reference.stdP99 = reference.changeMean = MetricValue::of(0.0);
        } else {
          reference.stdMean = MetricValue::none("the view changes and only one frame has a reference");
        }
        for (auto& [name, value] : temporalMetrics(renderer, reference)) out[metricKey(name, buffer, region, light)] = value;
      }
    }
  }
}

// Lag over the whole covered image: masks from one frame would not fit the others once things move.
void lag(const Scenario& s, const Measurements& m, const MeasureOptions& o, MetricMap& out) {
  if (!wants(o, {"lag_frames"})) return;
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    std::string key = metricKey("lag_frames", BufferName::Visibility, Region::All, light);
    if (s.still()) {
      out[key] = MetricValue::none("nothing moves in this scenario: no lag to measure");
      continue;
    }
    std::vector<std::vector<float>> rendered, truth, coverage;
    std::string channel = channelName(LightChannel::Visibility, light);
    for (uint32_t k = 0; k < m.frames.size(); ++k) {
      auto ref = m.references.find(k);
      const std::vector<float>* v = m.frames[k].buffers.find(channel);
      if (ref == m.references.end() || !v || !ref->second.buffers.find(channel)) break;
      rendered.push_back(*v);
      truth.push_back(ref->second.buffers.at(channel));
      coverage.push_back(ref->second.buffers.at(kCoverageChannel));
    }
    if (rendered.size() < m.frames.size()) {
      out[key] = MetricValue::none("lag needs a reference at every timed frame (reference.frames)");
      continue;
    }
    out[key] = estimateLag(rendered, truth, coverage).frames;
  }
}

// For a moving camera: change along the renderer's motion vectors, disoccluded pixels left out.
void reprojected(const Scenario& s, const Measurements& m, const MeasureOptions& o, MetricMap& out) {
  if (!s.camera.moving() || m.frames.size() < 2) return;
  if (!wants(o, {"temporal_reprojected_change", "temporal_reprojected_excess", "disoccluded_share"})) return;
  auto none = [&](const std::string& why) {
    out["disoccluded_share"] = MetricValue::none(why);
    for (uint32_t light = 0; light < s.lights.size(); ++light)
      for (BufferName buffer : kTemporalBuffers)
        if (buffer == BufferName::Visibility || m.frames.front().buffers.find(channelName(*sb::bufferChannel(buffer), light)))
          for (const char* name : {"temporal_reprojected_change", "temporal_reprojected_excess"})
            out[metricKey(name, buffer, Region::All, light)] = MetricValue::none(why);
  };
  std::vector<std::vector<int64_t>> maps(m.frames.size());
  for (uint32_t k = 1; k < m.frames.size(); ++k) {
    auto cur = m.references.find(k), prev = m.references.find(k - 1);
    if (cur == m.references.end() || prev == m.references.end()) return none("reprojection needs a reference at every timed frame");
    const ChannelImage& f = m.frames[k].buffers;
    const std::vector<float>* mx = f.find(channelName(VectorChannel::Motion, 0));
    const std::vector<float>* my = f.find(channelName(VectorChannel::Motion, 1));
    if (!mx || !my) return none("the renderer wrote no motion vectors (motion.X, motion.Y)");
    auto surface = [](const ChannelImage& r) {
      return SurfaceFrame{r.find(channelName(VectorChannel::Position, 0)), r.find(channelName(VectorChannel::Position, 1)),
                          r.find(channelName(VectorChannel::Position, 2)), r.find(kCoverageChannel)};
    };
    SurfaceFrame a = surface(cur->second.buffers), b = surface(prev->second.buffers);
    if (!a.px || !a.py || !a.pz || !a.coverage || !b.px || !b.py || !b.pz || !b.coverage)
      return none("the reference wrote no world positions (P.X, P.Y, P.Z)");
    maps[k] = reprojectionMap(a, b, *mx, *my, s.width, s.height);
  }
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    const std::string truthChannel = channelName(LightChannel::Visibility, light);
    for (BufferName buffer : kTemporalBuffers) {
      const std::string channel = channelName(*sb::bufferChannel(buffer), light);
      std::vector<std::vector<float>> rendered, truth;
      for (uint32_t k = 0; k < m.frames.size(); ++k) {
        const std::vector<float>* v = m.frames[k].buffers.find(channel);
        const std::vector<float>* t = m.references.at(k).buffers.find(truthChannel);
        if (!v || !t) break;
        rendered.push_back(*v);
        truth.push_back(*t);
      }
      if (rendered.size() < m.frames.size()) continue;
      ReprojectedChange c = reprojectedChange(rendered, truth, maps);
      out[metricKey("temporal_reprojected_change", buffer, Region::All, light)] = c.renderer;
      out[metricKey("temporal_reprojected_excess", buffer, Region::All, light)] = c.excess;
      out["disoccluded_share"] = c.disoccludedShare;
    }
  }
}

void costs(const Scenario& s, const Measurements& m, MetricMap& out) {
  for (const auto& [pass, stats] : passStats(m)) out[costKey("pass_ms", pass)] = MetricValue::of(stats.medianMs);
  std::vector<double> frameMs, rays;
  for (const RenderedFrame& f : m.frames) {
    double sum = 0.0;
    for (const auto& [pass, ms] : f.passMs) sum += ms;
    frameMs.push_back(sum);
    auto it = f.counters.find("rays_cast");
    if (it != f.counters.end()) rays.push_back(it->second);
  }
  if (!frameMs.empty()) out[costKey("frame_ms")] = MetricValue::of(median(frameMs));
  if (!rays.empty()) out[costKey("rays_cast")] = MetricValue::of(median(rays));
  if (!m.frames.empty()) {
    const RenderedFrame& last = m.frames.back();
    for (const char* counter : {"as_build_ms", "as_bytes", "blas_built", "blas_refit"}) {
      auto it = last.counters.find(counter);
      if (it != last.counters.end()) out[costKey(counter)] = MetricValue::of(it->second);
    }
    const std::optional<double> rpp = raysPerCastingPixel({&last}, s.lights.size());
    out[costKey("rays_per_pixel")] = rpp ? MetricValue::of(*rpp) : MetricValue::none("no pixel cast a ray");
  }
}

void referenceNoise(const Scenario& s, const Measurements& m, MetricMap& out) {
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    double sum = 0.0;
    size_t n = 0;
    for (const auto& [k, r] : m.references) {
      const std::vector<float>* se = r.buffers.find(channelName(LightChannel::StdError, light));
      const std::vector<float>& cov = r.buffers.at(kCoverageChannel);
      if (!se) continue;
      for (size_t i = 0; i < se->size(); ++i) {
        if (covered(cov[i])) {
          sum += (*se)[i];
          ++n;
        }
      }
    }
    if (n > 0) out["reference_stderr_mean" + lightSuffix(light)] = MetricValue::of(sum / static_cast<double>(n));
  }
}

// The shares of covered pixels each side gave no ray for each reason, per light: the renderer's from
// its skip counters, the reference's from its own classification (its culled channel,
// reference/src/culling.h). On frames with a reference; the shares are averaged over them and the
// difference is the largest over lights, reasons and frames. Where both see the same positions
// (matched mode) the two can differ only at pixels on a cone's or range's very edge.
void cullingShares(const Scenario& s, const Measurements& m, MetricMap& out) {
  auto coveredIn = [](const ChannelImage& img) -> std::optional<double> {
    const std::vector<float>* c = img.find(kCoverageChannel);
    if (!c) return std::nullopt;
    return static_cast<double>(coveredPixels(*c));
  };
  std::map<std::string, std::vector<double>> shares;
  std::optional<double> largest;
  for (const auto& [k, ref] : m.references) {
    if (k >= m.frames.size()) continue;
    const RenderedFrame& f = m.frames[k];
    const std::optional<double> refCovered = coveredIn(ref.buffers);
    const double renderCovered = coveredIn(f.buffers).value_or(refCovered.value_or(0.0));
    if (!refCovered || *refCovered == 0.0 || renderCovered == 0.0) continue;
    for (uint32_t light = 0; light < s.lights.size(); ++light) {
      const std::vector<float>* culled = ref.buffers.find(channelName(LightChannel::Culled, light));
      for (const auto& [reason, code] : kSkipReasons) {
        auto counter = f.counters.find(skipCounterName(reason, light));
        if (counter == f.counters.end() || !culled) continue;
        const double rendered = counter->second / renderCovered;
        const double reference = static_cast<double>(std::count(culled->begin(), culled->end(), code)) / *refCovered;
        shares["culled_share_" + std::string(reason) + lightSuffix(light)].push_back(rendered);
        shares["reference_culled_share_" + std::string(reason) + lightSuffix(light)].push_back(reference);
        largest = std::max(largest.value_or(0.0), std::abs(rendered - reference));
      }
    }
  }
  for (const auto& [key, values] : shares)
    out[key] = MetricValue::of(std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size()));
  if (largest) out[costKey("culled_share_difference")] = MetricValue::of(*largest);
}

// The worst of every rendered frame's counter identities (counter_accounting.h); the note names it.
void counterAccounting(const Scenario& s, const Measurements& m, MetricMap& out) {
  std::optional<CounterMismatch> worst;
  for (const RenderedFrame& f : m.frames) {
    std::optional<CounterMismatch> c = counterMismatch(s, f);
    if (c && (!worst || c->share > worst->share)) worst = std::move(c);
  }
  if (!worst) {
    if (!m.frames.empty()) out[costKey("counter_mismatch")] = MetricValue::none("the renderer reports no ray counters or no coverage channel");
    return;
  }
  MetricValue v = MetricValue::of(worst->share);
  v.note = worst->what;
  out[costKey("counter_mismatch")] = std::move(v);
}

// Frame 0 against its second render: every channel the renderer wrote (visibility, hitT, rays,
// depth, normals), since a difference anywhere means the same input gave a different output.
void determinism(const Measurements& m, MetricMap& out) {
  if (!m.repeat || m.frames.empty()) return;
  const ChannelImage& a = m.frames.front().buffers;
  const ChannelImage& b = m.repeat->buffers;
  double maxDiff = 0.0;
  std::vector<uint8_t> differs(static_cast<size_t>(a.width) * a.height, 0);
  for (const std::string& name : a.names) {
    const std::vector<float>* x = a.find(name);
    const std::vector<float>* y = b.find(name);
    if (!y || y->size() != x->size()) {
      out["determinism_max_diff"] = MetricValue::none("the second render of frame 0 has no channel " + name);
      return;
    }
    for (size_t i = 0; i < x->size(); ++i) {
      float u = (*x)[i], v = (*y)[i];
      if (u == v || (std::isnan(u) && std::isnan(v))) continue;
      maxDiff = std::max(maxDiff, std::isfinite(u) && std::isfinite(v) ? std::abs(static_cast<double>(u) - v) : HUGE_VAL);
      if (i < differs.size()) differs[i] = 1;
    }
  }
  size_t count = 0;
  for (uint8_t d : differs) count += d;
  // An infinite difference (a value against a NaN) is reported as the largest finite float.
  out["determinism_max_diff"] = MetricValue::of(std::isfinite(maxDiff) ? maxDiff : 3.4e38);
  out["determinism_pixels"] = MetricValue::of(static_cast<double>(count));
}

}  // namespace

std::string metricKey(std::string_view metric, BufferName buffer, Region region, uint32_t light, std::optional<BufferName> against) {
  return std::string(metric) + "/" + std::string(toString(buffer)) + (against ? "-against-" + std::string(toString(*against)) : "") + "/" +
         std::string(toString(region)) + lightSuffix(light);
}

std::string costKey(std::string_view metric, std::string_view pass) {
  return pass.empty() ? std::string(metric) : std::string(metric) + "/" + std::string(pass);
}

std::map<std::string, PassStats> passStats(const Measurements& m) {
  std::map<std::string, PassStats> out;
  for (const RenderedFrame& f : m.frames)
    for (const auto& [pass, ms] : f.passMs) out[pass].samplesMs.push_back(ms);
  for (const auto& frame : m.timingOnlyPassMs)
    for (const auto& [pass, ms] : frame) out[pass].samplesMs.push_back(ms);
  for (auto& [pass, stats] : out) stats.medianMs = median(stats.samplesMs);
  return out;
}

MetricMap measure(const Scenario& s, const Measurements& m, const MeasureOptions& o) {
  MetricMap out;
  std::vector<ReferenceDerived> derived(s.lights.size());
  for (uint32_t light = 0; light < s.lights.size(); ++light) {
    derived[light].regions.list = measuredRegions(s, o);
    derived[light].regions.light = light;
    derived[light].regions.options = regionOptions(s, o, light);
  }
  imageMetricsAllRegions(s, m, o, derived, out);
  accumulatedMetrics(s, m, o, derived, out);
  againstMetrics(s, m, o, derived, out);
  blendSeams(s, m, o, derived, out);
  temporal(s, m, o, derived, out);
  lag(s, m, o, out);
  reprojected(s, m, o, out);
  costs(s, m, out);
  referenceNoise(s, m, out);
  cullingShares(s, m, out);
  counterAccounting(s, m, out);
  determinism(m, out);
  return out;
}

}  // namespace sb
