// A setting is honoured or refused, never parsed and ignored. These rules refuse the renderer
// settings that nothing would read, and the gates and curves no run of the scenario could measure
// (they would be inconclusive every time). Each is decided on the scenario as merged, and reported
// where the value is written, with where the switch that makes it unused was set. Values equal to
// the default are accepted: `validate` writes every setting back, and a resolved scenario must parse
// again.
#include "suite_parse_internal.h"

#include <algorithm>

namespace sb::detail {

namespace {

// "renderer.adaptive.enabled is false by default", or "... is false at PATH".
std::string switchState(const Node& block, std::string_view key, std::string_view name, bool value) {
  Node f = block.child(key);
  return std::string(name) + " is " + (value ? "true" : "false") + (f.missing() ? " by default" : " at " + f.path());
}

// A setting that only matters while another is on is refused where the layer being parsed writes it
// (the scenario's own, or a control's patch): one from defaults, or one a control inherits while its
// patch turns the feature off, was asked for where it does take effect.
struct Refuse {
  Reader& r;
  std::string top;  // the path of the layer being parsed
  void operator()(const Node& field, const std::string& why) const {
    if (!field.missing() && field.path().rfind(top + ".", 0) == 0) r.error(field, why);
  }
};

// Everything but `enabled` matters only with the pass on; the band only with a distance; the hybrid
// blends the raw rays, so a denoised buffer beside it would be the rays' alone (refused until the
// denoiser feeds the blend).
void refuseShadowMaps(Reader& r, const Refuse& refuse, const Node& n, const RendererSettings& rs) {
  const ShadowMapSettings& s = rs.shadowMaps;
  const ShadowMapSettings def;
  const Node m = n.child("shadow_maps");
  if (s.hybrid() && rs.denoiser.enabled)
    r.error(m.child("ray_traced_distance"), "the hybrid with the denoiser is not implemented yet: the blend takes the rays' raw visibility, "
                                            "so the denoised buffer would not be the hybrid's (" +
                                                switchState(n.child("denoiser"), "enabled", "renderer.denoiser.enabled", true) + ")");
  if (s.rayTracedDistance.empty() && !s.blendWidth.empty())
    refuse(m.child("blend_width"), "has no effect without the hybrid: give renderer.shadow_maps.ray_traced_distance, where the band starts");
  if (s.enabled) return;
  const std::string why = "has no effect with shadow maps off (" + switchState(m, "enabled", "renderer.shadow_maps.enabled", false) + ")";
  if (s.cascades != def.cascades) refuse(m.child("cascades"), why);
  if (s.resolution != def.resolution) refuse(m.child("resolution"), why);
  if (s.splitLambda != def.splitLambda) refuse(m.child("split_lambda"), why);
  if (s.maxDistance != def.maxDistance) refuse(m.child("max_distance"), why);
  if (s.stabilize != def.stabilize) refuse(m.child("stabilize"), why);
  if (s.depthBias != def.depthBias) refuse(m.child("depth_bias"), why);
  if (s.slopeBias != def.slopeBias) refuse(m.child("slope_bias"), why);
  if (!s.rayTracedDistance.empty()) refuse(m.child("ray_traced_distance"), why);
}

void refuseAdaptive(const Refuse& refuse, const Node& n, const RendererSettings& rs) {
  const AdaptiveSettings def;
  Node a = n.child("adaptive"), debug = n.child("debug");
  auto refusePhase2 = [&](const std::string& why) {
    if (rs.adaptive.includeCenter != def.includeCenter) refuse(a.child("include_center"), why);
    if (rs.adaptive.visibilityThreshold != def.visibilityThreshold) refuse(a.child("visibility_threshold"), why);
    if (rs.adaptive.hitTThreshold != def.hitTThreshold) refuse(a.child("hit_t_threshold"), why);
  };
  if (!rs.adaptive.enabled) {
    std::string why = "has no effect with adaptive sampling off (" + switchState(a, "enabled", "renderer.adaptive.enabled", false) + ")";
    refusePhase2(why);
    if (rs.debug.adaptivePhase2Never) refuse(debug.child("adaptive_phase2_never"), why);
    return;
  }
  if (rs.raysPerPixel != 1) {
    refuse(n.child("rays_per_pixel"), "has no effect with adaptive sampling, which casts one ray a pixel and up to two more where "
                                      "the neighbours disagree (" + switchState(a, "enabled", "renderer.adaptive.enabled", true) + ")");
  }
  // The centre pixel and both thresholds only decide phase 2's extra rays.
  if (rs.debug.adaptivePhase2Never) {
    refusePhase2("has no effect: adaptive sampling's phase 2, which reads it, never runs (" +
                 switchState(debug, "adaptive_phase2_never", "renderer.debug.adaptive_phase2_never", true) + ")");
  }
}

void refuseDenoiser(const Refuse& refuse, const Node& n, const DenoiserSettings& s) {
  const DenoiserSettings def;
  Node d = n.child("denoiser");
  auto refuseSigmas = [&](const std::string& why) {
    if (s.depthSigma != def.depthSigma) refuse(d.child("depth_sigma"), why);
    if (s.normalSigma != def.normalSigma) refuse(d.child("normal_sigma"), why);
  };
  if (!s.enabled) {
    std::string why = "has no effect with the denoiser off (" + switchState(d, "enabled", "renderer.denoiser.enabled", false) + ")";
    if (s.radius != def.radius) refuse(d.child("radius"), why);
    if (s.edgeStopping != def.edgeStopping) refuse(d.child("edge_stopping"), why);
    refuseSigmas(why);
  } else if (!s.edgeStopping) {
    refuseSigmas("has no effect without edge stopping, whose weights it sets (" +
                 switchState(d, "edge_stopping", "renderer.denoiser.edge_stopping", false) + ")");
  }
}

std::string whatMoves(const Scenario& sc) {
  if (sc.camera.moving()) return "the camera follows a path";
  for (size_t i = 0; i < sc.lights.size(); ++i)
    if (!sc.lights[i].keys.empty()) return "lights[" + std::to_string(i) + "] has keyframes";
  for (size_t i = 0; i < sc.geometry.size(); ++i) {
    const AnimationSpec& a = sc.geometry[i].animation;
    if (!a.rigid.empty() || a.vertexWave || a.gltf) return "geometry[" + std::to_string(i) + "] is animated";
  }
  return "nothing moves";
}

size_t referencedFrames(const Scenario& sc) { return sc.reference.frames.empty() ? sc.frames : sc.reference.frames.size(); }

// Lag needs something that moves, reprojection a moving camera, both a reference at every timed frame;
// a moving view's own flicker needs two references to compare.
std::optional<Unmeasured> motionNeeded(const Scenario& sc, const std::string& name) {
  const bool lag = name == "lag_frames";
  const bool reprojected = name.rfind("temporal_reprojected_", 0) == 0 || name == "disoccluded_share";
  if (name == "temporal_std_excess" && !sc.still() && referencedFrames(sc) < 2)
    return Unmeasured{"metric", "the reference's own flicker needs two referenced frames when the view changes (" + whatMoves(sc) +
                                    "), and reference.frames lists one"};
  if (!lag && !reprojected) return std::nullopt;
  if (lag && sc.still()) return Unmeasured{"metric", "nothing in this scenario moves, so lag_frames has no change to follow"};
  if (reprojected && !sc.camera.moving())
    return Unmeasured{"metric", name + " follows the motion vectors of a moving camera, and this scenario's camera is still"};
  if (referencedFrames(sc) < sc.frames)
    return Unmeasured{"metric", name + " needs a reference at every timed frame, and reference.frames lists " +
                                    std::to_string(referencedFrames(sc)) + " of " + std::to_string(sc.frames)};
  return std::nullopt;
}

// Why the renderer, set up this way, never times `pass` (none when it does).
std::optional<std::string> untimedBy(const Node& renderer, const RendererSettings& rs, std::string_view pass) {
  const std::optional<Pass> p = findPass(pass);
  if (!p) return std::nullopt;
  if (std::string_view why = untimedReason(*p); !why.empty()) return std::string(why);
  if (*p == Pass::GbufferUnjittered && rs.depthMode != DepthMode::Unjittered)
    return std::string("the non-jittered G-buffer pass runs only with renderer.depth_mode \"unjittered\"");
  if (*p == Pass::ShadowMaps && !rs.shadowMaps.enabled)
    return "the shadow_maps pass runs only with shadow maps, and " +
           switchState(renderer.child("shadow_maps"), "enabled", "renderer.shadow_maps.enabled", false);
  if (*p == Pass::Hybrid && !rs.shadowMaps.hybrid())
    return std::string("the hybrid pass runs only with the hybrid, renderer.shadow_maps.ray_traced_distance with shadow maps on");
  if (*p == Pass::Denoise && !rs.denoiser.enabled)
    return "the denoise pass runs only with the denoiser, and " +
           switchState(renderer.child("denoiser"), "enabled", "renderer.denoiser.enabled", false);
  return std::nullopt;
}

// A vertex wave or a glTF clip may deform meshes: what BLAS refits (and their timing) need.
bool anyDeforms(const std::vector<GeometrySpec>& geometry) {
  return std::any_of(geometry.begin(), geometry.end(), [](const GeometrySpec& g) { return g.animation.vertexWave || g.animation.gltf; });
}

// A debug delay on a pass this scenario never runs would add its time to nothing.
void refuseDelays(const Refuse& refuse, const Node& n, const RendererSettings& rs) {
  Node delay = n.child("debug").child("delay_ms");
  for (const auto& [pass, ms] : rs.debug.delayMs)
    if (auto why = untimedBy(n, rs, pass)) refuse(delay.child(pass), "a delay on pass \"" + pass + "\" would time a pass no frame has: " + *why);
}

}  // namespace

void refuseUnusedRendererSettings(Reader& r, const Node& n, const RendererSettings& rs, const std::string& top) {
  const Refuse refuse{r, top};
  refuseShadowMaps(r, refuse, n, rs);
  refuseAdaptive(refuse, n, rs);
  refuseDenoiser(refuse, n, rs.denoiser);
  refuseDelays(refuse, n, rs);
}

// Why the non-jittered G-buffer pass does not run in a scenario whose renderer asks for it: with no
// jitter the raster's own depth is already non-jittered, and drawing it twice would be waste.
constexpr const char* kUnjitteredNeedsJitter =
    "the non-jittered G-buffer pass runs only when the camera is jittered (jitter.sequence): without jitter the raster's own "
    "depth is already non-jittered";

void refuseDebugSettingsWithoutEffect(Reader& r, const Node& renderer, const RendererSettings& rs, JitterSequence jitter,
                                      const std::vector<LightTrack>& lights, const std::vector<GeometrySpec>& geometry) {
  auto any = [&](auto has) { return std::any_of(lights.begin(), lights.end(), [&](const LightTrack& l) { return has(l.base.type); }); };
  const Node debug = renderer.child("debug");
  if (rs.debug.coneScale != 1.0f && !any([](LightType t) { return t == LightType::Spot || t == LightType::Rect; }))
    r.error(debug.child("cone_scale"), "has no effect: no light of this scenario is a spot or rect light, whose cone it scales");
  if (!rs.debug.blasRefit && !anyDeforms(geometry))
    r.error(debug.child("blas_refit"), "has no effect: no geometry of this scenario deforms (animation.vertex_wave or a glTF clip), so no BLAS is ever refitted");
  if (jitter == JitterSequence::None && rs.depthMode == DepthMode::Unjittered && rs.debug.delayMs.count("gbuffer_unjittered"))
    r.error(debug.child("delay_ms").child("gbuffer_unjittered"),
            std::string("a delay on pass \"gbuffer_unjittered\" would time a pass no frame has: ") + kUnjitteredNeedsJitter);
  // The cascades' settings shape directional lights' maps only.
  const ShadowMapSettings def;
  if (rs.shadowMaps.enabled && !any([](LightType t) { return t == LightType::Directional; })) {
    const Node m = renderer.child("shadow_maps");
    const std::string why = "has no effect: only a directional light's shadow map has cascades, and no light of this scenario is directional";
    if (rs.shadowMaps.cascades != def.cascades) r.error(m.child("cascades"), why);
    if (rs.shadowMaps.splitLambda != def.splitLambda) r.error(m.child("split_lambda"), why);
    if (rs.shadowMaps.maxDistance != def.maxDistance) r.error(m.child("max_distance"), why);
    if (rs.shadowMaps.stabilize != def.stabilize) r.error(m.child("stabilize"), why);
  }
  // Per-light values: one for every light or one per light.
  for (const char* key : {"ray_traced_distance", "blend_width"}) {
    const std::vector<float>& v = std::string_view(key) == "blend_width" ? rs.shadowMaps.blendWidth : rs.shadowMaps.rayTracedDistance;
    if (v.size() > 1 && v.size() != lights.size())
      r.error(renderer.child("shadow_maps").child(key), "expected one number for every light or an array with one per light (" +
                                                            std::to_string(lights.size()) + "), got " + std::to_string(v.size()) + " values");
  }
  if (rs.debug.rangeScale != 1.0f && !any([](LightType t) { return t != LightType::Directional; }))
    r.error(debug.child("range_scale"), "has no effect: every light of this scenario is directional, with no range to scale");
}

std::optional<std::string> unwrittenBuffer(const Node& s, const Scenario& sc, BufferName b) {
  switch (b) {
    case BufferName::Visibility: return std::nullopt;
    case BufferName::Shadowmap:
      if (sc.renderer.shadowMaps.enabled) return std::nullopt;
      return "only the shadow_maps pass writes the shadowmap buffer, and " +
             switchState(s.child("renderer").child("shadow_maps"), "enabled", "renderer.shadow_maps.enabled", false);
    case BufferName::Raytraced:
      if (sc.renderer.shadowMaps.hybrid()) return std::nullopt;
      return std::string("the raytraced buffer is the rays' own visibility beside the hybrid's, and this scenario has no hybrid "
                         "(renderer.shadow_maps.ray_traced_distance)");
    case BufferName::Final: return "no pass writes the final buffer yet (the image after TAA, which shadowbench does not have)";
    case BufferName::Denoised:
      if (sc.renderer.denoiser.enabled) return std::nullopt;
      return "only the denoiser writes the denoised buffer, and " +
             switchState(s.child("renderer").child("denoiser"), "enabled", "renderer.denoiser.enabled", false);
    case BufferName::Accumulated:
      if (sc.still()) return std::nullopt;
      return "the accumulated buffer is the mean of a still view's frames, and here " + whatMoves(sc);
  }
  return std::nullopt;
}

std::optional<std::string> untimedPass(const Node& s, const Scenario& sc, std::string_view pass) {
  if (auto why = untimedBy(s.child("renderer"), sc.renderer, pass)) return why;
  if (findPass(pass) == Pass::GbufferUnjittered && sc.jitter == JitterSequence::None) return std::string(kUnjitteredNeedsJitter);
  // The renderer times "blas" only in frames that build or refit a BLAS: with no geometry that can
  // deform, that is the scenario's first frame alone. A glTF clip may move nodes only; it is let
  // through, and such a gate is inconclusive at run time with the reason.
  if (findPass(pass) == Pass::Blas && !anyDeforms(sc.geometry))
    return std::string("the blas pass is timed only in frames that build or refit a BLAS, and no geometry of this scenario "
                       "deforms (animation.vertex_wave or a glTF clip): its BLASes are built once, at its first frame");
  return std::nullopt;
}

// The hybrid's band: the blend regions and blend_seam exist only with one, blend_seam only where it
// has a width (its profile's bins are eighths of it). `banded` is the scenario whose band measures
// (a control's healthy scenario; harness/measure.h, MeasureOptions::bands).
std::optional<Unmeasured> bandNeeded(const Scenario& banded, const std::string& name, BufferName b, Region region, int light) {
  const Scenario& sc = banded;
  const ShadowMapSettings& sm = sc.renderer.shadowMaps;
  const bool blendRegion = region == Region::BeforeBlend || region == Region::Blend || region == Region::AfterBlend;
  if (blendRegion && !sm.hybrid())
    return Unmeasured{"region", "region " + std::string(toString(region)) +
                                    " is bounded by the hybrid's band, and this scenario has no hybrid (renderer.shadow_maps.ray_traced_distance)"};
  if (name != "blend_seam") return std::nullopt;
  if (!sm.hybrid())
    return Unmeasured{"metric", "blend_seam profiles the hybrid's band, and this scenario has no hybrid (renderer.shadow_maps.ray_traced_distance)"};
  if (b != BufferName::Visibility) return Unmeasured{"buffer", "blend_seam is measured on the visibility buffer, the hybrid's"};
  for (size_t l = 0; l < sc.lights.size(); ++l)
    if ((light < 0 || static_cast<size_t>(light) == l) && sm.blendWidthOf(l) <= 0.0f)
      return Unmeasured{"metric", "blend_seam's bins are eighths of the band, and light " + std::to_string(l) +
                                      "'s band has no width (renderer.shadow_maps.blend_width)"};
  return std::nullopt;
}

std::optional<Unmeasured> unmeasured(const Node& s, const Scenario& sc, const MetricInfo& m, BufferName b, Region region, int light,
                                     const Scenario* banded) {
  const std::string name(m.name);
  if (!m.perRegion && region != Region::All)
    return Unmeasured{"region", "metric " + name + " is measured over the whole image: region must be \"all\""};
  if (auto why = bandNeeded(banded ? *banded : sc, name, b, region, light)) return why;
  if (m.kind == MetricKind::Cost || m.kind == MetricKind::Other) {
    if (b != BufferName::Visibility) return Unmeasured{"buffer", "metric " + name + " is not per buffer"};
    if (region != Region::All) return Unmeasured{"region", "metric " + name + " is not per region"};
    if (light != -1) return Unmeasured{"light", "metric " + name + " is not per light"};
    return motionNeeded(sc, name);
  }
  if (m.kind == MetricKind::Temporal) {
    if (b != BufferName::Visibility && (b != BufferName::Shadowmap || name == "lag_frames"))
      return Unmeasured{"buffer", "temporal metrics are measured on the visibility and shadowmap buffers (lag_frames on visibility only)"};
    if (auto why = unwrittenBuffer(s, sc, b)) return Unmeasured{"buffer", *why};
    if (sc.frames < 2) return Unmeasured{"metric", "temporal metrics need at least 2 timed frames, and frames is 1"};
    return motionNeeded(sc, name);
  }
  if (auto why = unwrittenBuffer(s, sc, b)) return Unmeasured{"buffer", *why};
  return std::nullopt;
}

}  // namespace sb::detail
