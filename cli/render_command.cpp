// `shadowbench render SUITE --scenario NAME --out DIR`: renders a scenario's warm-up frames, then its
// frames, writing one multi-channel EXR and one debug-composite PNG per frame and timings.json.
#include "commands.h"
#include "engine_factory.h"
#include "suite_input.h"

#include "shadowbench/image/channel_image.h"
#include "shadowbench/renderer/composite.h"
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"

#include <nlohmann/json.hpp>

#include <algorithm>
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

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::ordered_json deviceJson(const DeviceInfo& d) {
  return {{"name", d.name},           {"type", d.type},
          {"api_version", d.apiVersion}, {"driver_name", d.driverName},
          {"driver_version", d.driverVersion}, {"driver_info", d.driverInfo},
          {"mesa_version", d.mesaVersion}, {"ray_query", d.rayQuery}, {"uploads", d.uploads}};
}

int runRender(const RenderOptions& o) {
  const std::optional<Suite> read = readSuite(o.suite);
  if (!read) return kExitBadInput;
  const Suite& suite = *read;
  auto it = std::find_if(suite.scenarios.begin(), suite.scenarios.end(), [&](const Scenario& s) { return s.name == o.scenario; });
  if (it == suite.scenarios.end()) {
    std::cerr << "error: " << o.suite << ": no scenario named '" << o.scenario << "'; it has:";
    for (const Scenario& s : suite.scenarios) std::cerr << " " << s.name;
    std::cerr << "\n";
    return kExitBadInput;
  }
  const Scenario& scenario = *it;
  Scene scene;
  try {
    scene = buildScene(scenario);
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
  uint32_t frames = o.frames.value_or(scenario.frames);
  try {
    Renderer renderer(RendererOptions{o.device, false});
    std::cout << "device: " << renderer.device().name << " (" << renderer.device().driverName << " "
              << renderer.device().driverVersion << ")\n";
    // Warm-up: pipelines compile at the first dispatch and AS memory is fresh; neither is measured.
    // The first frame builds every BLAS into fresh memory: its cost is reported apart, as "first_build".
    FrameCounters first;
    for (uint32_t k = 0; k < scenario.warmupFrames; ++k) {
      FrameResult w = renderer.renderFrame(scenario, scene, 0);
      if (k == 0) first = w.counters;
    }
    std::map<std::string, std::vector<double>> samples;
    nlohmann::ordered_json counters;
    uint64_t rays = 0;
    std::vector<LightCounters> lightTotals(scenario.lights.size());
    FrameCounters last;
    uint64_t refits = 0, rebuilds = 0;
    for (uint32_t k = 0; k < frames; ++k) {
      FrameResult f = renderer.renderFrame(scenario, scene, k);
      if (k == 0 && scenario.warmupFrames == 0) first = f.counters;
      refits += f.counters.blasRefit;
      rebuilds += f.counters.blasBuilt;
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04u", k);
      writeExr(std::filesystem::path(o.out) / (std::string(name) + ".exr"), frameChannels(f));
      std::vector<Light> lights;
      for (const LightTrack& t : scenario.lights) lights.push_back(t.at(scenario.timeOfFrame(k)));
      writePngGrey(std::filesystem::path(o.out) / (std::string(name) + ".png"), f.width, f.height, debugComposite(f, lights));
      for (const auto& [pass, ms] : f.passMs) samples[pass].push_back(ms);
      rays += f.counters.raysTraced;
      for (size_t i = 0; i < f.counters.lights.size(); ++i) {
        lightTotals[i].raysTraced += f.counters.lights[i].raysTraced;
        lightTotals[i].skippedFacesAway += f.counters.lights[i].skippedFacesAway;
        lightTotals[i].skippedOutOfRange += f.counters.lights[i].skippedOutOfRange;
        lightTotals[i].skippedOutsideCone += f.counters.lights[i].skippedOutsideCone;
        lightTotals[i].samplesBelowHorizon += f.counters.lights[i].samplesBelowHorizon;
      }
      last = f.counters;
    }
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    for (const auto& [pass, v] : samples) passes[pass] = {{"median_ms", median(v)}, {"samples_ms", v}};
    nlohmann::ordered_json perLight = nlohmann::ordered_json::array();
    for (const LightCounters& c : lightTotals) {
      perLight.push_back({{"rays_traced", c.raysTraced},
                          {"skipped_faces_away", c.skippedFacesAway},
                          {"skipped_out_of_range", c.skippedOutOfRange},
                          {"skipped_outside_cone", c.skippedOutsideCone},
                          {"samples_below_horizon", c.samplesBelowHorizon}});
    }
    double pixels = static_cast<double>(scenario.width) * scenario.height * std::max(frames, 1u);
    counters = {{"frames", frames},
                {"rays_traced", rays},
                {"rays_per_pixel", rays / pixels},
                {"lights", perLight},
                {"first_build", {{"blas_ms", first.blasBuildMs}, {"tlas_ms", first.tlasBuildMs}, {"blas_built", first.blasBuilt}}},
                {"blas_refits", refits},
                {"blas_rebuilds", rebuilds},
                {"blas_bytes", last.blasBytes},
                {"tlas_bytes", last.tlasBytes},
                {"scratch_bytes", last.scratchBytes},
                {"triangles", last.triangles}};
    nlohmann::ordered_json timings = {{"scenario", scenario.name}, {"passes", passes}, {"counters", counters},
                                      {"device", deviceJson(renderer.device())}};
    std::ofstream(std::filesystem::path(o.out) / "timings.json") << timings.dump(2) << "\n";
    std::cout << "wrote " << frames << " frames to " << o.out << "\n";
  } catch (const RenderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitScenarioError;
  } catch (const std::exception& e) {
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
