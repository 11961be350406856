// The way back from a Scenario to suite JSON, for `validate` and for round-trip tests.
#include "shadowbench/scene/suite_parser.h"

#include <glm/gtc/quaternion.hpp>

namespace sb {

namespace {

using Json = nlohmann::ordered_json;

Json vec(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }

Json transformJson(const Transform& t) {
  return Json{{"translation", vec(t.translation)},
              {"rotation_quat", Json::array({t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w})},
              {"scale", vec(t.scale)}};
}

Json poseJson(const CameraPose& p) {
  return Json{{"eye", vec(p.eye)}, {"target", vec(p.target)}, {"up", vec(p.up)}, {"fov_y_deg", p.fovYDeg}};
}

Json lightJson(const LightTrack& track) {
  const Light& l = track.base;
  Json j{{"type", std::string(toString(l.type))}};
  bool positional = l.type != LightType::Directional;
  bool directed = l.type != LightType::Point;
  if (positional) j["position"] = vec(l.position);
  if (directed) j["direction"] = vec(l.direction);
  switch (l.type) {
    case LightType::Directional: j["angular_diameter_deg"] = l.angularDiameterDeg; break;
    case LightType::Spot:
      j["inner_cone_deg"] = l.innerConeDeg;
      j["outer_cone_deg"] = l.outerConeDeg;
      j["radius"] = l.radius;
      j["range"] = l.range;
      break;
    case LightType::Point:
      j["radius"] = l.radius;
      j["range"] = l.range;
      break;
    case LightType::Rect:
      j["up"] = vec(l.up);
      j["size"] = Json::array({l.size.x, l.size.y});
      j["cone_deg"] = l.coneDeg;
      j["range"] = l.range;
      break;
  }
  if (!track.keys.empty()) {
    Json keys = Json::array();
    for (const LightKey& k : track.keys) {
      Json kj{{"t", k.t}};
      if (positional) kj["position"] = vec(k.light.position);
      if (directed) kj["direction"] = vec(k.light.direction);
      keys.push_back(kj);
    }
    j["keyframes"] = keys;
  }
  return j;
}

Json geometryJson(const GeometrySpec& g) {
  Json j;
  if (!g.procedural.empty()) {
    j["procedural"] = g.procedural;
    Json params = Json::object();
    for (const auto& [k, v] : g.params) params[k] = v;
    j["params"] = params;
  } else {
    j["gltf"] = g.gltf;
  }
  j["transform"] = transformJson(g.transform);
  if (!g.instances.empty()) {
    Json inst = Json::array();
    for (const Transform& t : g.instances) inst.push_back(transformJson(t));
    j["instances"] = inst;
  }
  j["lod"] = g.lod;
  if (g.material) {
    Json m = Json::object();
    if (g.material->kind) m["kind"] = std::string(toString(*g.material->kind));
    if (g.material->alphaCutoff) m["alpha_cutoff"] = *g.material->alphaCutoff;
    if (g.material->baseColor) {
      glm::vec4 c = *g.material->baseColor;
      m["base_color"] = Json::array({c.r, c.g, c.b, c.a});
    }
    if (!g.material->texture.empty()) m["texture"] = g.material->texture;
    j["material"] = m;
  }
  const AnimationSpec& a = g.animation;
  if (!a.rigid.empty() || a.vertexWave || a.gltf) {
    Json aj = Json::object();
    if (!a.rigid.empty()) {
      Json keys = Json::array();
      for (const RigidKey& k : a.rigid) {
        Json kj{{"t", k.t}};
        kj.update(transformJson(k.transform));
        keys.push_back(kj);
      }
      aj["rigid"] = keys;
    }
    if (a.vertexWave) {
      const VertexWave& w = *a.vertexWave;
      aj["vertex_wave"] = Json{{"amplitude", w.amplitude}, {"wavelength", w.wavelength}, {"speed", w.speed},
                               {"axis", vec(w.axis)}, {"direction", vec(w.direction)}};
    }
    if (a.gltf) aj["clip"] = Json{{"name", a.gltf->clip}, {"speed", a.gltf->speed}, {"loop", a.gltf->loop}};
    j["animation"] = aj;
  }
  return j;
}

// As the suite writes it: one value for every light as a number, one per light as an array.
Json perLight(const std::vector<float>& v) {
  if (v.size() == 1) return v[0];
  Json a = Json::array();
  for (float x : v) a.push_back(x);
  return a;
}

Json rendererJson(const RendererSettings& r) {
  Json delay = Json::object();
  for (const auto& [pass, ms] : r.debug.delayMs) delay[pass] = ms;
  return Json{
      {"depth_mode", std::string(toString(r.depthMode))},
      {"tile_size", r.tileSize},
      {"rays_per_pixel", r.raysPerPixel},
      {"seed_frame_index", r.seedFrameIndex},
      {"normal_offset", r.normalOffset},
      {"adaptive", Json{{"enabled", r.adaptive.enabled}, {"include_center", r.adaptive.includeCenter},
                        {"visibility_threshold", r.adaptive.visibilityThreshold}, {"hit_t_threshold", r.adaptive.hitTThreshold}}},
      {"denoiser", Json{{"enabled", r.denoiser.enabled}, {"radius", r.denoiser.radius}, {"edge_stopping", r.denoiser.edgeStopping},
                        {"depth_sigma", r.denoiser.depthSigma}, {"normal_sigma", r.denoiser.normalSigma}}},
      {"shadow_maps", Json{{"enabled", r.shadowMaps.enabled}, {"cascades", r.shadowMaps.cascades},
                           {"resolution", r.shadowMaps.resolution}, {"split_lambda", r.shadowMaps.splitLambda},
                           {"max_distance", r.shadowMaps.maxDistance}, {"stabilize", r.shadowMaps.stabilize},
                           {"depth_bias", r.shadowMaps.depthBias}, {"slope_bias", r.shadowMaps.slopeBias},
                           {"ray_traced_distance", perLight(r.shadowMaps.rayTracedDistance)},
                           {"blend_width", perLight(r.shadowMaps.blendWidth)}}},
      {"debug", Json{{"alpha_test", r.debug.alphaTest}, {"translucent_layer_weight", r.debug.translucentLayerWeight},
                     {"adaptive_phase2_never", r.debug.adaptivePhase2Never}, {"light_size_scale", r.debug.lightSizeScale},
                     {"cone_scale", r.debug.coneScale}, {"range_scale", r.debug.rangeScale},
                     {"history_weight", r.debug.historyWeight}, {"retrace", r.debug.retrace}, {"blas_refit", r.debug.blasRefit},
                     {"delay_ms", delay}, {"fault", toString(r.debug.fault)}}},
  };
}

}  // namespace

nlohmann::ordered_json toJson(const Scenario& s) {
  Json j{{"name", s.name}, {"description", s.description}};
  if (!s.tags.empty()) j["tags"] = s.tags;
  j["resolution"] = Json::array({s.width, s.height});
  j["frames"] = s.frames;
  j["warmup_frames"] = s.warmupFrames;
  if (s.timingFrames != 0) j["timing_frames"] = s.timingFrames;
  j["frame_rate"] = s.frameRate;
  j["time_limit_s"] = s.timeLimitS;
  Json cam{{"near", s.camera.nearZ}, {"far", s.camera.farZ}};
  if (s.camera.keys.size() == 1 && s.camera.keys[0].t == 0.0) {
    cam.update(poseJson(s.camera.keys[0].pose));
  } else {
    Json path = Json::array();
    for (const CameraKey& k : s.camera.keys) {
      Json kj{{"t", k.t}};
      kj.update(poseJson(k.pose));
      path.push_back(kj);
    }
    cam["path"] = path;
  }
  j["camera"] = cam;
  j["jitter"] = Json{{"sequence", std::string(toString(s.jitter))}, {"length", s.jitterLength}};
  Json lights = Json::array();
  for (const LightTrack& l : s.lights) lights.push_back(lightJson(l));
  j["lights"] = lights;
  Json geometry = Json::array();
  for (const GeometrySpec& g : s.geometry) geometry.push_back(geometryJson(g));
  j["geometry"] = geometry;
  j["renderer"] = rendererJson(s.renderer);
  j["reference"] = Json{{"samples_per_pixel", s.reference.samplesPerPixel},
                        {"mode", std::string(toString(s.reference.mode))},
                        {"hit_t_samples", s.reference.hitTSamples}};
  if (!s.reference.frames.empty()) j["reference"]["frames"] = s.reference.frames;
  j["seeds"] = Json{{"base", s.seeds.base}, {"offsets", s.seeds.offsets}};
  Json gates = Json::array();
  for (const GateSpec& g : s.gates) {
    Json gj{{"name", g.name}, {"metric", g.metric}};
    if (!g.pass.empty()) gj["pass"] = g.pass;
    gj["buffer"] = std::string(toString(g.buffer));
    if (g.versus) gj["versus"] = std::string(toString(*g.versus));
    if (g.against) gj["against"] = std::string(toString(*g.against));
    gj["region"] = std::string(toString(g.region));
    gj["light"] = g.light;
    gj["comparison"] = std::string(toString(g.comparison));
    gj["threshold"] = g.threshold;
    gates.push_back(gj);
  }
  j["gates"] = gates;
  Json curves = Json::array();
  for (const CurveSpec& c : s.curves) {
    Json values = Json::array();
    for (double v : c.values) values.push_back(static_cast<uint32_t>(v));
    curves.push_back(Json{{"name", c.name}, {"vary", std::string(toString(c.vary))}, {"values", values}, {"x", c.x}, {"y", c.y}});
  }
  j["curves"] = curves;
  Json controls = Json::array();
  for (const ControlSpec& c : s.knownBad) {
    Json cj{{"name", c.name}, {"description", c.description}, {"set", c.set}};
    if (!c.expectFail.empty()) cj["expect_fail"] = c.expectFail;
    controls.push_back(cj);
  }
  j["known_bad"] = controls;
  return j;
}

}  // namespace sb
