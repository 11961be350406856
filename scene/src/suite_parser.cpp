// Suite files: the top level, scenarios and their settings. Lights and geometry are in their own
// files; toJson (the way back) is in scenario_json.cpp.
#include "shadowbench/scene/suite_parser.h"

#include "shadowbench/scene/suite_keys.h"
#include "shadowbench/vocabulary/limits.h"
#include "shadowbench/vocabulary/metric_catalogue.h"
#include "suite_parse_internal.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace sb {

using namespace detail;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kMaxFrames = 100000;

constexpr EnumName<DepthMode> kDepthModes[] = {
    {"jittered", DepthMode::Jittered}, {"unjittered", DepthMode::Unjittered}, {"reconstructed", DepthMode::Reconstructed}};
constexpr EnumName<ReferenceMode> kReferenceModes[] = {{"independent", ReferenceMode::Independent},
                                                       {"matched", ReferenceMode::Matched}};
constexpr EnumName<JitterSequence> kJitterSequences[] = {{"none", JitterSequence::None}, {"halton23", JitterSequence::Halton23}};
constexpr EnumName<DebugFault> kDebugFaults[] = {{"none", DebugFault::None}, {"crash", DebugFault::Crash}, {"hang", DebugFault::Hang},
                                                {"invalid_vulkan_use", DebugFault::InvalidVulkanUse}};
constexpr EnumName<Comparison> kComparisons[] = {{"<", Comparison::Less},          {"<=", Comparison::LessEqual},
                                                 {">", Comparison::Greater},       {">=", Comparison::GreaterEqual},
                                                 {"baseline", Comparison::Baseline}};
// Buffers and regions are spelt by the vocabulary (shadowbench/vocabulary/names.h).
const std::vector<EnumName<Region>>& kRegions = regionNames();
const std::vector<EnumName<BufferName>>& kBuffers = bufferNames();
// The names a gate is offered: "final" stays in the format for TAA's output, but no pass writes it yet,
// so it is read only to be refused with that reason (unwrittenBuffer).
const std::vector<EnumName<BufferName>> kGateBuffers = [] {
  std::vector<EnumName<BufferName>> offered;
  for (const auto& b : bufferNames())
    if (b.value != BufferName::Final) offered.push_back(b);
  return offered;
}();
constexpr EnumName<CurveSweep> kCurveSweeps[] = {{"rays_per_pixel", CurveSweep::RaysPerPixel}};

// Names become file names and URL parts: letters, digits, '_', '.', '-', not starting with a symbol.
bool validName(const std::string& s) {
  auto alnum = [](char ch) { return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9'); };
  if (s.empty() || !alnum(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char ch) { return alnum(ch) || ch == '_' || ch == '.' || ch == '-'; });
}

template <class Names, class E>
std::string_view nameOf(const Names& names, E v) {
  for (const auto& e : names)
    if (e.value == v) return e.name;
  return "?";
}

template <class Names>
auto valueOf(const Names& names, std::string_view name) -> std::optional<decltype(std::begin(names)->value)> {
  for (const auto& e : names)
    if (e.name == name) return e.value;
  return std::nullopt;
}

BufferName parseBuffer(Reader& r, const Node& parent) {
  Node b = parent.child("buffer");
  if (!b.missing() && b.value() == "final") return BufferName::Final;
  return r.enumeration(parent, "buffer", BufferName::Visibility, kGateBuffers);
}

void parseResolution(Reader& r, const Node& s, Scenario& sc) {
  Node n = s.child("resolution");
  if (n.missing()) return;
  if (!r.array(n, 2, 2)) return;
  uint32_t dims[2] = {sc.width, sc.height};
  bool ok = true;
  for (size_t i = 0; i < 2; ++i) {
    Node e = n.element(i);
    const auto& v = e.value();
    if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > kMaxFrameSide) {
      r.error(e, std::string(i == 0 ? "width" : "height") + ": expected an integer in [1, " + std::to_string(kMaxFrameSide) +
                     "], got " + describe(v));
      ok = false;
    } else {
      dims[i] = v.get<uint32_t>();
    }
  }
  if (ok && static_cast<uint64_t>(dims[0]) * dims[1] > kMaxFramePixels) {
    r.error(n, std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + " is more than " + std::to_string(kMaxFramePixels) +
                   " pixels (7680x4320)");
    ok = false;
  }
  if (ok) {
    sc.width = dims[0];
    sc.height = dims[1];
  }
}

CameraPose parsePose(ParseContext& c, const Node& n, const CameraPose& def) {
  CameraPose p = def;
  p.eye = c.r.vec3(n, "eye", def.eye, true);
  p.target = c.r.vec3(n, "target", def.target, true);
  p.up = c.r.direction(n, "up", def.up);
  p.fovYDeg = static_cast<float>(c.r.number(n, "fov_y_deg", def.fovYDeg, 1.0, 170.0));
  if (glm::length(p.target - p.eye) < 1e-6f) {
    c.r.error(n.child("target"), "target must differ from eye");
  } else if (glm::length(glm::cross(glm::normalize(p.target - p.eye), p.up)) < 1e-4f) {
    c.r.error(n.has("up") ? n.child("up").path() : childPath(n.path(), "up"), "up must not be parallel to the view direction");
  }
  return p;
}

CameraTrack parseCamera(ParseContext& c, const Node& n) {
  CameraTrack cam;
  cam.keys.push_back({0.0, CameraPose{}});
  if (n.missing()) {
    c.r.error(childPath(n.path(), "camera"), "missing required camera");
    return cam;
  }
  if (!c.r.object(n, suiteKeys("camera"))) return cam;
  cam.nearZ = static_cast<float>(c.r.number(n, "near", cam.nearZ, 1e-5, 1e5));
  cam.farZ = static_cast<float>(c.r.number(n, "far", cam.farZ, 1e-3, 1e8));
  if (cam.farZ <= cam.nearZ) c.r.error(n.child("far"), "far must be greater than near");
  Node path = n.child("path");
  if (path.missing()) {
    cam.keys[0].pose = parsePose(c, n, CameraPose{});
    return cam;
  }
  for (std::string_view k : {"eye", "target", "up", "fov_y_deg"}) {
    if (n.has(k)) c.r.error(n.child(k), "a camera with a path takes its poses from the path's keys");
  }
  if (!c.r.array(path, 1, 100000)) return cam;
  cam.keys.clear();
  CameraPose prev{};
  for (size_t i = 0; i < path.value().size(); ++i) {
    Node k = path.element(i);
    if (!c.r.object(k, suiteKeys("camera.path"))) continue;
    CameraKey key{c.r.number(k, "t", 0.0, 0.0, 1e6, true), parsePose(c, k, prev)};
    if (!cam.keys.empty() && key.t <= cam.keys.back().t) c.r.error(k.child("t"), "path times must increase");
    prev = key.pose;
    cam.keys.push_back(key);
  }
  if (cam.keys.empty()) cam.keys.push_back({0.0, CameraPose{}});
  return cam;
}

void parseJitter(ParseContext& c, const Node& s, Scenario& sc) {
  Node n = s.child("jitter");
  if (n.missing() || !c.r.object(n, suiteKeys("jitter"))) return;
  sc.jitter = c.r.enumeration(n, "sequence", JitterSequence::None, kJitterSequences);
  sc.jitterLength = c.r.integer(n, "length", sc.jitterLength, 1, 1024);
}

// A number for every light, or an array with one per light (settings_in_use checks the count against
// the lights once they are merged); an empty array is the setting left off.
std::vector<float> perLight(Reader& r, const Node& parent, std::string_view key, const std::vector<float>& def) {
  Node n = parent.child(key);
  if (n.missing()) return def;
  if (n.value().is_array()) {
    std::vector<float> out;
    for (double v : r.numbers(n, 0, 64, 0.0, 1e6)) out.push_back(static_cast<float>(v));
    return out;
  }
  return {static_cast<float>(r.number(parent, key, 0.0, 0.0, 1e6))};
}

RendererSettings parseRenderer(ParseContext& c, const Node& n, const std::string& top) {
  RendererSettings rs;
  Reader& r = c.r;
  if (n.missing() || !r.object(n, suiteKeys("renderer"))) return rs;
  rs.depthMode = r.enumeration(n, "depth_mode", rs.depthMode, kDepthModes);
  rs.tileSize = r.integer(n, "tile_size", rs.tileSize, 1, 256);
  rs.raysPerPixel = r.integer(n, "rays_per_pixel", rs.raysPerPixel, 1, 64);
  rs.seedFrameIndex = r.boolean(n, "seed_frame_index", rs.seedFrameIndex);
  rs.normalOffset = static_cast<float>(r.number(n, "normal_offset", rs.normalOffset, 0.0, 10.0));
  if (Node a = n.child("adaptive"); !a.missing() && r.object(a, suiteKeys("renderer.adaptive"))) {
    rs.adaptive.enabled = r.boolean(a, "enabled", rs.adaptive.enabled);
    rs.adaptive.includeCenter = r.boolean(a, "include_center", rs.adaptive.includeCenter);
    rs.adaptive.visibilityThreshold = static_cast<float>(r.number(a, "visibility_threshold", rs.adaptive.visibilityThreshold, 0.0, 1.0));
    rs.adaptive.hitTThreshold = static_cast<float>(r.number(a, "hit_t_threshold", rs.adaptive.hitTThreshold, 0.0, 1e3));
  }
  if (Node d = n.child("denoiser"); !d.missing() && r.object(d, suiteKeys("renderer.denoiser"))) {
    rs.denoiser.enabled = r.boolean(d, "enabled", rs.denoiser.enabled);
    rs.denoiser.radius = r.integer(d, "radius", rs.denoiser.radius, 1, 32);
    rs.denoiser.edgeStopping = r.boolean(d, "edge_stopping", rs.denoiser.edgeStopping);
    rs.denoiser.depthSigma = static_cast<float>(r.number(d, "depth_sigma", rs.denoiser.depthSigma, 1e-6, 1e3));
    rs.denoiser.normalSigma = static_cast<float>(r.number(d, "normal_sigma", rs.denoiser.normalSigma, 1e-6, 1e3));
  }
  if (Node m = n.child("shadow_maps"); !m.missing() && r.object(m, suiteKeys("renderer.shadow_maps"))) {
    ShadowMapSettings& sm = rs.shadowMaps;
    sm.enabled = r.boolean(m, "enabled", sm.enabled);
    sm.cascades = r.integer(m, "cascades", sm.cascades, 1, 4);
    sm.resolution = r.integer(m, "resolution", sm.resolution, 64, 4096);
    sm.splitLambda = static_cast<float>(r.number(m, "split_lambda", sm.splitLambda, 0.0, 1.0));
    sm.maxDistance = static_cast<float>(r.number(m, "max_distance", sm.maxDistance, 0.0, 1e6));
    sm.stabilize = r.boolean(m, "stabilize", sm.stabilize);
    sm.depthBias = static_cast<float>(r.number(m, "depth_bias", sm.depthBias, 0.0, 100.0));
    sm.slopeBias = static_cast<float>(r.number(m, "slope_bias", sm.slopeBias, 0.0, 100.0));
    sm.rayTracedDistance = perLight(r, m, "ray_traced_distance", sm.rayTracedDistance);
    sm.blendWidth = perLight(r, m, "blend_width", sm.blendWidth);
  }
  if (Node d = n.child("debug"); !d.missing() && r.object(d, suiteKeys("renderer.debug"))) {
    rs.debug.alphaTest = r.boolean(d, "alpha_test", rs.debug.alphaTest);
    rs.debug.translucentLayerWeight = static_cast<float>(r.number(d, "translucent_layer_weight", rs.debug.translucentLayerWeight, 0.0, 1.0));
    rs.debug.adaptivePhase2Never = r.boolean(d, "adaptive_phase2_never", rs.debug.adaptivePhase2Never);
    rs.debug.lightSizeScale = static_cast<float>(r.number(d, "light_size_scale", rs.debug.lightSizeScale, 0.0, 10.0));
    rs.debug.coneScale = static_cast<float>(r.number(d, "cone_scale", rs.debug.coneScale, 0.0, 4.0));
    rs.debug.rangeScale = static_cast<float>(r.number(d, "range_scale", rs.debug.rangeScale, 0.0, 4.0));
    rs.debug.historyWeight = static_cast<float>(r.number(d, "history_weight", rs.debug.historyWeight, 0.0, 0.99));
    rs.debug.retrace = static_cast<float>(r.number(d, "retrace", rs.debug.retrace, 0.0, 8.0));
    rs.debug.blasRefit = r.boolean(d, "blas_refit", rs.debug.blasRefit);
    rs.debug.fault = r.enumeration(d, "fault", rs.debug.fault, kDebugFaults);
    if (Node delay = d.child("delay_ms"); !delay.missing()) {
      if (!delay.value().is_object()) {
        r.error(delay, "expected an object of pass name to milliseconds, got " + describe(delay.value()));
      } else {
        for (const auto& [pass, v] : delay.value().items()) {
          // The key table's delay_ms keys are the pass names (suite_keys.cpp).
          const std::optional<Pass> p = findPass(pass);
          if (!p) {
            r.error(childPath(delay.path(), pass), "unknown pass \"" + pass + "\"");
            continue;
          }
          if (std::string_view why = untimedReason(*p); !why.empty()) {
            r.error(childPath(delay.path(), pass), "a delay on pass \"" + pass + "\" would time a pass no frame has: " + std::string(why));
            continue;
          }
          rs.debug.delayMs[pass] = r.number(delay, pass, 0.0, 0.0, 10000.0);
        }
      }
    }
  }
  refuseUnusedRendererSettings(r, n, rs, top);
  return rs;
}

ReferenceSettings parseReference(ParseContext& c, const Node& n, uint32_t frames) {
  ReferenceSettings ref;
  if (n.missing() || !c.r.object(n, suiteKeys("reference"))) return ref;
  ref.samplesPerPixel = c.r.integer(n, "samples_per_pixel", ref.samplesPerPixel, 1, 65536);
  ref.mode = c.r.enumeration(n, "mode", ref.mode, kReferenceModes);
  ref.hitTSamples = c.r.integer(n, "hit_t_samples", std::min(ref.hitTSamples, ref.samplesPerPixel), 0, ref.samplesPerPixel);
  if (Node f = n.child("frames"); !f.missing()) {
    std::vector<double> v = c.r.numbers(f, 1, frames, 0, frames - 1.0);
    std::set<uint32_t> seen;
    for (size_t i = 0; i < v.size(); ++i) {
      auto k = static_cast<uint32_t>(v[i]);
      if (static_cast<double>(k) != v[i]) c.r.error(f.element(i), "expected a frame index, got " + describe(f.element(i).value()));
      else if (!seen.insert(k).second) c.r.error(f.element(i), "frame " + std::to_string(k) + " is listed twice");
    }
    ref.frames.assign(seen.begin(), seen.end());
  }
  return ref;
}

SeedSettings parseSeeds(ParseContext& c, const Node& n) {
  SeedSettings s;
  if (n.missing() || !c.r.object(n, suiteKeys("seeds"))) return s;
  s.base = c.r.integer(n, "base", s.base, 0, UINT32_MAX);
  if (Node o = n.child("offsets"); !o.missing()) {
    std::vector<double> v = c.r.numbers(o, 1, 64, 0, 1e6);
    std::set<double> unique(v.begin(), v.end());
    if (unique.size() != v.size()) c.r.error(o, "seed offsets must be distinct");
    else if (!v.empty()) s.offsets.assign(v.begin(), v.end());
  }
  return s;
}

// A gate's `versus`: a second buffer the same image metric is taken on, the gate judging the difference.
void parseVersus(ParseContext& c, const Node& s, const Node& g, const Scenario& sc, const MetricInfo* info, bool measured, GateSpec& gate) {
  Node v = g.child("versus");
  if (v.missing()) return;
  gate.versus = c.r.enumeration(g, "versus", BufferName::Visibility, kGateBuffers);
  if (info && info->kind != MetricKind::Image)
    c.r.error(v, "versus takes an image metric on two buffers, and " + gate.metric + " is not an image metric");
  else if (gate.comparison == Comparison::Baseline)
    c.r.error(v, "versus compares two buffers of the same run: a baseline gate compares with another run, and cannot take both");
  else if (*gate.versus == gate.buffer)
    c.r.error(v, "versus names the gate's own buffer, \"" + std::string(nameOf(kBuffers, gate.buffer)) + "\": give the other one");
  else if (auto why = measured ? unwrittenBuffer(s, sc, *gate.versus) : std::nullopt)
    c.r.error(v, *why);
}

// A gate's `against`: the renderer buffer its image metric is taken against, in place of the reference.
void parseAgainst(ParseContext& c, const Node& s, const Node& g, const Scenario& sc, const MetricInfo* info, bool measured, GateSpec& gate) {
  Node a = g.child("against");
  if (a.missing()) return;
  gate.against = c.r.enumeration(g, "against", BufferName::Visibility, kGateBuffers);
  if (info && (info->kind != MetricKind::Image || gate.metric.rfind("flip_", 0) == 0 || gate.metric == "blend_seam"))
    c.r.error(a, "against takes an image metric other than FLIP's and blend_seam, which are taken against the reference only, and " +
                     gate.metric + " is not one");
  else if (gate.versus)
    c.r.error(a, "against and versus cannot both be given: versus subtracts the same metric on a second buffer, against replaces the reference");
  else if (*gate.against == gate.buffer)
    c.r.error(a, "against names the gate's own buffer, \"" + std::string(nameOf(kBuffers, gate.buffer)) + "\": give the other one");
  else if (*gate.against == BufferName::Accumulated || gate.buffer == BufferName::Accumulated)
    c.r.error(a, "against compares two buffers of one frame, and the accumulated buffer is a mean over frames");
  else if (auto why = measured ? unwrittenBuffer(s, sc, *gate.against) : std::nullopt)
    c.r.error(a, *why);
}

// `measured`: refuse a gate no run of the scenario measures. A control's patched scenario is parsed
// without it: its gates are the scenario's, checked there, and the patch in checkControlGates.
std::vector<GateSpec> parseGates(ParseContext& c, const Node& s, const Node& n, const Scenario& sc, bool measured) {
  std::vector<GateSpec> out;
  if (n.missing() || !c.r.array(n, 0, 256)) return out;
  std::set<std::string> names;
  for (size_t i = 0; i < n.value().size(); ++i) {
    Node g = n.element(i);
    if (!c.r.object(g, suiteKeys("gate"))) {
      if (!g.isObject()) c.r.error(g, "expected a gate object, got " + describe(g.value()));
      continue;
    }
    GateSpec gate;
    gate.where = {c.r.file(), g.path()};
    gate.metric = c.r.string(g, "metric", "", true);
    const MetricInfo* info = gate.metric.empty() ? nullptr : findMetric(gate.metric);
    if (!gate.metric.empty() && !info) {
      c.r.error(g.child("metric"), "unknown metric \"" + gate.metric + "\" (docs/metrics.md lists them)");
    } else if (info && info->kind == MetricKind::Info) {
      c.r.error(g.child("metric"), "metric " + gate.metric + " is a fact about the comparison, not something a gate can judge");
      info = nullptr;
    }
    gate.pass = c.r.string(g, "pass", "");
    if (info && info->needsPass && gate.pass.empty()) c.r.error(childPath(g.path(), "pass"), "metric " + gate.metric + " needs the pass it times");
    if (info && !info->needsPass && g.has("pass")) c.r.error(g.child("pass"), "metric " + gate.metric + " is not per pass");
    if (!gate.pass.empty()) {
      if (!findPass(gate.pass)) {
        c.r.error(g.child("pass"), "unknown pass \"" + gate.pass + "\"");
      } else if (auto why = measured ? untimedPass(s, sc, gate.pass) : std::nullopt) {
        c.r.error(g.child("pass"), "no frame of this scenario times pass \"" + gate.pass + "\": " + *why);
      }
    }
    gate.buffer = parseBuffer(c.r, g);
    gate.region = c.r.enumeration(g, "region", gate.region, kRegions);
    gate.light = static_cast<int>(c.r.signedInteger(g, "light", -1, -1, static_cast<int64_t>(sc.lights.size()) - 1));
    gate.comparison = c.r.enumeration(g, "comparison", gate.comparison, kComparisons);
    double lo = gate.comparison == Comparison::Baseline ? 0.0 : -1e300;
    gate.threshold = c.r.number(g, "threshold", 0.0, lo, 1e300, true);
    if (auto u = info && measured ? unmeasured(s, sc, *info, gate.buffer, gate.region, gate.light) : std::nullopt) {
      c.r.error(g.has(u->field) ? g.child(u->field) : g.child("metric"), u->why);
    }
    parseVersus(c, s, g, sc, info, measured, gate);
    parseAgainst(c, s, g, sc, info, measured, gate);
    std::string def = gate.metric + (gate.pass.empty() ? "" : "/" + gate.pass) + "/" + std::string(nameOf(kBuffers, gate.buffer)) +
                      (gate.versus ? "-vs-" + std::string(nameOf(kBuffers, *gate.versus)) : "") +
                      (gate.against ? "-against-" + std::string(nameOf(kBuffers, *gate.against)) : "") + "/" +
                      std::string(nameOf(kRegions, gate.region));
    gate.name = c.r.string(g, "name", def);
    if (!names.insert(gate.name).second) c.r.error(g.has("name") ? g.child("name").path() : g.path(), "gate name \"" + gate.name + "\" is used twice; give each gate a name");
    out.push_back(std::move(gate));
  }
  return out;
}

// A curve's axes are metric keys: the first segment must name a metric (or a cost the run records).
bool knownMetricKey(const std::string& key) {
  std::string head = key.substr(0, key.find('/'));
  return findMetric(head) != nullptr;
}

// An image or temporal key names its buffer second (metric/buffer/region/light<i>): one no run of the
// scenario writes is refused, as a gate on it is.
void checkCurveKey(ParseContext& c, const Node& s, const Node& axis, const std::string& key, const Scenario& sc) {
  std::vector<std::string> parts;
  for (size_t at = 0; at != std::string::npos;) {
    size_t slash = key.find('/', at);
    parts.push_back(key.substr(at, slash == std::string::npos ? slash : slash - at));
    at = slash == std::string::npos ? slash : slash + 1;
  }
  const MetricInfo* info = findMetric(parts[0]);
  if (parts.size() < 2 || (info->kind != MetricKind::Image && info->kind != MetricKind::Temporal)) return;
  std::optional<BufferName> buffer = valueOf(kBuffers, parts[1]);
  if (!buffer) {
    c.r.error(axis, "\"" + key + "\": expected a buffer after the metric (visibility, denoised, shadowmap, raytraced or accumulated), got \"" + parts[1] + "\"");
    return;
  }
  Region region = parts.size() > 2 ? valueOf(kRegions, parts[2]).value_or(Region::All) : Region::All;
  if (auto u = unmeasured(s, sc, *info, *buffer, region, -1)) c.r.error(axis, "\"" + key + "\": " + u->why);
}

std::vector<CurveSpec> parseCurves(ParseContext& c, const Node& s, const Node& n, const Scenario& sc, bool measured) {
  std::vector<CurveSpec> out;
  if (n.missing() || !c.r.array(n, 0, 16)) return out;
  std::set<std::string> names;
  for (size_t i = 0; i < n.value().size(); ++i) {
    Node k = n.element(i);
    if (!c.r.object(k, suiteKeys("curve"))) {
      if (!k.isObject()) c.r.error(k, "expected a curve object, got " + describe(k.value()));
      continue;
    }
    CurveSpec curve;
    curve.where = {c.r.file(), k.path()};
    curve.name = c.r.string(k, "name", "", true);
    if (!curve.name.empty() && !names.insert(curve.name).second) c.r.error(k.child("name"), "curve \"" + curve.name + "\" is defined twice");
    if (!k.has("vary")) c.r.error(childPath(k.path(), "vary"), "missing required \"vary\": the setting the curve sweeps");
    curve.vary = c.r.enumeration(k, "vary", curve.vary, kCurveSweeps);
    if (Node v = k.child("values"); v.missing()) {
      c.r.error(childPath(k.path(), "values"), "missing required \"values\": the settings the curve sweeps");
    } else if (c.r.array(v, 2, 16)) {
      for (size_t j = 0; j < v.value().size(); ++j) {
        const auto& x = v.value()[j];
        if (!x.is_number_unsigned() || x.get<uint64_t>() < 1 || x.get<uint64_t>() > 64) c.r.error(v.element(j), "expected rays per pixel in [1, 64], got " + describe(x));
        else curve.values.push_back(x.get<double>());
      }
    }
    for (const char* axis : {"x", "y"}) {
      std::string key = c.r.string(k, axis, "", true);
      if (!key.empty() && !knownMetricKey(key)) c.r.error(k.child(axis), "\"" + key + "\" does not start with a metric name (docs/metrics.md lists them)");
      else if (!key.empty() && measured) checkCurveKey(c, s, k.child(axis), key, sc);
      (std::string_view(axis) == "x" ? curve.x : curve.y) = key;
    }
    out.push_back(std::move(curve));
  }
  return out;
}

Scenario parseScenario(ParseContext& c, const Node& s, bool withControls);

// A control is judged on its expect_fail gates (or on all): one its patch keeps from being measured
// would leave the control inconclusive on every run, so the patch is refused, naming the gate.
void checkControlGates(ParseContext& c, const Node& set, const Node& patched, const Node& scenario, const Scenario& sc,
                       const ControlSpec& ctl) {
  for (const GateSpec& g : sc.gates) {
    const auto& names = ctl.expectFail;
    const bool judged = names.empty() || std::find(names.begin(), names.end(), g.name) != names.end();
    const MetricInfo* info = findMetric(g.metric);
    // A gate the scenario itself cannot measure is reported there.
    if (!judged || !info || unmeasured(scenario, sc, *info, g.buffer, g.region, g.light)) continue;
    if (!g.pass.empty() && untimedPass(scenario, sc, g.pass)) continue;
    if (auto u = unmeasured(patched, *ctl.scenario, *info, g.buffer, g.region, g.light, &sc))
      c.r.error(set, "gate \"" + g.name + "\" cannot be measured with this patch: " + u->why);
    else if (auto why = g.pass.empty() ? std::nullopt : untimedPass(patched, *ctl.scenario, g.pass))
      c.r.error(set, "gate \"" + g.name + "\" cannot be measured with this patch: " + *why);
  }
}

std::vector<ControlSpec> parseControls(ParseContext& c, const Node& n, const Node& scenario, const Scenario& sc) {
  std::vector<ControlSpec> out;
  if (n.missing() || !c.r.array(n, 0, 64)) return out;
  std::set<std::string> names;
  for (size_t i = 0; i < n.value().size(); ++i) {
    Node k = n.element(i);
    if (!c.r.object(k, suiteKeys("control"))) {
      if (!k.isObject()) c.r.error(k, "expected a control object, got " + describe(k.value()));
      continue;
    }
    ControlSpec ctl;
    ctl.where = {c.r.file(), k.path()};
    ctl.name = c.r.string(k, "name", "", true);
    ctl.description = c.r.string(k, "description", "", true);
    if (!ctl.name.empty() && !validName(ctl.name)) c.r.error(k.child("name"), "names may hold letters, digits, '_', '.' and '-'");
    if (!ctl.name.empty() && !names.insert(ctl.name).second) c.r.error(k.child("name"), "control \"" + ctl.name + "\" is defined twice");
    Node set = k.child("set"), patched;
    if (set.missing()) {
      c.r.error(childPath(k.path(), "set"), "missing required \"set\": the settings that bring the defect back");
    } else if (!set.value().is_object() || set.value().empty()) {
      c.r.error(set, "expected a non-empty object of scenario settings, got " + describe(set.value()));
    } else {
      for (std::string_view forbidden : controlFixedKeys()) {
        if (set.has(forbidden)) c.r.error(set.child(forbidden), "a control changes how the scenario renders, not its " + std::string(forbidden));
      }
      ctl.set = set.value();
      // The patched scenario is parsed in full, so a bad patch is reported where it is written.
      std::vector<Layer> layers{{&set.value(), set.path()}};
      layers.insert(layers.end(), scenario.layers().begin(), scenario.layers().end());
      patched = Node(std::move(layers));
      ctl.scenario = std::make_shared<Scenario>(parseScenario(c, patched, false));
    }
    if (Node e = k.child("expect_fail"); !e.missing() && c.r.array(e, 1, 256)) {
      for (size_t j = 0; j < e.value().size(); ++j) {
        Node en = e.element(j);
        if (!en.value().is_string()) {
          c.r.error(en, "expected a gate name, got " + describe(en.value()));
          continue;
        }
        auto gname = en.value().get<std::string>();
        bool known = std::any_of(sc.gates.begin(), sc.gates.end(), [&](const GateSpec& g) { return g.name == gname; });
        if (!known) c.r.error(en, "no gate named \"" + gname + "\" in this scenario");
        ctl.expectFail.push_back(gname);
      }
    }
    if (ctl.scenario) checkControlGates(c, set, patched, scenario, sc, ctl);
    out.push_back(std::move(ctl));
  }
  return out;
}

Scenario parseScenario(ParseContext& c, const Node& s, bool withControls) {
  Reader& r = c.r;
  Scenario sc;
  sc.where = {r.file(), s.path()};
  r.object(s, suiteKeys("scenario"));
  sc.name = r.string(s, "name", "", true);
  if (!sc.name.empty() && !validName(sc.name)) {
    r.error(s.child("name"), "names may hold letters, digits, '_', '.' and '-', and start with a letter or digit");
  }
  sc.description = r.string(s, "description", "", true);
  if (Node t = s.child("tags"); !t.missing() && r.array(t, 0, 64)) {
    for (size_t i = 0; i < t.value().size(); ++i) {
      if (t.value()[i].is_string()) sc.tags.push_back(t.value()[i].get<std::string>());
      else r.error(t.element(i), "expected a string tag, got " + describe(t.value()[i]));
    }
  }
  parseResolution(r, s, sc);
  sc.frames = r.integer(s, "frames", sc.frames, 1, kMaxFrames);
  sc.warmupFrames = r.integer(s, "warmup_frames", sc.warmupFrames, 0, 1000);
  sc.timingFrames = r.integer(s, "timing_frames", sc.timingFrames, 1, kMaxFrames);
  if (sc.timingFrames != 0 && sc.timingFrames < sc.frames) {
    r.error(s.child("timing_frames"), "timing_frames (" + std::to_string(sc.timingFrames) + ") must be at least frames (" +
                                          std::to_string(sc.frames) + "): every measured frame is timed");
  }
  sc.frameRate = r.number(s, "frame_rate", sc.frameRate, 1e-3, 1e4);
  sc.timeLimitS = r.number(s, "time_limit_s", sc.timeLimitS, 1.0, 86400.0);
  Node cam = s.child("camera");
  sc.camera = cam.missing() ? (r.error(childPath(s.path(), "camera"), "missing required camera"), CameraTrack{{{0.0, {}}}})
                            : parseCamera(c, cam);
  parseJitter(c, s, sc);
  if (Node l = s.child("lights"); l.missing()) r.error(childPath(s.path(), "lights"), "missing required lights (at least one)");
  else sc.lights = parseLights(c, l);
  if (Node g = s.child("geometry"); g.missing()) r.error(childPath(s.path(), "geometry"), "missing required geometry (at least one item)");
  else sc.geometry = parseGeometry(c, g);
  sc.renderer = parseRenderer(c, s.child("renderer"), s.path());
  refuseDebugSettingsWithoutEffect(r, s.child("renderer"), sc.renderer, sc.jitter, sc.lights, sc.geometry);
  sc.reference = parseReference(c, s.child("reference"), sc.frames);
  sc.seeds = parseSeeds(c, s.child("seeds"));
  sc.gates = parseGates(c, s, s.child("gates"), sc, withControls);
  sc.curves = parseCurves(c, s, s.child("curves"), sc, withControls);
  // A control's own scenario is the patched one; it has no controls of its own.
  if (withControls) sc.knownBad = parseControls(c, s.child("known_bad"), s, sc);
  return sc;
}

std::string lineAndColumn(std::string_view text, size_t byte) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace

fs::path suiteRoot(const fs::path& suiteDirectory) {
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(suiteDirectory, ec);
  if (ec) dir = fs::absolute(suiteDirectory).lexically_normal();
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (p.filename() == "suites") return p;
    if (p == p.parent_path()) break;
  }
  return dir;
}

Suite parseSuiteText(std::string_view text, const std::string& displayName, const fs::path& directory, Diagnostics& d) {
  Suite suite;
  suite.file = displayName;
  suite.root = suiteRoot(directory);
  Json doc;
  try {
    doc = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    auto colon = what.find("syntax error");
    d.error(displayName, lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1),
            "not valid JSON: " + (colon == std::string::npos ? what : what.substr(colon)));
    return suite;
  } catch (const Json::exception& e) {
    // A number too large for a double, e.g. 1e999: nlohmann names the token but not its place.
    std::string what = e.what();
    auto quote = what.find('\'');
    auto end = quote == std::string::npos ? quote : what.find('\'', quote + 1);
    size_t at = end == std::string::npos ? std::string::npos : text.find(what.substr(quote + 1, end - quote - 1));
    auto detail = what.find("] ");
    d.error(displayName, at == std::string::npos ? "" : lineAndColumn(text, at),
            "not valid JSON: " + (detail == std::string::npos ? what : what.substr(detail + 2)));
    return suite;
  }
  Reader r(d, displayName);
  ParseContext c{r, directory, suite.root};
  Node top = Node::single(doc, "");
  if (!doc.is_object()) {
    d.error(displayName, "", "expected a suite object at the top level, got " + describe(doc));
    return suite;
  }
  r.object(top, suiteKeys("suite"));
  r.integer(top, "schema_version", 1, 1, 1);
  suite.name = r.string(top, "name", fs::path(displayName).stem().string());
  suite.description = r.string(top, "description", "");
  Node defaults = top.child("defaults");
  if (!defaults.missing() && !defaults.value().is_object()) {
    r.error(defaults, "expected an object of scenario settings, got " + describe(defaults.value()));
    defaults = {};
  }
  if (!defaults.missing()) {
    for (std::string_view k : scenarioOnlyKeys()) {
      if (defaults.has(k)) r.error(defaults.child(k), std::string(k) + " is per scenario and cannot be a default");
    }
  }
  // Suite-wide cost gates: every scenario whose frames time the pass gets a baseline gate on it,
  // named cost-<pass>, unless it has its own gate of that name.
  struct CostGate {
    std::string pass;
    double threshold = 0.1;
    std::string path;
  };
  std::vector<CostGate> costGates;
  if (Node cg = top.child("cost_gates"); !cg.missing() && r.array(cg, 0, 64)) {
    for (size_t i = 0; i < cg.value().size(); ++i) {
      Node g = cg.element(i);
      if (!r.object(g, suiteKeys("cost_gate"))) {
        if (!g.isObject()) r.error(g, "expected {\"pass\": name, \"threshold\": relative change}, got " + describe(g.value()));
        continue;
      }
      CostGate gate{r.string(g, "pass", "", true), r.number(g, "threshold", 0.1, 0.0, 10.0, true), g.path()};
      if (!gate.pass.empty() && !findPass(gate.pass)) {
        r.error(g.child("pass"), "unknown pass \"" + gate.pass + "\"");
      } else if (std::string_view why = gate.pass.empty() ? "" : untimedReason(*findPass(gate.pass)); !why.empty()) {
        r.error(g.child("pass"), "no frame ever times pass \"" + gate.pass + "\": " + std::string(why));
      } else if (!gate.pass.empty()) {
        costGates.push_back(std::move(gate));
      }
    }
  }
  Node scenarios = top.child("scenarios");
  if (scenarios.missing()) {
    r.error("scenarios", "missing required array of scenarios");
    return suite;
  }
  if (!r.array(scenarios, 1, 10000)) return suite;
  std::set<std::string> names;
  for (size_t i = 0; i < scenarios.value().size(); ++i) {
    Node own = scenarios.element(i);
    if (!own.value().is_object()) {
      r.error(own, "expected a scenario object, got " + describe(own.value()));
      continue;
    }
    std::vector<Layer> layers{own.layers().front()};
    if (!defaults.missing()) layers.push_back(defaults.layers().front());
    Node merged(std::move(layers));
    Scenario sc = parseScenario(c, merged, true);
    // cost_gates false: the suite's cost gates leave this scenario out (another scenario's guard the same
    // passes on the same work, and each extra gate costs every gate some power: docs/harness.md). Read
    // here, not into the Scenario: once the gates are resolved it has done its work.
    const bool takesCostGates = r.boolean(merged, "cost_gates", true);
    if (!takesCostGates && costGates.empty())
      r.error(merged.child("cost_gates"), "has no effect: this suite has no cost_gates for the scenario to leave out");
    for (const CostGate& cg : takesCostGates ? costGates : std::vector<CostGate>{}) {
      std::string name = "cost-" + cg.pass;
      bool own = std::any_of(sc.gates.begin(), sc.gates.end(), [&](const GateSpec& g) { return g.name == name; });
      if (own || detail::untimedPass(merged, sc, cg.pass)) continue;
      GateSpec g;
      g.where = {displayName, cg.path};
      g.name = name;
      g.metric = "pass_ms";
      g.pass = cg.pass;
      g.comparison = Comparison::Baseline;
      g.threshold = cg.threshold;
      sc.gates.push_back(std::move(g));
    }
    if (!sc.name.empty() && !names.insert(sc.name).second) {
      r.error(own.child("name"), "scenario \"" + sc.name + "\" is defined twice in this suite");
    }
    suite.scenarios.push_back(std::move(sc));
  }
  return suite;
}

Suite parseSuiteFile(const fs::path& file, Diagnostics& d) {
  std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    d.error(name, "", "no such file");
    return Suite{name, {}, {}, {}, {}};
  }
  if (fs::is_directory(file, ec)) {
    d.error(name, "", "is a folder, not a suite file");
    return Suite{name, {}, {}, {}, {}};
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    d.error(name, "", "cannot be read");
    return Suite{name, {}, {}, {}, {}};
  }
  std::stringstream ss;
  ss << in.rdbuf();
  fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  return parseSuiteText(ss.str(), name, dir, d);
}

Suite loadSuite(const fs::path& file) {
  Diagnostics d;
  Suite s = parseSuiteFile(file, d);
  if (!d.empty()) throw InputError(std::move(d));
  return s;
}

glm::vec2 Scenario::jitterOfFrame(uint32_t k) const {
  return jitter == JitterSequence::Halton23 ? haltonJitter(k, jitterLength) : glm::vec2(0.0f);
}

bool Scenario::still() const {
  return !camera.moving() && std::none_of(lights.begin(), lights.end(), [](const LightTrack& l) { return !l.keys.empty(); }) &&
         std::all_of(geometry.begin(), geometry.end(), [](const GeometrySpec& g) {
           return g.animation.rigid.empty() && !g.animation.vertexWave && !g.animation.gltf;
         });
}

std::string_view toString(DepthMode v) { return nameOf(kDepthModes, v); }
std::string_view toString(ReferenceMode v) { return nameOf(kReferenceModes, v); }
std::string_view toString(DebugFault v) { return nameOf(kDebugFaults, v); }
std::string_view toString(JitterSequence v) { return nameOf(kJitterSequences, v); }
std::string_view toString(Comparison v) { return nameOf(kComparisons, v); }
std::string_view toString(CurveSweep v) { return nameOf(kCurveSweeps, v); }

}  // namespace sb
