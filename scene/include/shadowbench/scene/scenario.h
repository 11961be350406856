#pragma once
// A scenario as the suite file describes it, resolved: defaults applied, units converted, asset paths
// checked. Every part remembers where it came from (file and JSON path) so later errors can say so.
#include "shadowbench/scene/animations.h"
#include "shadowbench/scene/camera.h"
#include "shadowbench/scene/light.h"
#include "shadowbench/scene/procedural.h"
#include "shadowbench/scene/scene.h"
#include "shadowbench/vocabulary/names.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sb {

struct SourceRef {
  std::string file;  // the suite file as the user named it
  std::string path;  // JSON path of the object, e.g. scenarios[1].gates[0]
  bool operator==(const SourceRef&) const = default;
};

enum class DepthMode : uint8_t { Jittered, Unjittered, Reconstructed };
enum class ReferenceMode : uint8_t { Independent, Matched };
enum class JitterSequence : uint8_t { None, Halton23 };
// A renderer that dies or never returns, on purpose: what crash isolation (docs/reliability.md) is
// tested with; or one that misuses Vulkan, what the validation check of the tests is tested with.
enum class DebugFault : uint8_t { None, Crash, Hang, InvalidVulkanUse };
enum class Comparison : uint8_t { Less, LessEqual, Greater, GreaterEqual, Baseline };
// Region and BufferName are the vocabulary's (shadowbench/vocabulary/names.h). The accumulated
// buffer is the mean of the visibility buffer over the timed frames of a still scenario, the
// converged estimate: its error against the reference is the renderer's bias, its noise mostly gone.

struct MaterialOverride {
  std::optional<MaterialKind> kind;
  std::optional<float> alphaCutoff;
  std::optional<glm::vec4> baseColor;
  std::string texture;  // path as written, relative to the suite file; empty for none
  std::filesystem::path textureResolved;
  bool operator==(const MaterialOverride&) const = default;
};

struct GltfClipSpec {
  std::string clip;  // name, or index as a decimal string
  float speed = 1.0f;
  bool loop = true;
  bool operator==(const GltfClipSpec&) const = default;
};

struct AnimationSpec {
  std::vector<RigidKey> rigid;
  std::optional<VertexWave> vertexWave;
  std::optional<GltfClipSpec> gltf;
  bool operator==(const AnimationSpec&) const = default;
};

struct GeometrySpec {
  SourceRef where;
  std::string procedural;  // generator name; empty for a glTF item
  ProceduralParams params; // every parameter, defaults filled in
  std::string gltf;        // path as written, relative to the suite file
  std::filesystem::path gltfResolved;
  Transform transform;
  std::vector<Transform> instances;  // copies; empty means one copy at `transform`
  uint32_t lod = 0;
  std::optional<MaterialOverride> material;
  AnimationSpec animation;
  bool operator==(const GeometrySpec&) const = default;
};

struct AdaptiveSettings {
  bool enabled = false;
  // The talk's variant reads the centre pixel too; that biases V (docs/definitions.md, "Adaptive rays"),
  // so it is opt-in.
  bool includeCenter = false;
  float visibilityThreshold = 0.0f;  // neighbours disagree when max - min of V exceeds this
  float hitTThreshold = 0.5f;        // ... or when their hitT differ by more than this fraction
  bool operator==(const AdaptiveSettings&) const = default;
};

struct DenoiserSettings {
  bool enabled = false;
  uint32_t radius = 4;
  bool edgeStopping = true;
  float depthSigma = 0.02f;
  float normalSigma = 0.1f;
  bool operator==(const DenoiserSettings&) const = default;
};

// Shadow maps, rendered beside the ray-traced shadows into the `shadowmap` buffer (docs/shadow-maps.md).
struct ShadowMapSettings {
  bool enabled = false;
  uint32_t cascades = 3;        // directional lights: orthographic cascades, 1 to 4
  uint32_t resolution = 1024;   // texels along each side of each view (cascade, cube face)
  float splitLambda = 0.75f;    // cascade splits: 0 uniform, 1 logarithmic, between a blend (practical split scheme)
  float maxDistance = 0.0f;     // directional: the view depth the cascades cover; 0 fits it to the geometry
  bool stabilize = true;        // cascades: texel-snapped, rotation-invariant bounds (no shimmer)
  float depthBias = 1.0f;       // texels of the view
  float slopeBias = 1.0f;       // texels per unit of tan(angle between the normal and the light)
  // The hybrid: metres of view depth each light is ray traced to, then blended over blendWidth metres
  // into its shadow maps. One value for every light, or one per light (a local light's own fade
  // distance); empty: no hybrid, the rays' V is the frame's visibility everywhere.
  std::vector<float> rayTracedDistance;
  std::vector<float> blendWidth;  // one for every light or one per light; empty: 0, a step
  // The hybrid runs: shadow maps on and a distance given (a control may inherit one and turn the maps off).
  bool hybrid() const { return enabled && !rayTracedDistance.empty(); }
  // Light i's band: [distanceOf(i), distanceOf(i) + blendWidthOf(i)]; meaningful with hybrid() only.
  float distanceOf(size_t light) const { return pick(rayTracedDistance, light); }
  float blendWidthOf(size_t light) const { return pick(blendWidth, light); }
  bool operator==(const ShadowMapSettings&) const = default;

 private:
  static float pick(const std::vector<float>& v, size_t light) {
    return v.empty() ? 0.0f : v.size() == 1 ? v[0] : v.at(light);
  }
};

// Settings that reintroduce a defect on purpose, for known_bad controls and cost-gate tests.
struct DebugSettings {
  bool alphaTest = true;                      // false: alpha-tested hits always block
  float translucentLayerWeight = 1.0f / 3.0f; // the talk's 1/3; anything else miscounts layers
  bool adaptivePhase2Never = false;           // phase 2 never casts its extra rays
  float lightSizeScale = 1.0f;                // the renderer samples lights this many times their size
  float coneScale = 1.0f;                     // the renderer's spot and rect cones are this many times as wide
  float rangeScale = 1.0f;                    // the renderer's light ranges are this many times as long
  float historyWeight = 0.0f;                 // share of the previous frame's visibility blended in
  // Extra traces of each phase-1 ray, on average (the result unchanged): floor(retrace) for every
  // pixel and one more for a share frac(retrace) of them. Real GPU work for cost gates to catch,
  // unlike delayMs, a host sleep the GPU timestamps never see.
  float retrace = 0.0f;
  bool blasRefit = true;                      // false: a deformed mesh's BLAS is rebuilt every frame, not refitted
  std::map<std::string, double> delayMs;      // pass name -> extra milliseconds
  DebugFault fault = DebugFault::None;        // each frame: SIGSEGV, a fence wait that never returns, or a call the validation layer reports
  bool operator==(const DebugSettings&) const = default;
};

struct RendererSettings {
  DepthMode depthMode = DepthMode::Unjittered;
  uint32_t tileSize = 8;
  uint32_t raysPerPixel = 1;
  bool seedFrameIndex = false;  // add the frame index to the seed (off for jitter-flicker scenarios)
  float normalOffset = 0.01f;   // metres along the normal before tracing (0 brings back acne)
  AdaptiveSettings adaptive;
  DenoiserSettings denoiser;
  ShadowMapSettings shadowMaps;
  DebugSettings debug;
  bool operator==(const RendererSettings&) const = default;
};

struct ReferenceSettings {
  uint32_t samplesPerPixel = 256;
  ReferenceMode mode = ReferenceMode::Independent;
  std::vector<uint32_t> frames;  // frames that get a reference; empty means every frame
  uint32_t hitTSamples = 4;      // samples per pixel that also run an intersect query for hitT
  bool operator==(const ReferenceSettings&) const = default;
};

struct SeedSettings {
  uint32_t base = 0;
  std::vector<uint32_t> offsets{0};  // runs over several offsets estimate the baseline's noise
  bool operator==(const SeedSettings&) const = default;
};

struct GateSpec {
  SourceRef where;
  std::string name;    // unique in the scenario; defaults to metric[/pass]/buffer/region
  std::string metric;  // a name from metricCatalogue()
  std::string pass;    // for cost metrics: the pass, e.g. "shadows"
  BufferName buffer = BufferName::Visibility;
  // Image metrics: the gate judges metric(buffer) - metric(versus), same region and light: one
  // technique against another in this run (ray traced better than shadow mapped, by a margin).
  std::optional<BufferName> versus;
  // Image metrics: taken against this renderer buffer in place of the reference (the hybrid against
  // the rays before its band); regions are still the reference's.
  std::optional<BufferName> against;
  Region region = Region::All;
  int light = -1;  // -1: every light (the gate holds for each); else the light's index
  Comparison comparison = Comparison::LessEqual;
  double threshold = 0.0;  // Baseline: the smallest relative change that counts as a regression
  bool operator==(const GateSpec&) const = default;
};

// A curve the runner measures by rendering the scenario again with one setting swept over values
// (quality per ray: rays_per_pixel 1..4 with adaptive sampling off), plotting metric `x` against
// metric `y` (full metric keys, e.g. rays_per_pixel and rmse/visibility/penumbra/light0); the
// scenario's own run is a point of its own.
enum class CurveSweep : uint8_t { RaysPerPixel };
struct CurveSpec {
  SourceRef where;
  std::string name;
  CurveSweep vary = CurveSweep::RaysPerPixel;
  std::vector<double> values;
  std::string x;
  std::string y;
  bool operator==(const CurveSpec&) const = default;
};

struct Scenario;

struct ControlSpec {
  SourceRef where;
  std::string name;
  std::string description;
  nlohmann::ordered_json set;           // the patch, as written
  std::vector<std::string> expectFail;  // gate names expected to fail; empty means any gate
  std::shared_ptr<const Scenario> scenario;  // the scenario with the patch applied
  bool operator==(const ControlSpec& o) const {
    return where == o.where && name == o.name && description == o.description && set == o.set &&
           expectFail == o.expectFail;
  }
};

struct Scenario {
  SourceRef where;
  std::string name;
  std::string description;
  std::vector<std::string> tags;
  uint32_t width = 320;
  uint32_t height = 180;
  uint32_t frames = 8;
  uint32_t warmupFrames = 2;
  // Frames whose pass timings make the cost samples, at least `frames` (0: `frames`). Those past
  // `frames` repeat the scenario's frames and are timed only: a cost gate needs more samples than
  // the quality metrics, and these skip the reference, the metrics and the images.
  uint32_t timingFrames = 0;
  uint32_t timedFrames() const { return std::max(frames, timingFrames); }
  double frameRate = 30.0;  // frame k is at t = k / frameRate
  double timeLimitS = 300.0;
  CameraTrack camera;
  JitterSequence jitter = JitterSequence::None;
  uint32_t jitterLength = 8;
  std::vector<LightTrack> lights;
  std::vector<GeometrySpec> geometry;
  RendererSettings renderer;
  ReferenceSettings reference;
  SeedSettings seeds;
  std::vector<GateSpec> gates;
  std::vector<CurveSpec> curves;
  std::vector<ControlSpec> knownBad;

  double timeOfFrame(uint32_t k) const { return static_cast<double>(k) / frameRate; }
  glm::vec2 jitterOfFrame(uint32_t k) const;
  // Nothing moves: the camera, every light and every geometry item are the same at every frame.
  bool still() const;
  bool operator==(const Scenario&) const = default;
};

struct Suite {
  std::string file;                 // as the user named it
  std::filesystem::path root;       // asset paths may not leave this folder
  std::string name;
  std::string description;
  std::vector<Scenario> scenarios;
};

std::string_view toString(DepthMode v);
std::string_view toString(ReferenceMode v);
std::string_view toString(JitterSequence v);
std::string_view toString(DebugFault v);
std::string_view toString(Comparison v);
std::string_view toString(CurveSweep v);

}  // namespace sb
