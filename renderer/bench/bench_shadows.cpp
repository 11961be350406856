// Shadow-pass throughput in Mrays/s (GPU timestamps of the "shadows" pass), at two scene sizes (and
// Sponza) and two resolutions, with every hit going through the opaque or the alpha-tested anyhit. The alpha-tested
// variant overrides the material with alpha 1 and no texture, so both trace the same rays and blockers
// and differ only in the hit group (the UV fetch and alpha lookup).
//
// Next to it, Embree on the same rays: the renderer's frame gives each pixel's origin and normal, and
// the shared header's pixelSeed / randomSquare / sampleLight / offsetRayOrigin rebuild the very rays the
// raygen traced; the reference's Embree scene and filters (the alpha test of the alpha-tested variant)
// trace them on one thread, one ray at a time (rtcOccluded1) and in 16-wide packets of neighbouring
// pixels (rtcOccluded16), timed by the host's steady clock.
#include "shadowbench/reference/occlusion_bench.h"
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/shadow_light.h"
#include "shadowbench/scene/suite_parser.h"
#include "shared/ray_origin.h"
#include "shared/sampling.h"

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <initializer_list>
#include <map>
#include <string>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>

namespace sb {
namespace {

using Json = nlohmann::ordered_json;

Renderer& renderer(ShadowTracing tracing = ShadowTracing::Pipeline) {
  auto make = [](ShadowTracing t) {
    const char* d = std::getenv("SHADOWBENCH_DEVICE");
    return std::make_unique<Renderer>(RendererOptions{d ? d : "", false, t});
  };
  static std::unique_ptr<Renderer> pipeline = make(ShadowTracing::Pipeline);
  if (tracing == ShadowTracing::Pipeline) return *pipeline;
  static std::unique_ptr<Renderer> minimal = make(ShadowTracing::Minimal);
  return *minimal;
}

Scenario parseBench(const Json& scenario) {
  Json suite = {{"scenarios", Json::array({scenario})}};
  Diagnostics d;
  Suite parsed = parseSuiteText(suite.dump(), "bench.json", SHADOWBENCH_SOURCE_DIR "/suites", d);
  if (!d.empty()) throw std::runtime_error(d.items().front().str());
  return parsed.scenarios.at(0);
}

// cells > 0: the grazing ground with that many cells a side (2 cells^2 triangles) and 16 posts, where
// almost every ray escapes to the sky (0.5% blocked): traversal overhead. cells = 0: the nightly
// suite's Crytek Sponza (262k instanced triangles) from its camera, under a sun through the courtyard,
// where a large share of rays is blocked after a real traversal.
Scenario benchScenario(int cells, int size, bool alphaTested) {
  const bool sponza = cells == 0;
  Json geometry = sponza ? Json{{"gltf", "assets/Sponza-Capsaicin/Sponza.core.gltf"}}
                         : Json{{"procedural", "grazing_ground"}, {"params", {{"size", 40}, {"cells", cells}, {"posts", 16}, {"post_spacing", 2.0}}}};
  if (alphaTested) geometry["material"] = {{"kind", "alpha_tested"}, {"alpha_cutoff", 0.5}};
  Json camera = sponza ? Json{{"eye", {15.46, 4.39, 0.45}}, {"target", {0, 3.5, 0}}, {"fov_y_deg", 60}}
                       : Json{{"eye", {0, 6, 14}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}};
  Json sun = sponza ? Json{{"type", "directional"}, {"direction", {0.25, -1, 0.15}}, {"angular_diameter_deg", 1}}
                    : Json{{"type", "directional"}, {"direction", {0.5, -0.6, -0.6}}, {"angular_diameter_deg", 1}};
  Json s = {{"name", "bench"},
            {"description", "shadow-pass throughput"},
            {"resolution", {size, size}},
            {"frames", 1},
            {"camera", camera},
            {"lights", Json::array({sun})},
            {"geometry", Json::array({geometry})}};
  return parseBench(s);
}

// The shadow pass's GPU time of scenario `s`'s frame 0, per iteration, with its rays.
void timeShadowPass(benchmark::State& state, const Scenario& s) {
  Scene scene = buildScene(s);
  // Warm-up: first dispatch compiles pipelines; first AS build goes into fresh memory.
  for (int i = 0; i < 2; ++i) renderer().renderFrame(s, scene, 0);
  uint64_t rays = 0;
  double seconds = 0.0;
  uint64_t triangles = 0;
  double blocked = 0.0;
  for (auto _ : state) {
    FrameResult f = renderer().renderFrame(s, scene, 0);
    // The share of traced rays that found a blocker (one ray a pixel: 1 - V where a ray was traced),
    // to set beside Embree's on the same rays.
    double sum = 0.0, traced = 0.0;
    for (size_t p = 0; p < f.lights[0].rays.size(); ++p) {
      if (f.lights[0].rays[p] > 0.0f) sum += 1.0 - f.lights[0].visibility[p], traced += 1.0;
    }
    blocked = traced > 0 ? sum / traced : 0.0;
    double ms = f.passMs["shadows"];
    state.SetIterationTime(ms * 1e-3);
    rays += f.counters.raysTraced;
    seconds += ms * 1e-3;
    triangles = f.counters.triangles;
  }
  state.counters["Mrays/s"] = seconds > 0 ? static_cast<double>(rays) / seconds * 1e-6 : 0.0;
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["rays/frame"] = static_cast<double>(rays) / static_cast<double>(state.iterations());
  state.counters["blocked"] = blocked;
}

// Args: ground cells per side (2 cells^2 triangles), resolution, alpha-tested (0/1).
void BM_ShadowPass(benchmark::State& state) {
  timeShadowPass(state, benchScenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) != 0));
  state.SetLabel(state.range(2) ? "alpha-tested" : "opaque");
}

// The shadow-map pass (depth of every cascade and the PCSS lookup) on the same frames, at a map
// resolution, with the same frame's ray-traced shadow pass beside it as a counter. Lavapipe figures:
// a software raster against a software BVH, which say nothing about either technique's cost on a GPU;
// nothing gates their ratio. Args: ground cells (0: Sponza), image resolution, map resolution.
// Renders `s` once per iteration and times pass `timed` (its GPU time is the iteration's), with each
// pass of `beside` averaged into a counter "<pass> pass ms"; returns the timed pass's total ms.
double timeOnePass(benchmark::State& state, const Scenario& s, const std::string& timed, std::initializer_list<const char*> beside) {
  Scene scene = buildScene(s);
  for (int i = 0; i < 2; ++i) renderer().renderFrame(s, scene, 0);
  double total = 0.0;
  std::map<std::string, double> others;
  for (auto _ : state) {
    FrameResult f = renderer().renderFrame(s, scene, 0);
    state.SetIterationTime(f.passMs[timed] * 1e-3);
    total += f.passMs[timed];
    for (const char* pass : beside) others[pass] += f.passMs[pass];
  }
  for (const auto& [pass, ms] : others) state.counters[pass + " pass ms"] = ms / static_cast<double>(state.iterations());
  state.SetLabel("lavapipe: software raster and BVH, no GPU figure");
  return total;
}

void timeShadowMapPass(benchmark::State& state, Scenario s, uint32_t mapResolution) {
  s.renderer.shadowMaps.enabled = true;
  s.renderer.shadowMaps.resolution = mapResolution;
  const double maps = timeOnePass(state, s, "shadow_maps", {"shadows"});
  state.counters["Mpixels/s"] = maps > 0 ? static_cast<double>(s.width) * s.height * state.iterations() / (maps * 1e-3) * 1e-6 : 0.0;
}

void BM_ShadowMapPass(benchmark::State& state) {
  timeShadowMapPass(state, benchScenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), false),
                    static_cast<uint32_t>(state.range(2)));
}

// Each light type's layout on the 32-cell ground: 0 the sun's 3 cascades, 1 a spot's perspective map,
// 2 a point light's cube, 3 a rect light's perspective map. Args: light type, map resolution.
void BM_ShadowMapPassByLight(benchmark::State& state) {
  const Json lights[] = {
      Json{{"type", "directional"}, {"direction", {0.5, -0.6, -0.6}}, {"angular_diameter_deg", 1}},
      Json{{"type", "spot"}, {"position", {0, 6, 4}}, {"direction", {0, -1, -0.5}}, {"outer_cone_deg", 50}, {"radius", 0.2}, {"range", 30}},
      Json{{"type", "point"}, {"position", {0, 3, 2}}, {"radius", 0.2}, {"range", 30}},
      Json{{"type", "rect"}, {"position", {0, 6, 4}}, {"direction", {0, -1, -0.5}}, {"up", {0, 0, 1}}, {"size", {1, 0.5}}, {"cone_deg", 60},
           {"range", 30}},
  };
  Json scenario = {{"name", "bench"},
                   {"description", "shadow-map pass by light type"},
                   {"resolution", {256, 256}},
                   {"frames", 1},
                   {"camera", {{"eye", {0, 6, 14}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}},
                   {"lights", Json::array({lights[state.range(0)]})},
                   {"geometry", Json::array({Json{{"procedural", "grazing_ground"},
                                                  {"params", {{"size", 40}, {"cells", 32}, {"posts", 16}, {"post_spacing", 2.0}}}}})}};
  timeShadowMapPass(state, parseBench(scenario), static_cast<uint32_t>(state.range(1)));
  static const char* kNames[] = {"directional, 3 cascades", "spot, perspective", "point, cube", "rect, perspective"};
  state.SetLabel(std::string(kNames[state.range(0)]) + "; lavapipe: software raster and BVH, no GPU figure");
}

// The hybrid's blend (one read of each technique and one write per pixel) beside the two passes it
// blends, on the 32-cell ground with 1024-texel maps. Arg: the frame's resolution.
void BM_HybridPass(benchmark::State& state) {
  Scenario s = benchScenario(32, static_cast<int>(state.range(0)), false);
  s.renderer.shadowMaps.enabled = true;
  s.renderer.shadowMaps.rayTracedDistance = {10.0f};
  s.renderer.shadowMaps.blendWidth = {5.0f};
  timeOnePass(state, s, "hybrid", {"shadows", "shadow_maps"});
}

// The rays the renderer's phase 1 traced for light 0 of frame `f`, rebuilt on the CPU; with `culled`
// false, those of the minimal raygen, which skips no pixel the pass culls.
std::vector<reference::OcclusionRay> sameRays(const Scenario& s, const FrameResult& f, bool culled = true) {
  const shared::ShadowLight light = toShadowLight(s.lights[0].at(0.0));
  const RendererSettings& r = s.renderer;
  std::vector<reference::OcclusionRay> rays;
  for (uint32_t y = 0; y < f.height; ++y) {
    for (uint32_t x = 0; x < f.width; ++x) {
      const size_t p = static_cast<size_t>(y) * f.width + x;
      const glm::vec3 pos = f.position[p], n = f.normal[p];
      if (f.coverage[p] == 0.0f || (culled && shared::lightReaches(light, pos, n) == 0u)) continue;
      const uint32_t seed = shared::pixelSeed(glm::uvec2(x, y), std::max(r.tileSize, 1u), f.frame, r.seedFrameIndex ? 1u : 0u, s.seeds.base);
      const shared::ShadowRay sr = shared::sampleLight(light, pos, n, shared::randomSquare(seed, 0));
      if (sr.tMax < 0.0f) continue;
      rays.push_back({shared::offsetRayOrigin(pos, n, r.normalOffset), sr.direction, sr.tMax});
    }
  }
  return rays;
}

// The same frame through the minimal raygen (ShadowTracing::Minimal, shadow_common.glsl): the pass's
// rays through the same hit groups and payload, without culling, adaptivity or bookkeeping. Its rays
// are counted on the CPU with the shared code (every covered pixel's samples above the horizon); the
// pass's own count is beside it, so a difference in work shows (facing-away pixels near grazing
// whose sample still clears the horizon).
void BM_ShadowPassMinimal(benchmark::State& state) {
  Scenario s = benchScenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) != 0);
  Scene scene = buildScene(s);
  const FrameResult full = renderer().renderFrame(s, scene, 0);
  const size_t minimalRays = sameRays(s, full, /*culled*/ false).size();
  Renderer& minimal = renderer(ShadowTracing::Minimal);
  for (int i = 0; i < 2; ++i) minimal.renderFrame(s, scene, 0);
  double seconds = 0.0;
  for (auto _ : state) {
    const double ms = minimal.renderFrame(s, scene, 0).passMs["shadows"];
    state.SetIterationTime(ms * 1e-3);
    seconds += ms * 1e-3;
  }
  state.counters["Mrays/s"] = seconds > 0 ? static_cast<double>(minimalRays) * state.iterations() / seconds * 1e-6 : 0.0;
  state.counters["rays/frame"] = static_cast<double>(minimalRays);
  state.counters["pass rays/frame"] = static_cast<double>(full.counters.raysTraced);
  state.counters["triangles"] = static_cast<double>(full.counters.triangles);
  state.SetLabel(std::string(state.range(2) ? "alpha-tested" : "opaque") + ", minimal raygen");
}

// Scaling, one quantity at a time from one base (docs/performance.md, "Scaling"): a 256x256 view of
// the 32-cell grazing ground under one sun with one ray a pixel, then
// - resolution: 128 to 1024 a side;
// - triangles: ground cells 16 to 512 a side (512 to 524k triangles, plus 16 posts);
// - lights: 1 to 8 suns, each its own dispatch and rays;
// - translucent layers: 0 to 4 panes over the whole view (translucent_panes), every ray crossing each;
// - rays per pixel: 1 to 16.
Json scalingBase(int size, int cells) {
  return {{"name", "bench"},
          {"description", "shadow-pass scaling"},
          {"resolution", {size, size}},
          {"frames", 1},
          {"camera", {{"eye", {0, 6, 14}}, {"target", {0, 0, 0}}, {"fov_y_deg", 60}}},
          {"lights", Json::array({Json{{"type", "directional"}, {"direction", {0.5, -0.6, -0.6}}, {"angular_diameter_deg", 1}}})},
          {"geometry", Json::array({Json{{"procedural", "grazing_ground"},
                                         {"params", {{"size", 40}, {"cells", cells}, {"posts", 16}, {"post_spacing", 2.0}}}}})}};
}

void BM_ShadowPassByResolution(benchmark::State& state) {
  timeShadowPass(state, parseBench(scalingBase(static_cast<int>(state.range(0)), 32)));
}

void BM_ShadowPassByTriangles(benchmark::State& state) {
  timeShadowPass(state, parseBench(scalingBase(256, static_cast<int>(state.range(0)))));
}

void BM_ShadowPassByLights(benchmark::State& state) {
  Json s = scalingBase(256, 32);
  Json lights = Json::array();
  for (int i = 0; i < state.range(0); ++i)  // suns around the sky, each casting its own shadows
    lights.push_back({{"type", "directional"}, {"direction", {0.5 * std::cos(0.8 * i), -0.6, 0.5 * std::sin(0.8 * i)}}, {"angular_diameter_deg", 1}});
  s["lights"] = lights;
  timeShadowPass(state, parseBench(s));
}

void BM_ShadowPassByLayers(benchmark::State& state) {
  Json s = scalingBase(256, 32);
  s["camera"] = {{"eye", {0, 9, 6}}, {"target", {0, 0, 0}}, {"fov_y_deg", 40}};
  s["lights"] = Json::array({Json{{"type", "directional"}, {"direction", {0, -1, 0}}, {"angular_diameter_deg", 1}}});
  // Pane i covers x from x_start + 40 i to x_start + 40 layers = 25: with x_start = -15 - 40 (layers - 1)
  // every pane starts left of x = -15, so over the view (|x| < 5) each ray crosses all of them.
  const double layers = static_cast<double>(state.range(0));
  s["geometry"] = Json::array({Json{{"procedural", "translucent_panes"},
                                    {"params", {{"layers", state.range(0)}, {"x_start", -15 - 40 * std::max(0.0, layers - 1)}, {"step", 40},
                                                {"pane_half_depth", 40}, {"pane_low", 1}, {"pane_high", 3}, {"ground_size", 80}}}}});
  timeShadowPass(state, parseBench(s));
}

void BM_ShadowPassByRaysPerPixel(benchmark::State& state) {
  Json s = scalingBase(256, 32);
  s["renderer"] = {{"rays_per_pixel", state.range(0)}};
  timeShadowPass(state, parseBench(s));
}

struct EmbreeFixture {
  Scenario scenario;
  Scene scene;
  std::unique_ptr<reference::OcclusionBench> embree;
  uint64_t rendererRays = 0;
};

EmbreeFixture embreeFixture(const benchmark::State& state) {
  EmbreeFixture f;
  f.scenario = benchScenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) != 0);
  f.scene = buildScene(f.scenario);
  FrameResult frame = renderer().renderFrame(f.scenario, f.scene, 0);
  f.rendererRays = frame.counters.raysTraced;
  f.embree = std::make_unique<reference::OcclusionBench>(f.scene, f.scene.at(0.0), sameRays(f.scenario, frame));
  return f;
}

void report(benchmark::State& state, const EmbreeFixture& f, double seconds, const char* label, size_t blocked) {
  const double rays = static_cast<double>(f.embree->rays());
  state.counters["blocked"] = rays == 0 ? 0.0 : static_cast<double>(blocked) / rays;
  state.counters["Mrays/s"] = seconds > 0 ? rays * state.iterations() / seconds * 1e-6 : 0.0;
  state.counters["rays/frame"] = rays;
  // Equal up to pixels whose light test or horizon test rounds differently on the CPU.
  state.counters["renderer rays/frame"] = static_cast<double>(f.rendererRays);
  state.SetLabel(std::string(state.range(2) ? "alpha-tested" : "opaque") + ", " + label);
}

void BM_EmbreeOneRay(benchmark::State& state) {
  EmbreeFixture f = embreeFixture(state);
  double seconds = 0.0;
  size_t blocked = 0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    blocked = f.embree->traceOneByOne();
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(t);
    seconds += t;
  }
  report(state, f, seconds, "Embree rtcOccluded1, 1 thread", blocked);
}

void BM_EmbreePacket16(benchmark::State& state) {
  EmbreeFixture f = embreeFixture(state);
  double seconds = 0.0;
  for (auto _ : state) {
    f.embree->resetPackets();  // outside the timed part: occluded queries write tfar
    auto start = std::chrono::steady_clock::now();
    f.embree->tracePackets16();
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(t);
    seconds += t;
  }
  report(state, f, seconds, "Embree rtcOccluded16, 1 thread", f.embree->blockedInPackets());
}

// Acceleration structures, timed by the GPU timestamps of the "blas" and "tlas" passes. rebuild 1: a
// new scene every iteration (the same meshes, new objects), so the renderer uploads it and builds every
// BLAS anew, then the TLAS; rebuild 0: the same scene, so only the TLAS is built, as every frame does.
// Args: ground cells per side (0: Sponza), rebuild.
void BM_AccelBuild(benchmark::State& state) {
  const bool rebuild = state.range(1) != 0;
  Scenario s = benchScenario(static_cast<int>(state.range(0)), 64, false);
  Scene scene = buildScene(s);
  for (int i = 0; i < 2; ++i) renderer().renderFrame(s, scene, 0);
  double seconds = 0.0;
  FrameCounters counters;
  for (auto _ : state) {
    if (rebuild) {
      state.PauseTiming();
      scene = buildScene(s);
      state.ResumeTiming();
    }
    FrameResult f = renderer().renderFrame(s, scene, 0);
    const double ms = f.passMs["blas"] + f.passMs["tlas"];
    if (rebuild && f.counters.blasBuilt == 0) state.SkipWithError("a new scene built no BLAS");
    state.SetIterationTime(ms * 1e-3);
    seconds += ms * 1e-3;
    counters = f.counters;
  }
  state.counters["triangles"] = static_cast<double>(counters.triangles);
  state.counters["blas_built"] = static_cast<double>(counters.blasBuilt);
  state.counters["as_MB"] = static_cast<double>(counters.blasBytes + counters.tlasBytes) / 1e6;
  if (rebuild) state.counters["Mtriangles/s"] = seconds > 0 ? static_cast<double>(counters.triangles) * state.iterations() / seconds * 1e-6 : 0.0;
  state.SetLabel(rebuild ? "BLAS + TLAS" : "TLAS only");
}

// The same grid for the three: scene (ground cells per side: 2k and 131k triangles, plus 16 posts; 0:
// Sponza), resolution, opaque or alpha-tested.
void grid(benchmark::internal::Benchmark* b) {
  b->ArgNames({"cells", "res", "alpha"})->ArgsProduct({{32, 256, 0}, {128, 256}, {0, 1}})->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_ShadowPass)->Apply(grid)->Iterations(20);  // frames are short (1-10 ms on lavapipe): enough for a stable mean
BENCHMARK(BM_ShadowPassMinimal)->Apply(grid)->Iterations(20);
BENCHMARK(BM_EmbreeOneRay)->Apply(grid)->Iterations(10);
BENCHMARK(BM_EmbreePacket16)->Apply(grid)->Iterations(10);
BENCHMARK(BM_ShadowMapPass)->ArgNames({"cells", "res", "map"})->ArgsProduct({{32, 256, 0}, {256}, {512, 2048}})->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_HybridPass)->ArgName("res")->Arg(256)->Arg(1024)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_ShadowMapPassByLight)->ArgNames({"light", "map"})->ArgsProduct({{0, 1, 2, 3}, {512, 2048}})->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_ShadowPassByResolution)->ArgName("res")->RangeMultiplier(2)->Range(128, 1024)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_ShadowPassByTriangles)->ArgName("cells")->RangeMultiplier(2)->Range(16, 512)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_ShadowPassByLights)->ArgName("lights")->RangeMultiplier(2)->Range(1, 8)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_ShadowPassByLayers)->ArgName("layers")->DenseRange(0, 4)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_ShadowPassByRaysPerPixel)->ArgName("rpp")->RangeMultiplier(2)->Range(1, 16)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_AccelBuild)->ArgNames({"cells", "rebuild"})->ArgsProduct({{32, 256, 0}, {0, 1}})->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(8);
}  // namespace
}  // namespace sb

BENCHMARK_MAIN();
