#include "embree_workload.h"

#include "shadowbench/harness/machine_workload.h"
#include "shadowbench/reference/occlusion_bench.h"
#include "shadowbench/scene/build_scene.h"

#include <chrono>
#include <memory>

namespace sb::cli {

namespace {

constexpr int kGrid = 256;         // rays per side
constexpr float kHalfExtent = 4.f;  // the grid covers x, z in [-4, 4]: half under the blocker

}  // namespace

std::function<double()> embreeWorkloadLoop() {
  const Scenario s = machineWorkloadScenario();
  auto scene = std::make_shared<Scene>(buildScene(s));
  const FrameGeometry frame = scene->at(0.0);
  const glm::vec3 toSun = -s.lights.at(0).at(0.0).direction;
  std::vector<reference::OcclusionRay> rays;
  rays.reserve(kGrid * kGrid);
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const float x = -kHalfExtent + 2.f * kHalfExtent * (static_cast<float>(i) + 0.5f) / kGrid;
      const float z = -kHalfExtent + 2.f * kHalfExtent * (static_cast<float>(j) + 0.5f) / kGrid;
      rays.push_back({{x, 1e-3f, z}, toSun, 1e30f});
    }
  auto bench = std::make_shared<reference::OcclusionBench>(*scene, frame, std::move(rays));
  return [scene, bench] {
    auto t0 = std::chrono::steady_clock::now();
    volatile size_t blocked = bench->traceOneByOne();
    (void)blocked;
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
}

}  // namespace sb::cli
