// The reference's visibility pass against raw rtcOccluded16 on the same rays, in rays per second:
// ground_with_pillars (64, then 256 pillars in a grid: the argument) at 512 x 512 under a soft sun,
// 64 samples per pixel; and, argument 0, the nightly suite's Crytek Sponza (262k instanced
// triangles, alpha-tested plants) from the same sun, where traversal costs what it does in practice.
// The raw case traces the same packets, generated beforehand, with no sampling, filters or
// bookkeeping: the ratio of the two is the reference's overhead over Embree itself.
#include "embree_scene.h"
#include "filters.h"
#include "primary_rays.h"
#include "sample_set.h"
#include "shadow_pass.h"

#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/procedural.h"
#include "shadowbench/scene/shadow_light.h"
#include "shadowbench/scene/suite_parser.h"

#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace sb::reference {
namespace {

constexpr uint32_t kSize = 512;
constexpr uint32_t kSamples = 64;

struct Fixture {
  Scenario scenario;
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
  GBuffer g;
  shared::ShadowLight light;
  // The raw case's packets, per pixel row of tiles: every traced packet of the visibility pass.
  std::vector<RTCRay16> packets;
  std::vector<std::array<int, 16>> valid;
  std::vector<std::array<float, 16>> tfar;  // occluded queries overwrite tfar: restored before each run
  size_t rays = 0;

  explicit Fixture(int pillars) {
    if (pillars == 0) {
      scenario = loadSuite(SHADOWBENCH_SOURCE_DIR "/suites/nightly.json").scenarios.at(0);
      for (const Scenario& s : loadSuite(SHADOWBENCH_SOURCE_DIR "/suites/nightly.json").scenarios) {
        if (s.name == "sponza-sun") scenario = s;
      }
      scenario.width = scenario.height = kSize;
      scenario.lights[0].base.angularDiameterDeg = 2.0f;
    } else {
      pillarScenario(pillars);
    }
    scene = buildScene(scenario);
    embree = std::make_unique<EmbreeScene>(scene, scene.at(0.0));
    ProgressFn none;
    Progress progress(none, 1.0);
    g = tracePrimary(*embree, {scenario.camera.at(0.0), scenario.camera.nearZ, scenario.camera.farZ}, kSize, kSize, progress);
    light = toShadowLight(scenario.lights[0].at(0.0));
    makePackets();
  }

  void pillarScenario(int pillars) {
    GeometrySpec g0;
    g0.procedural = "ground_with_pillars";
    g0.params = defaultParams(*findGenerator("ground_with_pillars"));
    g0.params["pillars"] = pillars;
    g0.params["layout"] = 1;
    g0.params["spacing"] = 16.0 / std::ceil(std::sqrt(pillars));  // the same 16 m square, denser
    g0.params["pillar_width"] = 0.25 * g0.params["spacing"];
    scenario.width = scenario.height = kSize;
    scenario.geometry = {g0};
    Light sun;
    sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
    sun.angularDiameterDeg = 2.0f;
    scenario.lights = {LightTrack{sun, {}}};
    scenario.camera.keys.push_back({0.0, CameraPose{{0, 12, 16}, {0, 0, 0}, {0, 1, 0}, 60.0f}});
  }

  void makePackets() {
    for (size_t i = 0; i < g.coverage.size(); ++i) {
      if (g.coverage[i] == 0.0f || shared::lightReaches(light, g.position[i], g.normal[i]) == 0u) continue;
      const glm::vec3 o = offsetOrigin(g.position[i], g.normal[i]);
      const glm::uvec2 rotation = sampleRotation(static_cast<uint32_t>(i), 0, kSamples).rotation;
      for (uint32_t first = 0; first < kSamples; first += 16) {
        RTCRay16& r = packets.emplace_back();
        std::array<int, 16>& v = valid.emplace_back();
        std::array<float, 16>& t = tfar.emplace_back();
        for (uint32_t lane = 0; lane < 16; ++lane) {
          const shared::ShadowRay s = shared::sampleLight(light, o, g.normal[i], stratifiedSample(first + lane, rotation));
          v[lane] = s.tMax < 0.0f ? 0 : -1;
          rays += s.tMax < 0.0f ? 0 : 1;
          r.org_x[lane] = o.x, r.org_y[lane] = o.y, r.org_z[lane] = o.z;
          r.dir_x[lane] = s.direction.x, r.dir_y[lane] = s.direction.y, r.dir_z[lane] = s.direction.z;
          r.tnear[lane] = 0.0f, r.tfar[lane] = s.tMax, r.time[lane] = 0.0f;
          t[lane] = s.tMax;
          r.mask[lane] = 0xFFFFFFFFu, r.id[lane] = lane, r.flags[lane] = 0;
        }
      }
    }
  }
};

Fixture& fixture(int pillars) {
  static std::map<int, std::unique_ptr<Fixture>> fixtures;
  auto& f = fixtures[pillars];
  if (!f) f = std::make_unique<Fixture>(pillars);
  return *f;
}

void referenceVisibility(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  ProgressFn none;
  Progress progress(none, 1.0);
  LightBuffers out;
  for (auto _ : state) {
    traceVisibility(*f.embree, f.g, f.light, {kSamples, 0, 0}, progress, out);
    benchmark::DoNotOptimize(out.visibility.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * f.rays));
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(f.rays) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

void rawOccluded16(benchmark::State& state) {
  Fixture& f = fixture(static_cast<int>(state.range(0)));
  std::vector<RTCRay16>& work = f.packets;
  for (auto _ : state) {
    state.PauseTiming();
    for (size_t k = 0; k < work.size(); ++k) std::copy(f.tfar[k].begin(), f.tfar[k].end(), work[k].tfar);
    state.ResumeTiming();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, work.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
      setDenormalsToZero();
      // The filters (alpha-tested Sponza) read the reference's context: they run in both cases.
      ShadowRayState states[16];
      QueryContext context(Query::Shadow, states);
      for (size_t k = r.begin(); k < r.end(); ++k) rtcOccluded16(f.valid[k].data(), f.embree->handle(), &context.rtc, &work[k]);
    });
    benchmark::DoNotOptimize(work.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * f.rays));
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(f.rays) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(referenceVisibility)->Arg(64)->Arg(256)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(rawOccluded16)->Arg(64)->Arg(256)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace
}  // namespace sb::reference

BENCHMARK_MAIN();
