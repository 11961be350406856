// `shadowbench render SUITE --scenario NAME --out DIR`: renders a scenario's warm-up frames, then its
// frames, on the harness's frame loop, writing one multi-channel EXR and one debug-composite PNG per
// frame and timings.json.
#include "commands.h"
#include "debug_composite.h"
#include "engine_factory.h"
#include "suite_input.h"

#include "shadowbench/harness/frame_loop.h"
#include "shadowbench/harness/statistics.h"
#include "shadowbench/image/channel_image.h"
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"
#include "shadowbench/vocabulary/files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace sb::cli {

namespace {

struct RenderOptions {
  std::string suite;
  std::string scenario;
  std::string out;
  std::string device;
  std::optional<uint32_t> frames;
};

nlohmann::ordered_json deviceJson(const DeviceInfo& d) {
  return {{"name", d.name},           {"type", d.type},
          {"api_version", d.apiVersion}, {"driver_name", d.driverName},
          {"driver_version", d.driverVersion}, {"driver_info", d.driverInfo},
          {"mesa_version", d.mesaVersion}, {"ray_query", d.rayQuery}, {"uploads", d.uploads}};
}

// The scenario named on the command line, or null after saying which the suite has.
const Scenario* findScenario(const Suite& suite, const RenderOptions& o) {
  auto it = std::find_if(suite.scenarios.begin(), suite.scenarios.end(), [&](const Scenario& s) { return s.name == o.scenario; });
  if (it != suite.scenarios.end()) return &*it;
  std::cerr << "error: " << o.suite << ": no scenario named '" << o.scenario << "'; it has:";
  for (const Scenario& s : suite.scenarios) std::cerr << " " << s.name;
  std::cerr << "\n";
  return nullptr;
}

// What timings.json sums over the frames, from the counters the engine gives (VulkanEngine).
struct RenderTally {
  std::map<std::string, std::vector<double>> passSamples;
  double rays = 0, refits = 0, rebuilds = 0;
  struct PerLight {
    double raysTraced = 0, facesAway = 0, outOfRange = 0, outsideCone = 0, belowHorizon = 0;
  };
  std::vector<PerLight> lights;
  CastingRays casting;
  std::map<std::string, double> first, last;  // first: the frame that built every BLAS into fresh memory
  std::map<std::string, double> firstPassMs;

  static double get(const std::map<std::string, double>& m, const std::string& key) {
    auto it = m.find(key);
    return it == m.end() ? 0.0 : it->second;
  }

  void add(const RenderedFrame& f) {
    const auto& c = f.counters;
    refits += get(c, "blas_refit");
    rebuilds += get(c, "blas_built");
    rays += get(c, "rays_cast");
    for (const auto& [pass, ms] : f.passMs) passSamples[pass].push_back(ms);
    casting.add(f, lights.size());
    for (size_t i = 0; i < lights.size(); ++i) {
      const std::string light = ".light" + std::to_string(i);
      lights[i].raysTraced += get(c, "rays_cast" + light);
      lights[i].facesAway += get(c, skipCounterName("faces_away", i));
      lights[i].outOfRange += get(c, skipCounterName("out_of_range", i));
      lights[i].outsideCone += get(c, skipCounterName("outside_cone", i));
      lights[i].belowHorizon += get(c, "samples_below_horizon" + light);
    }
    last = c;
  }
};

// Counts are whole numbers; the engine's counters are doubles.
uint64_t count(double v) { return static_cast<uint64_t>(std::llround(v)); }

nlohmann::ordered_json timingsJson(const Scenario& scenario, uint32_t frames, const RenderTally& t, const DeviceInfo& device) {
  using T = RenderTally;
  nlohmann::ordered_json passes = nlohmann::ordered_json::object();
  for (const auto& [pass, v] : t.passSamples) passes[pass] = {{"median_ms", median(v)}, {"samples_ms", v}};
  nlohmann::ordered_json perLight = nlohmann::ordered_json::array();
  for (const T::PerLight& c : t.lights) {
    perLight.push_back({{"rays_traced", count(c.raysTraced)},
                        {"skipped_faces_away", count(c.facesAway)},
                        {"skipped_out_of_range", count(c.outOfRange)},
                        {"skipped_outside_cone", count(c.outsideCone)},
                        {"samples_below_horizon", count(c.belowHorizon)}});
  }
  // The metric's rays_per_pixel (docs/metrics.md): per lit, facing pixel, pooled over the frames.
  const std::optional<double> rpp = t.casting.perPixel();
  nlohmann::ordered_json counters = {
      {"frames", frames},
      {"rays_traced", count(t.rays)},
      {"rays_per_pixel", rpp ? nlohmann::ordered_json(*rpp) : nlohmann::ordered_json(nullptr)},
      {"lights", perLight},
      {"first_build", {{"blas_ms", T::get(t.firstPassMs, "blas")}, {"tlas_ms", T::get(t.firstPassMs, "tlas")}, {"blas_built", count(T::get(t.first, "blas_built"))}}},
      {"blas_refits", count(t.refits)},
      {"blas_rebuilds", count(t.rebuilds)},
      {"blas_bytes", count(T::get(t.last, "blas_bytes"))},
      {"tlas_bytes", count(T::get(t.last, "tlas_bytes"))},
      {"scratch_bytes", count(T::get(t.last, "scratch_bytes"))},
      {"triangles", count(T::get(t.last, "triangles"))}};
  return {{"scenario", scenario.name}, {"passes", passes}, {"counters", counters}, {"device", deviceJson(device)}};
}

// One frame's files: the EXR of every buffer and the debug composite.
void writeFrameFiles(const std::filesystem::path& out, const Scenario& scenario, uint32_t k, const RenderedFrame& f) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04u", k);
  writeExr(out / (std::string(name) + ".exr"), f.buffers);
  std::vector<Light> lights;
  for (const LightTrack& t : scenario.lights) lights.push_back(t.at(scenario.timeOfFrame(k)));
  writePngGrey(out / (std::string(name) + ".png"), f.buffers.width, f.buffers.height, debugComposite(f.buffers, lights));
}

// The harness's frame loop (harness/frame_loop.h), as run drives it: the same warm-up and the same
// CPU-side debug defects around the renderer.
void renderFrames(const RenderOptions& o, const Scenario& scenario, const Scene& scene, uint32_t frames) {
  VulkanEngine engine(EngineOptions{o.device, ""});
  const DeviceInfo& device = engine.deviceInfo();
  std::cout << "device: " << device.name << " (" << device.driverName << " " << device.driverVersion << ")\n";
  RenderTally tally;
  tally.lights.resize(scenario.lights.size());
  FrameLoop loop(engine, scenario, scene);
  // The first frame builds every BLAS into fresh memory: its cost is reported apart, as "first_build".
  if (std::optional<RenderedFrame> w = loop.warmUp()) {
    tally.first = w->counters;
    tally.firstPassMs = w->passMs;
  }
  for (uint32_t k = 0; k < frames; ++k) {
    RenderedFrame f = loop.render(k);
    if (k == 0 && scenario.warmupFrames == 0) {
      tally.first = f.counters;
      tally.firstPassMs = f.passMs;
    }
    tally.add(f);
    writeFrameFiles(o.out, scenario, k, f);
  }
  writeFileAtomically(std::filesystem::path(o.out) / "timings.json", timingsJson(scenario, frames, tally, device).dump(2) + "\n");
  std::cout << "wrote " << frames << " frames to " << o.out << "\n";
}

int runRender(const RenderOptions& o) {
  const std::optional<Suite> read = readSuite(o.suite);
  if (!read) return kExitBadInput;
  const Scenario* scenario = findScenario(*read, o);
  if (!scenario) return kExitBadInput;
  Scene scene;
  try {
    scene = buildScene(*scenario);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) {
    std::cerr << "error: cannot create " << o.out << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  try {
    renderFrames(o, *scenario, scene, o.frames.value_or(scenario->frames));
  } catch (const std::exception& e) {  // a RenderError, or a file that cannot be written
    std::cerr << "error: " << e.what() << "\n";
    return kExitScenarioError;
  }
  return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render a scenario's frames with the Vulkan ray tracer: EXR per frame and timings.json");
  sub->add_option("suite", o->suite, "Suite file (JSON)")->required();
  sub->add_option("--scenario", o->scenario, "Scenario name")->required();
  sub->add_option("--out", o->out, "Output folder")->required();
  sub->add_option("--device", o->device, "Vulkan device: a name substring or an index from `shadowbench devices`");
  sub->add_option("--frames", o->frames, "Frames to render (default: the scenario's)");
  return {sub, [o] { return runRender(*o); }};
}

}  // namespace sb::cli
