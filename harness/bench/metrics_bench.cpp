// What the harness's metrics cost per scenario: measure() over a scenario's frames and references
// (every image metric per region and light, FLIP, the temporal metrics of a still view, the costs),
// at the nightly suite's 320x180 and at 1280x720, with 4 and 16 timed frames. The frames are
// synthetic: a soft shadow edge, a contact shadow and noise of one ray per pixel, against the smooth
// truth; measure() reads values, not where they came from, so the work is the nightly's.
#include "shadowbench/harness/allocator.h"
#include "shadowbench/harness/measure.h"
#include "shadowbench/scene/suite_parser.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <random>

namespace sb {
namespace {

Scenario benchScenario(uint32_t w, uint32_t h, uint32_t frames) {
  const std::string text = R"({"scenarios": [{"name": "metrics", "description": "metrics cost",
    "resolution": [)" + std::to_string(w) + ", " + std::to_string(h) + R"(], "frames": )" + std::to_string(frames) + R"(,
    "camera": {"eye": [0, 8, 4], "target": [0, 0, 0], "fov_y_deg": 60},
    "lights": [{"type": "directional", "direction": [0.3, -1, 0.2], "angular_diameter_deg": 2}],
    "geometry": [{"procedural": "straight_edge_blocker"}]}]})";
  Diagnostics d;
  Suite s = parseSuiteText(text, "metrics_bench.json", SHADOWBENCH_SOURCE_DIR "/suites", d);
  if (!d.empty()) throw std::runtime_error(d.items().front().str());
  return s.scenarios.at(0);
}

// The truth: lit left of a soft edge, a dark contact band along the bottom.
float truth(uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
  const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(w), v = (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
  const float edge = std::clamp((0.55f - u) / 0.08f + 0.5f, 0.0f, 1.0f);
  return v > 0.9f ? 0.1f * edge : edge;
}

ChannelImage buffers(uint32_t w, uint32_t h, bool reference, uint32_t seed) {
  ChannelImage img(w, h);
  // add() may move the channels it already holds: every channel first, then references to them.
  img.add(channelName(LightChannel::Visibility, 0));
  img.add(channelName(LightChannel::HitT, 0));
  img.add(std::string(kCoverageChannel), 1.0f);
  img.add(std::string(kDepthChannel));
  std::vector<float>& V = img.at(channelName(LightChannel::Visibility, 0));
  std::vector<float>& hitT = img.at(channelName(LightChannel::HitT, 0));
  std::vector<float>& depth = img.at(kDepthChannel);
  std::vector<glm::vec3> normal(img.pixelCount(), glm::vec3(0, 1, 0)), position(img.pixelCount());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      const float t = truth(x, y, w, h);
      V[p] = reference ? t : (u01(rng) < t ? 1.0f : 0.0f);  // one ray: lit with probability V
      hitT[p] = t < 1.0f ? 1.5f : 1e30f;
      depth[p] = 0.5f + 0.3f * static_cast<float>(y) / static_cast<float>(h);
      position[p] = glm::vec3(static_cast<float>(x) * 0.01f, 0.0f, static_cast<float>(y) * 0.01f);
    }
  addVectorChannels(img, VectorChannel::Normal, normal);
  addVectorChannels(img, VectorChannel::Position, position);
  if (reference) {
    img.add(channelName(LightChannel::StdError, 0), 0.01f);
  } else {
    img.add(channelName(LightChannel::Rays, 0), 1.0f);
  }
  return img;
}

// Args: width, height, timed frames.
void BM_Measure(benchmark::State& state) {
  const auto w = static_cast<uint32_t>(state.range(0)), h = static_cast<uint32_t>(state.range(1));
  const auto frames = static_cast<uint32_t>(state.range(2));
  const Scenario s = benchScenario(w, h, frames);
  Measurements m;
  for (uint32_t k = 0; k < frames; ++k) {
    RenderedFrame f;
    f.buffers = buffers(w, h, false, k + 1);
    f.passMs = {{"shadows", 1.0}, {"gbuffer", 0.5}};
    f.counters = {{"rays_cast", static_cast<double>(w) * h}};
    m.frames.push_back(std::move(f));
    m.references[k] = ReferenceFrame{buffers(w, h, true, 0), true};
  }
  size_t metrics = 0;
  for (auto _ : state) {
    MetricMap values = measure(s, m);
    metrics = values.size();
    benchmark::DoNotOptimize(values);
  }
  state.counters["metrics"] = static_cast<double>(metrics);
  state.counters["Mpixels/s"] =
      benchmark::Counter(static_cast<double>(w) * h * frames * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Measure)->Args({320, 180, 4})->Args({320, 180, 16})->Args({1280, 720, 4})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sb

// As the shadowbench binary runs it; SHADOWBENCH_DEFAULT_MALLOC=1 measures glibc's defaults instead.
int main(int argc, char** argv) {
  const char* plain = std::getenv("SHADOWBENCH_DEFAULT_MALLOC");
  if (!(plain && std::string(plain) == "1")) sb::keepFreedMemory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
