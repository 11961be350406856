#include "shadowbench/harness/machine_workload.h"

#include "shadowbench/harness/statistics.h"
#include "shadowbench/scene/build_scene.h"
#include "shadowbench/scene/suite_parser.h"

#include <stdexcept>

namespace sb {

namespace {

// Frames: enough for the lower quartile to settle (docs/harness.md measured 3 to 5% run to run at
// 32 to 64 frames), few enough to cost well under a second on lavapipe.
constexpr uint32_t kWarmupFrames = 4;
constexpr uint32_t kTimedFrames = 64;
constexpr int kEmbreeRepetitions = 7;

constexpr const char* kSuite = R"({"name": "machine-workload", "scenarios": [{
  "name": "machine-workload", "description": "the fixed workload every run measures",
  "resolution": [320, 180], "frames": 1, "warmup_frames": 0,
  "camera": {"eye": [0, 6, 6], "target": [0, 0, 0], "fov_y_deg": 50},
  "lights": [{"type": "directional", "direction": [0.3, -1, 0.2], "angular_diameter_deg": 3}],
  "geometry": [{"procedural": "straight_edge_blocker"}],
  "renderer": {"rays_per_pixel": 1}}]})";

}  // namespace

Scenario machineWorkloadScenario() {
  Diagnostics d;
  Suite s = parseSuiteText(kSuite, "machine-workload", ".", d);
  if (!d.empty() || s.scenarios.size() != 1) throw std::logic_error("the machine workload's scenario does not parse: " + d.str());
  return s.scenarios[0];
}

std::map<std::string, double> measureMachineWorkload(RendererEngine& renderer, const std::function<double()>& embreeLoopMs) {
  std::map<std::string, double> out;
  const Scenario s = machineWorkloadScenario();
  Scene scene = buildScene(s);
  renderer.begin(s, scene);
  std::vector<double> frames;
  for (uint32_t k = 0; k < kWarmupFrames + kTimedFrames; ++k) {
    const std::map<std::string, double> passMs = renderer.renderForTiming(0);
    if (k < kWarmupFrames) continue;
    double ms = 0.0;
    for (const auto& [pass, t] : passMs) ms += t;
    frames.push_back(ms);
  }
  out[kWorkloadRenderer] = lowerQuartile(frames);
  if (embreeLoopMs) {
    std::vector<double> loops;
    embreeLoopMs();  // first touch: the BVH and caches
    for (int k = 0; k < kEmbreeRepetitions; ++k) loops.push_back(embreeLoopMs());
    out[kWorkloadReference] = lowerQuartile(loops);
  }
  return out;
}

}  // namespace sb
