// The suite parser: every malformed input is reported with the file and the field, valid files
// round-trip, defaults and controls layer as documented.
#include "shadowbench/scene/suite_parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace sb {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using ::testing::HasSubstr;

const fs::path kSuitesDir = fs::path(SCENE_TEST_DATA) / "suites";

Json baseScenario() {
  return Json::parse(R"({
    "name": "base", "description": "a valid scenario", "resolution": [64, 32], "frames": 4,
    "camera": {"eye": [0, 5, 10], "target": [0, 0, 0], "fov_y_deg": 45},
    "lights": [{"type": "directional", "direction": [0.3, -1, 0.2], "angular_diameter_deg": 2}],
    "geometry": [{"procedural": "straight_edge_blocker"}],
    "gates": [{"name": "quality", "metric": "rmse", "threshold": 0.05}]
  })");
}

Json suiteWith(const Json& scenario) { return Json{{"scenarios", Json::array({scenario})}}; }

Diagnostics parseText(const std::string& text, Suite* out = nullptr) {
  Diagnostics d;
  Suite s = parseSuiteText(text, "case.json", kSuitesDir, d);
  if (out) *out = std::move(s);
  return d;
}

// Applies an RFC 7386 merge patch to the base scenario (null deletes a key).
Diagnostics parsePatched(const std::string& patch) {
  Json s = baseScenario();
  s.merge_patch(Json::parse(patch));
  return parseText(suiteWith(s).dump());
}

struct Case {
  const char* label;
  std::string text;  // a whole file, or a merge patch of the base scenario when `patch`
  bool patch;
  const char* path;     // the JSON path the error must name
  const char* message;  // a part of the message that says what was expected
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.label; }

class MalformedSuite : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedSuite, ReportsFileFieldAndExpectation) {
  const Case& c = GetParam();
  Diagnostics d = c.patch ? parsePatched(c.text) : parseText(c.text);
  ASSERT_FALSE(d.empty()) << "accepted: " << c.text;
  std::string want = std::string("case.json: ") + c.path + (*c.path ? ": " : "");
  bool found = false;
  for (const Diagnostic& item : d.items()) {
    EXPECT_EQ(item.file, "case.json");
    if (item.str().rfind(want, 0) == 0 && item.message.find(c.message) != std::string::npos) found = true;
  }
  EXPECT_TRUE(found) << "wanted \"" << want << "..." << c.message << "...\"; got:\n" << d.str();
}

const Case kCases[] = {
    {"syntax_error", R"({"scenarios": [)", false, "line 1, column 16", "not valid JSON"},
    {"trailing_comma", "{\"scenarios\": [],\n}", false, "line 2, column 1", "not valid JSON"},
    {"nan_literal", R"({"scenarios": [{"frames": NaN}]})", false, "line 1, column 27", "not valid JSON"},
    {"top_level_array", "[]", false, "", "expected a suite object at the top level"},
    {"missing_scenarios", R"({"name": "x"})", false, "scenarios", "missing required array of scenarios"},
    {"empty_scenarios", R"({"scenarios": []})", false, "scenarios", "expected an array of 1 to 10000 elements, got 0"},
    {"unknown_top_key", R"({"scenario": [], "scenarios": [1]})", false, "scenario", "did you mean \"scenarios\"?"},
    {"wrong_schema_version", R"({"schema_version": 2, "scenarios": [1]})", false, "schema_version", "expected an integer in [1, 1], got 2"},
    {"scenario_not_object", R"({"scenarios": [42]})", false, "scenarios[0]", "expected a scenario object, got 42"},
    {"zero_width", R"({"resolution": [0, 180]})", true, "scenarios[0].resolution[0]", "width: expected an integer in [1, 8192], got 0"},
    {"huge_height", R"({"resolution": [320, 100000]})", true, "scenarios[0].resolution[1]", "height: expected an integer in [1, 8192]"},
    {"too_many_pixels", R"({"resolution": [8192, 8192]})", true, "scenarios[0].resolution", "more than 33177600 pixels"},
    {"fractional_width", R"({"resolution": [1.5, 2]})", true, "scenarios[0].resolution[0]", "got 1.5"},
    {"resolution_string", R"({"resolution": "big"})", true, "scenarios[0].resolution", "expected an array, got \"big\""},
    {"resolution_three", R"({"resolution": [1, 2, 3]})", true, "scenarios[0].resolution", "expected an array of 2 elements, got 3"},
    {"zero_frames", R"({"frames": 0})", true, "scenarios[0].frames", "expected an integer in [1, 100000], got 0"},
    {"frames_string", R"({"frames": "8"})", true, "scenarios[0].frames", "got \"8\""},
    {"huge_number", "{\"scenarios\": [\n  {\"frame_rate\": 1e999}]}", false, "line 2, column 18", "number overflow"},
    {"nan_string", R"({"frame_rate": "NaN"})", true, "scenarios[0].frame_rate", "expected a number in"},
    {"unknown_scenario_key", R"({"frame": 3})", true, "scenarios[0].frame", "did you mean \"frames\"?"},
    {"missing_name", R"({"name": null})", true, "scenarios[0].name", "missing required string"},
    {"bad_name", R"({"name": "has space"})", true, "scenarios[0].name", "names may hold letters"},
    {"missing_description", R"({"description": null})", true, "scenarios[0].description", "missing required string"},
    {"missing_camera", R"({"camera": null})", true, "scenarios[0].camera", "missing required camera"},
    {"camera_eye_is_target", R"({"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}})", true, "scenarios[0].camera.target", "target must differ from eye"},
    {"camera_zero_fov", R"({"camera": {"fov_y_deg": 0}})", true, "scenarios[0].camera.fov_y_deg", "expected a number in [1, 170], got 0"},
    {"camera_up_parallel", R"({"camera": {"up": [0, -1, -2]}})", true, "scenarios[0].camera.up", "must not be parallel"},
    {"camera_path_and_eye", R"({"camera": {"path": [{"t": 0, "eye": [0, 1, 5], "target": [0, 0, 0]}]}})", true, "scenarios[0].camera.eye",
     "takes its poses from the path"},
    {"camera_path_time_order", R"({"camera": {"eye": null, "target": null, "fov_y_deg": null, "path": [{"t": 1, "eye": [0, 1, 5], "target": [0, 0, 0]}, {"t": 1, "eye": [0, 2, 5], "target": [0, 0, 0]}]}})",
     true, "scenarios[0].camera.path[1].t", "path times must increase"},
    {"camera_far_before_near", R"({"camera": {"near": 10, "far": 5}})", true, "scenarios[0].camera.far", "far must be greater than near"},
    {"vec3_two_numbers", R"({"camera": {"eye": [0, 1]}})", true, "scenarios[0].camera.eye", "expected an array of 3 elements, got 2"},
    {"no_lights", R"({"lights": []})", true, "scenarios[0].lights", "expected an array of 1 to 16 elements, got 0"},
    {"unknown_light_type", R"({"lights": [{"type": "area"}]})", true, "scenarios[0].lights[0].type",
     "expected one of \"directional\", \"spot\", \"point\", \"rect\", got \"area\""},
    {"light_missing_type", R"({"lights": [{"direction": [0, -1, 0]}]})", true, "scenarios[0].lights[0].type", "missing required light type"},
    {"directional_missing_direction", R"({"lights": [{"type": "directional"}]})", true, "scenarios[0].lights[0].direction", "missing required [x, y, z]"},
    {"zero_direction", R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})", true, "scenarios[0].lights[0].direction",
     "expected a non-zero direction"},
    {"directional_with_radius", R"({"lights": [{"type": "directional", "direction": [0, -1, 0], "radius": 1}]})", true,
     "scenarios[0].lights[0].radius", "unknown key \"radius\""},
    {"spot_inner_over_outer", R"({"lights": [{"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "inner_cone_deg": 40, "outer_cone_deg": 30}]})",
     true, "scenarios[0].lights[0].inner_cone_deg", "must not exceed outer_cone_deg"},
    {"point_radius_over_range", R"({"lights": [{"type": "point", "position": [0, 5, 0], "radius": 5, "range": 2}]})", true,
     "scenarios[0].lights[0].radius", "radius must be smaller than range"},
    {"negative_radius", R"({"lights": [{"type": "point", "position": [0, 5, 0], "radius": -1}]})", true, "scenarios[0].lights[0].radius",
     "expected a number in [0, 1e+07], got -1"},
    {"rect_missing_size", R"({"lights": [{"type": "rect", "position": [0, 5, 0], "direction": [0, -1, 0]}]})", true,
     "scenarios[0].lights[0].size", "missing required [width, height]"},
    {"rect_up_parallel", R"({"lights": [{"type": "rect", "position": [0, 5, 0], "direction": [0, -1, 0], "up": [0, 2, 0], "size": [1, 1]}]})", true,
     "scenarios[0].lights[0].up", "must not be parallel to direction"},
    {"light_keyframes_order", R"({"lights": [{"type": "point", "position": [0, 5, 0], "keyframes": [{"t": 1}, {"t": 0.5}]}]})", true,
     "scenarios[0].lights[0].keyframes[1].t", "keyframe times must increase"},
    {"empty_geometry", R"({"geometry": []})", true, "scenarios[0].geometry", "expected an array of 1 to 4096 elements, got 0"},
    {"procedural_and_gltf", R"({"geometry": [{"procedural": "grazing_ground", "gltf": "assets/triangle.gltf"}]})", true,
     "scenarios[0].geometry[0]", "not both"},
    {"unknown_generator", R"({"geometry": [{"procedural": "teapot"}]})", true, "scenarios[0].geometry[0].procedural",
     "unknown procedural generator \"teapot\""},
    {"unknown_generator_param", R"({"geometry": [{"procedural": "translucent_panes", "params": {"panes": 2}}]})", true,
     "scenarios[0].geometry[0].params.panes", "unknown parameter \"panes\" of generator translucent_panes"},
    {"generator_param_range", R"({"geometry": [{"procedural": "translucent_panes", "params": {"layers": 7}}]})", true,
     "scenarios[0].geometry[0].params.layers", "expected a number in [0, 4], got 7"},
    {"generator_param_integer", R"({"geometry": [{"procedural": "translucent_panes", "params": {"layers": 2.5}}]})", true,
     "scenarios[0].geometry[0].params.layers", "expected an integer"},
    {"missing_asset", R"({"geometry": [{"gltf": "assets/nothing.gltf"}]})", true, "scenarios[0].geometry[0].gltf",
     "file \"assets/nothing.gltf\" does not exist"},
    {"escaping_path", R"({"geometry": [{"gltf": "../outside/escape.gltf"}]})", true, "scenarios[0].geometry[0].gltf",
     "leaves the suite folder"},
    {"absolute_escaping_path", R"({"geometry": [{"gltf": "/etc/passwd"}]})", true, "scenarios[0].geometry[0].gltf", "leaves the suite folder"},
    {"unsupported_extension", R"({"geometry": [{"gltf": "assets/vendor_extension.gltf"}]})", true, "scenarios[0].geometry[0].gltf",
     "requires extension \"AMD_split_roughnessMetallic\""},
    {"clip_on_procedural", R"({"geometry": [{"procedural": "grazing_ground", "animation": {"clip": {"name": "Walk"}}}]})", true,
     "scenarios[0].geometry[0].animation.clip", "this item is procedural"},
    {"unknown_clip", R"({"geometry": [{"gltf": "assets/triangle.gltf", "animation": {"clip": {"name": "Dance"}}}]})", true,
     "scenarios[0].geometry[0].animation.clip.name", "has no animation \"Dance\""},
    {"missing_texture", R"({"geometry": [{"procedural": "grazing_ground", "material": {"texture": "assets/none.png"}}]})", true,
     "scenarios[0].geometry[0].material.texture", "does not exist"},
    {"two_rotations", R"({"geometry": [{"procedural": "grazing_ground", "transform": {"rotation_deg": [0, 90, 0], "rotation_quat": [0, 0, 0, 1]}}]})",
     true, "scenarios[0].geometry[0].transform.rotation_quat", "not both"},
    {"non_unit_quat", R"({"geometry": [{"procedural": "grazing_ground", "transform": {"rotation_quat": [0, 0, 0, 0.5]}}]})", true,
     "scenarios[0].geometry[0].transform.rotation_quat", "unit quaternion"},
    {"zero_scale", R"({"geometry": [{"procedural": "grazing_ground", "transform": {"scale": 0}}]})", true,
     "scenarios[0].geometry[0].transform.scale", "expected a number in [1e-06, 1e+06], got 0"},
    {"empty_instances", R"({"geometry": [{"procedural": "grazing_ground", "instances": []}]})", true, "scenarios[0].geometry[0].instances",
     "expected an array of 1 to 100000 elements, got 0"},
    {"lod_out_of_range", R"({"geometry": [{"procedural": "grazing_ground", "lod": 9}]})", true, "scenarios[0].geometry[0].lod",
     "expected an integer in [0, 6], got 9"},
    {"bad_material_kind", R"({"geometry": [{"procedural": "grazing_ground", "material": {"kind": "glass"}}]})", true,
     "scenarios[0].geometry[0].material.kind", "got \"glass\""},
    {"bad_jitter", R"({"jitter": {"sequence": "halton"}})", true, "scenarios[0].jitter.sequence", "got \"halton\""},
    {"bad_depth_mode", R"({"renderer": {"depth_mode": "jitter"}})", true, "scenarios[0].renderer.depth_mode",
     "expected one of \"jittered\", \"unjittered\", \"reconstructed\", got \"jitter\""},
    {"zero_tile", R"({"renderer": {"tile_size": 0}})", true, "scenarios[0].renderer.tile_size", "expected an integer in [1, 256], got 0"},
    {"adaptive_bool", R"({"renderer": {"adaptive": {"enabled": "yes"}}})", true, "scenarios[0].renderer.adaptive.enabled",
     "expected true or false, got \"yes\""},
    {"hybrid_with_denoiser", R"({"renderer": {"denoiser": {"enabled": true}, "shadow_maps": {"enabled": true, "ray_traced_distance": 40}}})", true,
     "scenarios[0].renderer.shadow_maps.ray_traced_distance", "the hybrid with the denoiser is not implemented yet"},
    {"blend_width_without_hybrid", R"({"renderer": {"shadow_maps": {"enabled": true, "blend_width": 4}}})", true,
     "scenarios[0].renderer.shadow_maps.blend_width", "has no effect without the hybrid"},
    {"hybrid_per_light_count", R"({"renderer": {"shadow_maps": {"enabled": true, "ray_traced_distance": [10, 20]}}})", true,
     "scenarios[0].renderer.shadow_maps.ray_traced_distance", "one per light (1), got 2 values"},
    {"hybrid_negative", R"({"renderer": {"shadow_maps": {"enabled": true, "ray_traced_distance": -1}}})", true,
     "scenarios[0].renderer.shadow_maps.ray_traced_distance", "expected a number in [0, 1e+06], got -1"},
    {"blend_region_without_hybrid", R"({"gates": [{"metric": "rmse", "region": "before_blend", "threshold": 1}]})", true,
     "scenarios[0].gates[0].region", "region before_blend is bounded by the hybrid's band, and this scenario has no hybrid"},
    {"raytraced_without_hybrid", R"({"renderer": {"shadow_maps": {"enabled": true}}, "gates": [{"metric": "rmse", "buffer": "raytraced", "threshold": 1}]})",
     true, "scenarios[0].gates[0].buffer", "the raytraced buffer is the rays' own visibility beside the hybrid's"},
    {"blend_seam_without_hybrid", R"({"gates": [{"metric": "blend_seam", "threshold": 1}]})", true, "scenarios[0].gates[0].metric",
     "blend_seam profiles the hybrid's band, and this scenario has no hybrid"},
    {"blend_seam_without_width", R"({"renderer": {"shadow_maps": {"enabled": true, "ray_traced_distance": 8}}, "gates": [{"metric": "blend_seam", "threshold": 1}]})",
     true, "scenarios[0].gates[0].metric", "light 0's band has no width"},
    {"blend_seam_per_region", R"({"renderer": {"shadow_maps": {"enabled": true, "ray_traced_distance": 8, "blend_width": 2}},
                                  "gates": [{"metric": "blend_seam", "region": "blend", "threshold": 1}]})",
     true, "scenarios[0].gates[0].region", "metric blend_seam is measured over the whole image: region must be \"all\""},
    {"against_flip", R"({"renderer": {"shadow_maps": {"enabled": true}}, "gates": [{"metric": "flip_mean", "against": "shadowmap", "threshold": 1}]})",
     true, "scenarios[0].gates[0].against", "against takes an image metric other than FLIP's and blend_seam"},
    {"against_itself", R"({"gates": [{"metric": "rmse", "against": "visibility", "threshold": 1}]})", true, "scenarios[0].gates[0].against",
     "against names the gate's own buffer"},
    {"against_with_versus", R"({"renderer": {"shadow_maps": {"enabled": true}}, "gates": [{"metric": "rmse", "versus": "shadowmap", "against": "shadowmap", "threshold": 1}]})",
     true, "scenarios[0].gates[0].against", "against and versus cannot both be given"},
    {"against_unwritten", R"({"gates": [{"metric": "rmse", "against": "shadowmap", "threshold": 1}]})", true, "scenarios[0].gates[0].against",
     "only the shadow_maps pass writes the shadowmap buffer"},
    {"against_accumulated", R"({"gates": [{"metric": "rmse", "against": "accumulated", "threshold": 1}]})", true, "scenarios[0].gates[0].against",
     "the accumulated buffer is a mean over frames"},
    {"shadow_map_cascades_while_off", R"({"renderer": {"shadow_maps": {"cascades": 2}}})", true, "scenarios[0].renderer.shadow_maps.cascades",
     "has no effect with shadow maps off (renderer.shadow_maps.enabled is false by default)"},
    {"shadow_map_resolution_while_off", R"({"renderer": {"shadow_maps": {"enabled": false, "resolution": 512}}})", true,
     "scenarios[0].renderer.shadow_maps.resolution", "renderer.shadow_maps.enabled is false at scenarios[0].renderer.shadow_maps.enabled"},
    {"shadow_map_bias_while_off", R"({"renderer": {"shadow_maps": {"depth_bias": 2}}})", true, "scenarios[0].renderer.shadow_maps.depth_bias",
     "has no effect with shadow maps off"},
    {"shadow_map_cascades_without_a_sun",
     R"({"lights": [{"type": "point", "position": [0, 4, 0], "radius": 0.2, "range": 10}], "renderer": {"shadow_maps": {"enabled": true, "split_lambda": 0.5}}})",
     true, "scenarios[0].renderer.shadow_maps.split_lambda", "only a directional light's shadow map has cascades"},
    {"shadow_map_resolution_range", R"({"renderer": {"shadow_maps": {"enabled": true, "resolution": 8192}}})", true,
     "scenarios[0].renderer.shadow_maps.resolution", "expected an integer in [64, 4096], got 8192"},
    {"versus_on_a_cost", R"({"gates": [{"metric": "frame_ms", "versus": "denoised", "threshold": 1}]})", true, "scenarios[0].gates[0].versus",
     "versus takes an image metric on two buffers, and frame_ms is not an image metric"},
    {"versus_its_own_buffer", R"({"gates": [{"metric": "rmse", "versus": "visibility", "threshold": 1}]})", true, "scenarios[0].gates[0].versus",
     "versus names the gate's own buffer, \"visibility\": give the other one"},
    {"versus_with_baseline", R"({"gates": [{"metric": "rmse", "versus": "accumulated", "comparison": "baseline", "threshold": 0.1}]})", true,
     "scenarios[0].gates[0].versus", "a baseline gate compares with another run"},
    {"versus_unwritten", R"({"gates": [{"metric": "rmse", "versus": "shadowmap", "threshold": 1}]})", true, "scenarios[0].gates[0].versus",
     "only the shadow_maps pass writes the shadowmap buffer"},
    {"cost_gates_without_any", R"({"cost_gates": false})", true, "scenarios[0].cost_gates",
     "has no effect: this suite has no cost_gates for the scenario to leave out"},
    {"cost_gates_in_a_control", R"({"known_bad": [{"name": "k", "description": "d", "set": {"cost_gates": false}}]})", true,
     "scenarios[0].known_bad[0].set.cost_gates", "a control changes how the scenario renders, not its cost_gates"},
    {"gate_shadowmap_without_shadow_maps", R"({"gates": [{"metric": "rmse", "buffer": "shadowmap", "threshold": 1}]})", true,
     "scenarios[0].gates[0].buffer", "only the shadow_maps pass writes the shadowmap buffer, and renderer.shadow_maps.enabled is false by default"},
    {"adaptive_threshold_while_off", R"({"renderer": {"adaptive": {"hit_t_threshold": 0.25}}})", true,
     "scenarios[0].renderer.adaptive.hit_t_threshold", "has no effect with adaptive sampling off (renderer.adaptive.enabled is false by default)"},
    {"adaptive_include_center_while_off", R"({"renderer": {"adaptive": {"enabled": false, "include_center": true}}})", true,
     "scenarios[0].renderer.adaptive.include_center", "renderer.adaptive.enabled is false at scenarios[0].renderer.adaptive.enabled"},
    {"adaptive_visibility_threshold_while_off", R"({"renderer": {"adaptive": {"visibility_threshold": 0.2}}})", true,
     "scenarios[0].renderer.adaptive.visibility_threshold", "has no effect with adaptive sampling off"},
    {"phase2_never_while_adaptive_off", R"({"renderer": {"debug": {"adaptive_phase2_never": true}}})", true,
     "scenarios[0].renderer.debug.adaptive_phase2_never", "has no effect with adaptive sampling off"},
    {"rays_per_pixel_with_adaptive", R"({"renderer": {"rays_per_pixel": 4, "adaptive": {"enabled": true}}})", true,
     "scenarios[0].renderer.rays_per_pixel", "has no effect with adaptive sampling, which casts one ray a pixel"},
    {"threshold_with_phase2_never", R"({"renderer": {"adaptive": {"enabled": true, "visibility_threshold": 0.2}, "debug": {"adaptive_phase2_never": true}}})",
     true, "scenarios[0].renderer.adaptive.visibility_threshold", "phase 2, which reads it, never runs"},
    {"denoiser_radius_while_off", R"({"renderer": {"denoiser": {"radius": 8}}})", true, "scenarios[0].renderer.denoiser.radius",
     "has no effect with the denoiser off (renderer.denoiser.enabled is false by default)"},
    {"denoiser_edge_stopping_while_off", R"({"renderer": {"denoiser": {"edge_stopping": false}}})", true,
     "scenarios[0].renderer.denoiser.edge_stopping", "has no effect with the denoiser off"},
    {"depth_sigma_without_edge_stopping", R"({"renderer": {"denoiser": {"enabled": true, "edge_stopping": false, "depth_sigma": 0.5}}})", true,
     "scenarios[0].renderer.denoiser.depth_sigma", "has no effect without edge stopping"},
    {"normal_sigma_while_denoiser_off", R"({"renderer": {"denoiser": {"normal_sigma": 0.5}}})", true,
     "scenarios[0].renderer.denoiser.normal_sigma", "has no effect with the denoiser off"},
    {"control_sets_unused_radius", R"({"known_bad": [{"name": "r", "description": "d", "set": {"renderer": {"denoiser": {"radius": 2}}}}]})",
     true, "scenarios[0].known_bad[0].set.renderer.denoiser.radius", "has no effect with the denoiser off"},
    {"gate_on_untimed_pass", R"({"gates": [{"metric": "pass_ms", "pass": "composite", "comparison": "baseline", "threshold": 0.1}]})", true,
     "scenarios[0].gates[0].pass", "no frame of this scenario times pass \"composite\": the composite is a debug image made on the CPU"},
    {"gate_on_denoise_without_denoiser", R"({"gates": [{"metric": "pass_ms", "pass": "denoise", "comparison": "baseline", "threshold": 0.1}]})",
     true, "scenarios[0].gates[0].pass", "the denoise pass runs only with the denoiser, and renderer.denoiser.enabled is false by default"},
    {"gate_on_unjittered_gbuffer_when_jittered",
     R"({"renderer": {"depth_mode": "jittered"}, "gates": [{"metric": "pass_ms", "pass": "gbuffer_unjittered", "comparison": "baseline", "threshold": 0.1}]})",
     true, "scenarios[0].gates[0].pass", "runs only with renderer.depth_mode \"unjittered\""},
    {"delay_on_untimed_pass", R"({"renderer": {"debug": {"delay_ms": {"adaptive": 5}}}})", true, "scenarios[0].renderer.debug.delay_ms.adaptive",
     "both adaptive phases are timed as the shadows pass"},
    {"delay_on_denoise_without_denoiser", R"({"renderer": {"debug": {"delay_ms": {"denoise": 5}}}})", true,
     "scenarios[0].renderer.debug.delay_ms.denoise", "the denoise pass runs only with the denoiser, and renderer.denoiser.enabled is false by default"},
    {"delay_on_unjittered_gbuffer_when_jittered", R"({"renderer": {"depth_mode": "jittered", "debug": {"delay_ms": {"gbuffer_unjittered": 5}}}})", true,
     "scenarios[0].renderer.debug.delay_ms.gbuffer_unjittered", "runs only with renderer.depth_mode \"unjittered\""},
    {"history_weight_too_large", R"({"renderer": {"debug": {"history_weight": 1}}})", true, "scenarios[0].renderer.debug.history_weight", "in [0, 0.99], got 1"},
    {"cone_scale_without_a_cone", R"({"renderer": {"debug": {"cone_scale": 1.5}}})", true, "scenarios[0].renderer.debug.cone_scale",
     "no light of this scenario is a spot or rect light"},
    {"range_scale_without_a_range", R"({"renderer": {"debug": {"range_scale": 2}}})", true, "scenarios[0].renderer.debug.range_scale",
     "every light of this scenario is directional"},
    {"blas_refit_off_without_deforming_geometry", R"({"renderer": {"debug": {"blas_refit": false}}})", true, "scenarios[0].renderer.debug.blas_refit",
     "no geometry of this scenario deforms"},
    {"light_size_scale_negative", R"({"renderer": {"debug": {"light_size_scale": -1}}})", true, "scenarios[0].renderer.debug.light_size_scale", "in [0, 10], got -1"},
    {"curve_unknown_metric", R"({"curves": [{"name": "c", "vary": "rays_per_pixel", "values": [1, 2], "x": "rays", "y": "rmse"}]})", true,
     "scenarios[0].curves[0].x", "does not start with a metric name"},
    {"curve_bad_value", R"({"curves": [{"name": "c", "vary": "rays_per_pixel", "values": [1, 0], "x": "rays_per_pixel", "y": "rmse"}]})", true,
     "scenarios[0].curves[0].values[1]", "in [1, 64], got 0"},
    {"curve_without_vary", R"({"curves": [{"name": "c", "values": [1, 2], "x": "rays_per_pixel", "y": "rmse"}]})", true,
     "scenarios[0].curves[0].vary", "missing required"},
    {"delay_unknown_pass", R"({"renderer": {"debug": {"delay_ms": {"raytrace": 5}}}})", true, "scenarios[0].renderer.debug.delay_ms.raytrace",
     "unknown pass \"raytrace\""},
    {"reference_frame_out_of_range", R"({"reference": {"frames": [0, 9]}})", true, "scenarios[0].reference.frames[1]",
     "expected a number in [0, 3], got 9"},
    {"reference_zero_spp", R"({"reference": {"samples_per_pixel": 0}})", true, "scenarios[0].reference.samples_per_pixel",
     "expected an integer in [1, 65536], got 0"},
    {"duplicate_seed_offsets", R"({"seeds": {"offsets": [1, 1]}})", true, "scenarios[0].seeds.offsets", "must be distinct"},
    {"unknown_metric", R"({"gates": [{"metric": "ssim", "threshold": 1}]})", true, "scenarios[0].gates[0].metric", "unknown metric \"ssim\""},
    {"pass_metric_without_pass", R"({"gates": [{"metric": "pass_ms", "comparison": "baseline", "threshold": 0.1}]})", true,
     "scenarios[0].gates[0].pass", "needs the pass it times"},
    {"gate_on_final", R"({"gates": [{"metric": "rmse", "buffer": "final", "threshold": 1}]})", true, "scenarios[0].gates[0].buffer",
     "no pass writes the final buffer yet"},
    {"gate_unknown_buffer", R"({"gates": [{"metric": "rmse", "buffer": "colour", "threshold": 1}]})", true, "scenarios[0].gates[0].buffer",
     "expected one of \"visibility\", \"denoised\", \"shadowmap\", \"raytraced\", \"accumulated\", got \"colour\""},
    {"gate_denoised_without_denoiser", R"({"gates": [{"metric": "rmse", "buffer": "denoised", "threshold": 1}]})", true,
     "scenarios[0].gates[0].buffer", "only the denoiser writes the denoised buffer, and renderer.denoiser.enabled is false by default"},
    {"gate_accumulated_moving", R"({"gates": [{"metric": "rmse", "buffer": "accumulated", "threshold": 1}],
       "lights": [{"type": "point", "position": [0, 5, 0], "keyframes": [{"t": 0}, {"t": 1, "position": [1, 5, 0]}]}]})", true,
     "scenarios[0].gates[0].buffer", "the accumulated buffer is the mean of a still view's frames, and here lights[0] has keyframes"},
    {"gate_temporal_on_denoised", R"({"renderer": {"denoiser": {"enabled": true}}, "gates": [{"metric": "temporal_std_mean", "buffer": "denoised", "threshold": 1}]})",
     true, "scenarios[0].gates[0].buffer", "temporal metrics are measured on the visibility and shadowmap buffers (lag_frames on visibility only)"},
    {"gate_temporal_on_shadowmap_off", R"({"gates": [{"metric": "temporal_std_mean", "buffer": "shadowmap", "threshold": 1}]})", true,
     "scenarios[0].gates[0].buffer", "only the shadow_maps pass writes the shadowmap buffer"},
    {"gate_lag_on_shadowmap", R"({"renderer": {"shadow_maps": {"enabled": true}}, "gates": [{"metric": "lag_frames", "buffer": "shadowmap", "threshold": 1}]})",
     true, "scenarios[0].gates[0].buffer", "lag_frames on visibility only"},
    {"gate_lag_in_a_region", R"({"gates": [{"metric": "lag_frames", "region": "penumbra", "threshold": 1}]})", true,
     "scenarios[0].gates[0].region", "measured over the whole image: region must be \"all\""},
    {"gate_lag_when_nothing_moves", R"({"gates": [{"metric": "lag_frames", "threshold": 1}]})", true, "scenarios[0].gates[0].metric",
     "nothing in this scenario moves"},
    {"gate_reprojected_still_camera", R"({"gates": [{"metric": "temporal_reprojected_change", "threshold": 1}]})", true,
     "scenarios[0].gates[0].metric", "follows the motion vectors of a moving camera"},
    {"gate_lag_without_every_reference", R"({"gates": [{"metric": "lag_frames", "threshold": 1}], "reference": {"frames": [0, 2]},
       "camera": {"eye": null, "target": null, "fov_y_deg": null, "path": [{"t": 0, "eye": [0, 5, 10], "target": [0, 0, 0]}, {"t": 1, "eye": [1, 5, 10], "target": [0, 0, 0]}]}})",
     true, "scenarios[0].gates[0].metric", "needs a reference at every timed frame, and reference.frames lists 2 of 4"},
    {"gate_temporal_one_frame", R"({"frames": 1, "gates": [{"metric": "temporal_std_mean", "threshold": 1}]})", true, "scenarios[0].gates[0].metric",
     "temporal metrics need at least 2 timed frames"},
    {"gate_cost_in_a_region", R"({"gates": [{"metric": "frame_ms", "region": "lit", "threshold": 1}]})", true, "scenarios[0].gates[0].region",
     "metric frame_ms is not per region"},
    {"gate_cost_on_a_buffer", R"({"gates": [{"metric": "pass_ms", "pass": "shadows", "buffer": "accumulated", "threshold": 1}]})", true,
     "scenarios[0].gates[0].buffer", "metric pass_ms is not per buffer"},
    {"gate_cost_per_light", R"({"gates": [{"metric": "rays_cast", "light": 0, "threshold": 1}]})", true, "scenarios[0].gates[0].light",
     "metric rays_cast is not per light"},
    {"control_turns_off_what_a_gate_reads", R"({"renderer": {"denoiser": {"enabled": true}}, "gates": [{"name": "d", "metric": "rmse", "buffer": "denoised", "threshold": 1}],
       "known_bad": [{"name": "off", "description": "d", "set": {"renderer": {"denoiser": {"enabled": false}}}}]})", true,
     "scenarios[0].known_bad[0].set", "gate \"d\" cannot be measured with this patch: only the denoiser writes the denoised buffer"},
    {"gate_on_blas_of_static_geometry", R"({"gates": [{"metric": "pass_ms", "pass": "blas", "comparison": "baseline", "threshold": 0.1}]})",
     true, "scenarios[0].gates[0].pass", "no geometry of this scenario deforms"},
    {"control_untimes_a_gated_pass", R"({"renderer": {"denoiser": {"enabled": true}},
       "gates": [{"name": "cost", "metric": "pass_ms", "pass": "denoise", "comparison": "baseline", "threshold": 0.1}],
       "known_bad": [{"name": "off", "description": "d", "set": {"renderer": {"denoiser": {"enabled": false}}}, "expect_fail": ["cost"]}]})", true,
     "scenarios[0].known_bad[0].set", "gate \"cost\" cannot be measured with this patch: the denoise pass runs only with the denoiser, and renderer.denoiser.enabled is false"},
    {"gate_on_unjittered_gbuffer_without_jitter", R"({"renderer": {"depth_mode": "unjittered"},
       "gates": [{"name": "cost", "metric": "pass_ms", "pass": "gbuffer_unjittered", "comparison": "baseline", "threshold": 0.1}]})", true,
     "scenarios[0].gates[0].pass", "runs only when the camera is jittered (jitter.sequence)"},
    {"delay_on_unjittered_gbuffer_without_jitter", R"({"renderer": {"debug": {"delay_ms": {"gbuffer_unjittered": 5}}}})", true,
     "scenarios[0].renderer.debug.delay_ms.gbuffer_unjittered", "runs only when the camera is jittered (jitter.sequence)"},
    {"control_untimes_the_unjittered_gbuffer", R"({"renderer": {"depth_mode": "unjittered"}, "jitter": {"sequence": "halton23"},
       "gates": [{"name": "cost", "metric": "pass_ms", "pass": "gbuffer_unjittered", "comparison": "baseline", "threshold": 0.1}],
       "known_bad": [{"name": "jittered", "description": "d", "set": {"renderer": {"depth_mode": "jittered"}}}]})", true,
     "scenarios[0].known_bad[0].set", "gate \"cost\" cannot be measured with this patch: the non-jittered G-buffer pass runs only with renderer.depth_mode \"unjittered\""},
    {"curve_on_final", R"({"curves": [{"name": "c", "vary": "rays_per_pixel", "values": [1, 2], "x": "rays_per_pixel", "y": "rmse/final/penumbra/light0"}]})",
     true, "scenarios[0].curves[0].y", "\"rmse/final/penumbra/light0\": no pass writes the final buffer yet"},
    {"curve_on_denoised_without_denoiser", R"({"curves": [{"name": "c", "vary": "rays_per_pixel", "values": [1, 2], "x": "rays_per_pixel", "y": "rmse/denoised/all/light0"}]})",
     true, "scenarios[0].curves[0].y", "only the denoiser writes the denoised buffer"},
    {"curve_unknown_buffer", R"({"curves": [{"name": "c", "vary": "rays_per_pixel", "values": [1, 2], "x": "rays_per_pixel", "y": "rmse/vis/all/light0"}]})",
     true, "scenarios[0].curves[0].y", "expected a buffer after the metric (visibility, denoised, shadowmap, raytraced or accumulated), got \"vis\""},
    {"gate_missing_threshold", R"({"gates": [{"metric": "rmse"}]})", true, "scenarios[0].gates[0].threshold", "missing required number"},
    {"gate_bad_comparison", R"({"gates": [{"metric": "rmse", "comparison": "==", "threshold": 1}]})", true, "scenarios[0].gates[0].comparison",
     "got \"==\""},
    {"gate_light_out_of_range", R"({"gates": [{"metric": "rmse", "light": 3, "threshold": 1}]})", true, "scenarios[0].gates[0].light",
     "expected an integer in [-1, 0], got 3"},
    {"duplicate_gate_names", R"({"gates": [{"metric": "rmse", "threshold": 1}, {"metric": "rmse", "threshold": 2}]})", true,
     "scenarios[0].gates[1]", "is used twice"},
    {"control_without_set", R"({"known_bad": [{"name": "x", "description": "d"}]})", true, "scenarios[0].known_bad[0].set",
     "missing required \"set\""},
    {"control_renames", R"({"known_bad": [{"name": "x", "description": "d", "set": {"name": "other"}}]})", true,
     "scenarios[0].known_bad[0].set.name", "not its name"},
    {"control_bad_patch_value", R"({"known_bad": [{"name": "x", "description": "d", "set": {"renderer": {"depth_mode": "wobbly"}}}]})", true,
     "scenarios[0].known_bad[0].set.renderer.depth_mode", "got \"wobbly\""},
    {"control_unknown_patch_key", R"({"known_bad": [{"name": "x", "description": "d", "set": {"renderer": {"normal_ofset": 0}}}]})", true,
     "scenarios[0].known_bad[0].set.renderer.normal_ofset", "did you mean \"normal_offset\"?"},
    {"control_unknown_gate", R"({"known_bad": [{"name": "x", "description": "d", "set": {"frames": 2}, "expect_fail": ["flicker"]}]})", true,
     "scenarios[0].known_bad[0].expect_fail[0]", "no gate named \"flicker\""},
    {"defaults_unknown_key", R"({"defaults": {"renderr": {}}, "scenarios": [{"name": "a", "description": "d"}]})", false, "defaults.renderr",
     "did you mean \"renderer\"?"},
    {"defaults_bad_value", R"({"defaults": {"frames": -1}, "scenarios": [{"name": "a", "description": "d"}]})", false, "defaults.frames",
     "expected an integer in [1, 100000], got -1"},
    {"timing_frames_below_frames", R"({"timing_frames": 2})", true, "scenarios[0].timing_frames",
     "timing_frames (2) must be at least frames (4): every measured frame is timed"},
    {"defaults_name", R"({"defaults": {"name": "x"}, "scenarios": [{"name": "a", "description": "d"}]})", false, "defaults.name",
     "cannot be a default"},
};

INSTANTIATE_TEST_SUITE_P(Parser, MalformedSuite, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.label); });

TEST(SuiteParser, AtLeastThirtyMalformedInputsAreCovered) { EXPECT_GE(std::size(kCases), 30u); }

TEST(SuiteParser, BaseScenarioIsValid) {
  Suite s;
  Diagnostics d = parseText(suiteWith(baseScenario()).dump(), &s);
  ASSERT_TRUE(d.empty()) << d.str();
  ASSERT_EQ(s.scenarios.size(), 1u);
  const Scenario& sc = s.scenarios[0];
  EXPECT_EQ(sc.width, 64u);
  EXPECT_EQ(sc.height, 32u);
  EXPECT_EQ(sc.lights[0].base.type, LightType::Directional);
  EXPECT_FLOAT_EQ(glm::length(sc.lights[0].base.direction), 1.0f);
  EXPECT_EQ(sc.geometry[0].params.at("height"), 1.0);  // generator default filled in
  EXPECT_EQ(sc.gates[0].comparison, Comparison::LessEqual);
}

// The refusals of settings nothing reads, word for word: they say what is unused and why.
TEST(SuiteParser, UnusedSettingsAreRefusedWithTheirReason) {
  Diagnostics d = parsePatched(R"({"renderer": {"denoiser": {"radius": 8}, "shadow_maps": {"cascades": 1, "ray_traced_distance": 40}},
                                   "gates": [{"name": "d", "metric": "rmse", "buffer": "denoised", "threshold": 1}]})");
  std::vector<std::string> got;
  for (const Diagnostic& i : d.items()) got.push_back(i.str());
  EXPECT_EQ(got, (std::vector<std::string>{
                     "case.json: scenarios[0].renderer.shadow_maps.cascades: has no effect with shadow maps off "
                     "(renderer.shadow_maps.enabled is false by default)",
                     "case.json: scenarios[0].renderer.shadow_maps.ray_traced_distance: has no effect with shadow maps off "
                     "(renderer.shadow_maps.enabled is false by default)",
                     "case.json: scenarios[0].renderer.denoiser.radius: has no effect with the denoiser off (renderer.denoiser.enabled is "
                     "false by default)",
                     "case.json: scenarios[0].gates[0].buffer: only the denoiser writes the denoised buffer, and renderer.denoiser.enabled "
                     "is false by default",
                 }));
}

// Defaults are written for the scenarios they serve, and a control that turns a feature off keeps the
// scenario's settings of it: neither is a value asked for where it has no effect.
TEST(SuiteParser, InheritedSettingsOfAFeatureThatIsOffAreAccepted) {
  Json doc = Json::parse(R"({"defaults": {"renderer": {"denoiser": {"radius": 8}, "adaptive": {"hit_t_threshold": 0.25}}}, "scenarios": []})");
  Json on = baseScenario();
  on["renderer"] = Json::parse(R"({"denoiser": {"enabled": true}, "adaptive": {"enabled": true}})");
  on["known_bad"] = Json::parse(R"([{"name": "off", "description": "d", "set": {"renderer": {"denoiser": {"enabled": false}, "adaptive": {"enabled": false}}}}])");
  Json off = baseScenario();
  off["name"] = "off";
  doc["scenarios"] = Json::array({on, off});
  Suite s;
  Diagnostics d = parseText(doc.dump(), &s);
  EXPECT_TRUE(d.empty()) << d.str();
}

// Defaults and unchanged values are accepted, so every resolved scenario `validate` prints parses again.
TEST(SuiteParser, DefaultValuesOfUnusedSettingsAreAccepted) {
  Diagnostics d = parsePatched(R"({"renderer": {"rays_per_pixel": 1, "adaptive": {"enabled": true},
                                   "denoiser": {"radius": 4, "edge_stopping": true, "depth_sigma": 0.02, "normal_sigma": 0.1},
                                   "shadow_maps": {"enabled": false, "cascades": 3, "resolution": 1024, "split_lambda": 0.75,
                                                   "max_distance": 0, "stabilize": true, "depth_bias": 1, "slope_bias": 1,
                                                   "ray_traced_distance": [], "blend_width": []}}})");
  EXPECT_TRUE(d.empty()) << d.str();
}

TEST(SuiteParser, CollectsEveryErrorNotJustTheFirst) {
  Diagnostics d = parsePatched(R"({"frames": 0, "resolution": [0, 0], "renderer": {"tile_size": 0}})");
  EXPECT_EQ(d.items().size(), 4u) << d.str();
}

TEST(SuiteParser, MissingFileNamesIt) {
  Diagnostics d;
  parseSuiteFile(kSuitesDir / "no-such-suite.json", d);
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_THAT(d.items()[0].str(), HasSubstr("no-such-suite.json: no such file"));
}

TEST(SuiteParser, DefaultsApplyAndMergeObjects) {
  Json doc = Json::parse(R"({"defaults": {"frames": 16, "renderer": {"tile_size": 4, "depth_mode": "jittered"}},
                             "scenarios": []})");
  Json a = baseScenario();
  a.erase("frames");
  a["renderer"] = Json{{"depth_mode", "reconstructed"}};
  doc["scenarios"].push_back(a);
  Suite s;
  Diagnostics d = parseText(doc.dump(), &s);
  ASSERT_TRUE(d.empty()) << d.str();
  const Scenario& sc = s.scenarios[0];
  EXPECT_EQ(sc.frames, 16u);
  EXPECT_EQ(sc.renderer.tileSize, 4u);                             // from defaults, under the same object
  EXPECT_EQ(sc.renderer.depthMode, DepthMode::Reconstructed);      // the scenario's own wins
}

TEST(SuiteParser, SuiteCostGatesReachEveryScenarioThatTimesThePass) {
  Json doc = Json::parse(R"({"cost_gates": [{"pass": "shadows", "threshold": 0.15}, {"pass": "denoise", "threshold": 0.2}],
                             "scenarios": []})");
  Json plain = baseScenario();
  Json denoised = baseScenario();
  denoised["name"] = "denoised";
  denoised["renderer"] = Json{{"denoiser", {{"enabled", true}}}};
  Json own = baseScenario();
  own["name"] = "own";
  own["gates"].push_back(Json{{"name", "cost-shadows"}, {"metric", "pass_ms"}, {"pass", "shadows"}, {"comparison", "baseline"}, {"threshold", 0.5}});
  Json none = baseScenario();
  none["name"] = "none";
  none["cost_gates"] = false;
  doc["scenarios"] = Json::array({plain, denoised, own, none});
  Suite s;
  Diagnostics d = parseText(doc.dump(), &s);
  ASSERT_TRUE(d.empty()) << d.str();
  auto costGates = [](const Scenario& sc) {
    std::map<std::string, double> out;
    for (const GateSpec& g : sc.gates)
      if (g.metric == "pass_ms") {
        EXPECT_EQ(g.comparison, Comparison::Baseline);
        out[g.name + ":" + g.pass] = g.threshold;
      }
    return out;
  };
  EXPECT_EQ(costGates(s.scenarios[0]), (std::map<std::string, double>{{"cost-shadows:shadows", 0.15}})) << "no denoise pass without the denoiser";
  EXPECT_EQ(costGates(s.scenarios[1]), (std::map<std::string, double>{{"cost-shadows:shadows", 0.15}, {"cost-denoise:denoise", 0.2}}));
  EXPECT_EQ(costGates(s.scenarios[2]), (std::map<std::string, double>{{"cost-shadows:shadows", 0.5}})) << "the scenario's own gate wins";
  EXPECT_EQ(s.scenarios[0].gates.back().where.path, "cost_gates[0]");
  EXPECT_TRUE(costGates(s.scenarios[3]).empty()) << "cost_gates false leaves the suite's out";
}

TEST(SuiteParser, SuiteCostGatesOnPassesNoFrameTimesAreRefused) {
  Diagnostics d = parseText(R"({"cost_gates": [{"pass": "composite", "threshold": 0.1}, {"pass": "nope", "threshold": 0.1}, {"pass": "shadows"}],
                               "scenarios": [{"name": "a", "description": "a", "geometry": [{"procedural": "straight_edge_blocker"}],
                                              "lights": [{"type": "directional", "direction": [0, -1, 0]}]}]})");
  EXPECT_THAT(d.str(), HasSubstr("cost_gates[0].pass: no frame ever times pass \"composite\""));
  EXPECT_THAT(d.str(), HasSubstr("cost_gates[1].pass: unknown pass \"nope\""));
  EXPECT_THAT(d.str(), HasSubstr("cost_gates[2].threshold"));
}

TEST(SuiteParser, DefaultsErrorReportedOnceForManyScenarios) {
  Json doc = Json::parse(R"({"defaults": {"frames": 0}, "scenarios": []})");
  for (const char* name : {"a", "b", "c"}) {
    Json s = baseScenario();
    s.erase("frames");
    s["name"] = name;
    doc["scenarios"].push_back(s);
  }
  Diagnostics d = parseText(doc.dump());
  ASSERT_EQ(d.items().size(), 1u) << d.str();
  EXPECT_EQ(d.items()[0].path, "defaults.frames");
}

TEST(SuiteParser, ControlScenarioIsTheScenarioWithThePatch) {
  Json s = baseScenario();
  s["known_bad"] = Json::parse(R"([{"name": "jittered-depth", "description": "origins jitter",
                                   "set": {"renderer": {"depth_mode": "jittered"}}, "expect_fail": ["quality"]}])");
  s["renderer"] = Json{{"tile_size", 16}};
  Suite suite;
  Diagnostics d = parseText(suiteWith(s).dump(), &suite);
  ASSERT_TRUE(d.empty()) << d.str();
  const ControlSpec& c = suite.scenarios[0].knownBad.at(0);
  ASSERT_TRUE(c.scenario);
  EXPECT_EQ(c.scenario->renderer.depthMode, DepthMode::Jittered);
  EXPECT_EQ(c.scenario->renderer.tileSize, 16u);  // the rest of the scenario is unchanged
  EXPECT_EQ(suite.scenarios[0].renderer.depthMode, DepthMode::Unjittered);
  EXPECT_EQ(c.expectFail, std::vector<std::string>{"quality"});
}

TEST(SuiteParser, DuplicateScenarioNames) {
  Json doc{{"scenarios", Json::array({baseScenario(), baseScenario()})}};
  Diagnostics d = parseText(doc.dump());
  ASSERT_EQ(d.items().size(), 1u) << d.str();
  EXPECT_EQ(d.items()[0].path, "scenarios[1].name");
}

TEST(SuiteParser, AssetsResolveInsideTheSuitesFolder) {
  Json s = baseScenario();
  s["geometry"] = Json::parse(R"([{"gltf": "assets/triangle.gltf"}])");
  Suite suite;
  Diagnostics d = parseText(suiteWith(s).dump(), &suite);
  ASSERT_TRUE(d.empty()) << d.str();
  EXPECT_EQ(suite.scenarios[0].geometry[0].gltfResolved, fs::weakly_canonical(kSuitesDir / "assets/triangle.gltf"));
  EXPECT_EQ(suite.root, fs::weakly_canonical(kSuitesDir));
}

// Writing a resolved scenario back and reading it again gives the same scenario.
void expectRoundTrip(const fs::path& file) {
  Diagnostics d;
  Suite suite = parseSuiteFile(file, d);
  ASSERT_TRUE(d.empty()) << d.str();
  Json doc{{"scenarios", Json::array()}};
  for (const Scenario& s : suite.scenarios) doc["scenarios"].push_back(toJson(s));
  Diagnostics d2;
  Suite again = parseSuiteText(doc.dump(2), suite.file, file.parent_path(), d2);
  ASSERT_TRUE(d2.empty()) << d2.str() << doc.dump(2);
  ASSERT_EQ(again.scenarios.size(), suite.scenarios.size());
  // A suite-wide cost gate comes back as the scenario's own gate: the same gate, read from another place.
  for (size_t i = 0; i < suite.scenarios.size(); ++i)
    for (size_t g = 0; g < suite.scenarios[i].gates.size() && g < again.scenarios[i].gates.size(); ++g)
      if (suite.scenarios[i].gates[g].where.path.rfind("cost_gates[", 0) == 0) again.scenarios[i].gates[g].where = suite.scenarios[i].gates[g].where;
  for (size_t i = 0; i < suite.scenarios.size(); ++i) {
    EXPECT_TRUE(again.scenarios[i] == suite.scenarios[i]) << suite.scenarios[i].name << "\n" << doc["scenarios"][i].dump(2);
    EXPECT_EQ(toJson(again.scenarios[i]), toJson(suite.scenarios[i]));
  }
}

// docs/suite-format.md: a UTF-8 byte-order mark is skipped at the start of a file, and is a syntax
// error between tokens anywhere else; UTF-16 is not read.
TEST(SuiteParser, Utf8ByteOrderMarkOnlyAtTheStart) {
  const std::string suite = suiteWith(baseScenario()).dump();
  Diagnostics atStart = parseText("\xEF\xBB\xBF" + suite);
  EXPECT_TRUE(atStart.empty()) << atStart.str();
  Diagnostics inside = parseText("{\xEF\xBB\xBF" + suite.substr(1));
  ASSERT_EQ(inside.items().size(), 1u);
  EXPECT_THAT(inside.items()[0].str(), HasSubstr("case.json: line 1, column 2: not valid JSON"));
  Diagnostics utf16 = parseText(std::string("\xFF\xFE{\0}\0", 6));
  ASSERT_EQ(utf16.items().size(), 1u);
  EXPECT_THAT(utf16.items()[0].str(), HasSubstr("case.json: line 1, column 1: not valid JSON"));
}

TEST(SuiteParser, RoundTripRichFixture) { expectRoundTrip(kSuitesDir / "rich.json"); }
TEST(SuiteParser, RoundTripSmokeSuite) { expectRoundTrip(fs::path(SHADOWBENCH_SOURCE_DIR) / "suites/smoke.json"); }
TEST(SuiteParser, RoundTripNightlySuite) { expectRoundTrip(fs::path(SHADOWBENCH_SOURCE_DIR) / "suites/nightly.json"); }

}  // namespace
}  // namespace sb
