// `shadowbench render SUITE --scenario NAME --out DIR`: renders a scenario's warm-up frames, then its
// frames, writing one multi-channel EXR and one debug-composite PNG per frame and timings.json.
#include "commands.h"
#include "engine_factory.h"
#include "suite_input.h"

#include "shadowbench/harness/statistics.h"
#include "shadowbench/image/channel_image.h"
#include "shadowbench/renderer/composite.h"
#include "shadowbench/renderer/renderer.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"
#include "shadowbench/vocabulary/files.h"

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

// What timings.json sums over the frames.
struct RenderTally {
  std::map<std::string, std::vector<double>> passSamples;
  uint64_t rays = 0, refits = 0, rebuilds = 0;
  std::vector<LightCounters> lights;
  FrameCounters first, last;  // first: the frame that built every BLAS into fresh memory

  void add(const FrameResult& f) {
    refits += f.counters.blasRefit;
    rebuilds += f.counters.blasBuilt;
    for (const auto& [pass, ms] : f.passMs) passSamples[pass].push_back(ms);
    rays += f.counters.raysTraced;
    lights.resize(std::max(lights.size(), f.counters.lights.size()));
    for (size_t i = 0; i < f.counters.lights.size(); ++i) {
      lights[i].raysTraced += f.counters.lights[i].raysTraced;
      lights[i].skippedFacesAway += f.counters.lights[i].skippedFacesAway;
      lights[i].skippedOutOfRange += f.counters.lights[i].skippedOutOfRange;
      lights[i].skippedOutsideCone += f.counters.lights[i].skippedOutsideCone;
      lights[i].samplesBelowHorizon += f.counters.lights[i].samplesBelowHorizon;
    }
    last = f.counters;
  }
};

nlohmann::ordered_json timingsJson(const Scenario& scenario, uint32_t frames, const RenderTally& t, const DeviceInfo& device) {
  nlohmann::ordered_json passes = nlohmann::ordered_json::object();
  for (const auto& [pass, v] : t.passSamples) passes[pass] = {{"median_ms", median(v)}, {"samples_ms", v}};
  nlohmann::ordered_json perLight = nlohmann::ordered_json::array();
  for (const LightCounters& c : t.lights) {
    perLight.push_back({{"rays_traced", c.raysTraced},
                        {"skipped_faces_away", c.skippedFacesAway},
                        {"skipped_out_of_range", c.skippedOutOfRange},
                        {"skipped_outside_cone", c.skippedOutsideCone},
                        {"samples_below_horizon", c.samplesBelowHorizon}});
  }
  double pixels = static_cast<double>(scenario.width) * scenario.height * std::max(frames, 1u);
  nlohmann::ordered_json counters = {
      {"frames", frames},
      {"rays_traced", t.rays},
      {"rays_per_pixel", t.rays / pixels},
      {"lights", perLight},
      {"first_build", {{"blas_ms", t.first.blasBuildMs}, {"tlas_ms", t.first.tlasBuildMs}, {"blas_built", t.first.blasBuilt}}},
      {"blas_refits", t.refits},
      {"blas_rebuilds", t.rebuilds},
      {"blas_bytes", t.last.blasBytes},
      {"tlas_bytes", t.last.tlasBytes},
      {"scratch_bytes", t.last.scratchBytes},
      {"triangles", t.last.triangles}};
  return {{"scenario", scenario.name}, {"passes", passes}, {"counters", counters}, {"device", deviceJson(device)}};
}

// One frame's files: the EXR of every buffer and the debug composite.
void writeFrameFiles(const std::filesystem::path& out, const Scenario& scenario, uint32_t k, const FrameResult& f) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04u", k);
  writeExr(out / (std::string(name) + ".exr"), frameChannels(f));
  std::vector<Light> lights;
  for (const LightTrack& t : scenario.lights) lights.push_back(t.at(scenario.timeOfFrame(k)));
  writePngGrey(out / (std::string(name) + ".png"), f.width, f.height, debugComposite(f, lights));
}

void renderFrames(const RenderOptions& o, const Scenario& scenario, const Scene& scene, uint32_t frames) {
  Renderer renderer(RendererOptions{o.device, false});
  std::cout << "device: " << renderer.device().name << " (" << renderer.device().driverName << " "
            << renderer.device().driverVersion << ")\n";
  RenderTally tally;
  tally.lights.resize(scenario.lights.size());
  // Warm-up: pipelines compile at the first dispatch and AS memory is fresh; neither is measured.
  // The first frame builds every BLAS into fresh memory: its cost is reported apart, as "first_build".
  for (uint32_t k = 0; k < scenario.warmupFrames; ++k) {
    FrameResult w = renderer.renderFrame(scenario, scene, 0);
    if (k == 0) tally.first = w.counters;
  }
  for (uint32_t k = 0; k < frames; ++k) {
    FrameResult f = renderer.renderFrame(scenario, scene, k);
    if (k == 0 && scenario.warmupFrames == 0) tally.first = f.counters;
    tally.add(f);
    writeFrameFiles(o.out, scenario, k, f);
  }
  writeFileAtomically(std::filesystem::path(o.out) / "timings.json", timingsJson(scenario, frames, tally, renderer.device()).dump(2) + "\n");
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
