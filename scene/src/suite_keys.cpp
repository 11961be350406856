#include "shadowbench/scene/suite_keys.h"

#include "shadowbench/vocabulary/metric_catalogue.h"
#include "shadowbench/vocabulary/names.h"

namespace sb {

const std::map<std::string_view, KeyList>& suiteKeys() {
  static const std::map<std::string_view, KeyList> kKeys = {
      {"suite", {"$schema", "schema_version", "name", "description", "defaults", "cost_gates", "scenarios"}},
      {"cost_gate", {"pass", "threshold"}},
      {"scenario", {"name", "description", "tags", "resolution", "frames", "warmup_frames", "timing_frames", "frame_rate", "time_limit_s", "cost_gates",
                    "camera", "jitter", "lights", "geometry", "renderer", "reference", "seeds", "gates", "curves", "known_bad"}},
      {"camera", {"eye", "target", "up", "fov_y_deg", "near", "far", "path"}},
      {"camera.path", {"t", "eye", "target", "up", "fov_y_deg"}},
      {"jitter", {"sequence", "length"}},
      {"light.directional", {"type", "direction", "angular_diameter_deg", "keyframes"}},
      {"light.directional.keyframes", {"t", "direction"}},
      {"light.spot", {"type", "position", "direction", "inner_cone_deg", "outer_cone_deg", "radius", "range", "keyframes"}},
      {"light.spot.keyframes", {"t", "position", "direction"}},
      {"light.point", {"type", "position", "radius", "range", "keyframes"}},
      {"light.point.keyframes", {"t", "position"}},
      {"light.rect", {"type", "position", "direction", "up", "size", "cone_deg", "range", "keyframes"}},
      {"light.rect.keyframes", {"t", "position", "direction"}},
      {"geometry", {"procedural", "params", "gltf", "transform", "instances", "lod", "material", "animation"}},
      {"transform", {"translation", "rotation_deg", "rotation_quat", "scale"}},
      {"geometry.material", {"kind", "alpha_cutoff", "base_color", "texture"}},
      {"geometry.animation", {"rigid", "vertex_wave", "clip"}},
      {"geometry.animation.rigid", {"t", "translation", "rotation_deg", "rotation_quat", "scale"}},
      {"geometry.animation.vertex_wave", {"amplitude", "wavelength", "speed", "axis", "direction"}},
      {"geometry.animation.clip", {"name", "speed", "loop"}},
      {"renderer", {"depth_mode", "tile_size", "rays_per_pixel", "seed_frame_index", "normal_offset", "adaptive", "denoiser",
                    "shadow_maps", "debug"}},
      {"renderer.adaptive", {"enabled", "include_center", "visibility_threshold", "hit_t_threshold"}},
      {"renderer.denoiser", {"enabled", "radius", "edge_stopping", "depth_sigma", "normal_sigma"}},
      {"renderer.shadow_maps", {"enabled", "cascades", "resolution", "split_lambda", "max_distance", "stabilize", "depth_bias",
                                "slope_bias", "ray_traced_distance", "blend_width"}},
      {"renderer.debug", {"alpha_test", "translucent_layer_weight", "adaptive_phase2_never", "light_size_scale", "cone_scale", "range_scale", "history_weight",
                          "retrace", "blas_refit", "delay_ms", "fault"}},
      {"renderer.debug.delay_ms", passNames()},
      {"reference", {"samples_per_pixel", "mode", "frames", "hit_t_samples"}},
      {"seeds", {"base", "offsets"}},
      {"gate", {"name", "metric", "pass", "buffer", "versus", "against", "region", "light", "comparison", "threshold"}},
      {"curve", {"name", "vary", "values", "x", "y"}},
      {"control", {"name", "description", "set", "expect_fail"}},
  };
  return kKeys;
}

const KeyList& suiteKeys(std::string_view kind) { return suiteKeys().at(kind); }

const KeyList& scenarioOnlyKeys() {
  static const KeyList kKeys = {"name", "description", "known_bad"};
  return kKeys;
}

const KeyList& controlFixedKeys() {
  static const KeyList kKeys = {"name", "description", "gates", "curves", "cost_gates", "known_bad"};
  return kKeys;
}

}  // namespace sb
