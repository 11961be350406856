// FLIP's error map at 640x360 and 1920x1080 on one thread and on every core (the harness's
// metrics use it per frame and region). The pair is a smooth gradient with soft-edged discs and its
// copy with noise and the discs moved: every stage of FLIP has work (edges, points, colour).
#include "shadowbench/harness/flip.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>
#include <thread>

namespace {

sb::RgbImage image(uint32_t w, uint32_t h, float shift, float noise, uint32_t seed) {
  sb::RgbImage img{w, h, std::vector<float>(static_cast<size_t>(w) * h * 3)};
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, noise);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const float u = static_cast<float>(x) / static_cast<float>(w), v = static_cast<float>(y) / static_cast<float>(h);
      float disc = 0.0f;
      for (int d = 0; d < 12; ++d) {
        const float cx = 0.08f * static_cast<float>(d) + 0.05f + shift, cy = 0.5f + 0.3f * std::sin(static_cast<float>(d));
        disc = std::max(disc, std::clamp(1.0f - 30.0f * std::hypot(u - cx, v - cy), 0.0f, 1.0f));
      }
      float* p = &img.rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = std::clamp(0.2f + 0.6f * u + 0.3f * disc + (noise > 0 ? n(rng) : 0.0f), 0.0f, 1.0f);
      p[1] = std::clamp(0.3f + 0.4f * v - 0.2f * disc, 0.0f, 1.0f);
      p[2] = std::clamp(0.5f - 0.3f * u * v + 0.4f * disc, 0.0f, 1.0f);
    }
  return img;
}

void pixelRate(benchmark::State& state, uint32_t w, uint32_t h) {
  state.counters["Mpixels/s"] = benchmark::Counter(static_cast<double>(w) * h * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

void BM_FlipErrorMap(benchmark::State& state) {
  const auto w = static_cast<uint32_t>(state.range(0)), h = static_cast<uint32_t>(state.range(1));
  const int threads = state.range(2) ? static_cast<int>(std::thread::hardware_concurrency()) : 1;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  const sb::RgbImage reference = image(w, h, 0.0f, 0.0f, 1), test = image(w, h, 0.004f, 0.03f, 2);
  // What one evaluation needs beyond its inputs: the planes flipErrorMap keeps, and the map.
  const std::vector<float> first = sb::flipErrorMap(reference, test);
  state.counters["evaluation_MB"] = static_cast<double>(sb::flipRetainedBytes() + first.size() * sizeof(float)) / 1e6;
  for (auto _ : state) benchmark::DoNotOptimize(sb::flipErrorMap(reference, test));
  state.counters["threads"] = threads;
  // The process's peak resident memory so far: run one case alone (--benchmark_filter) to read what
  // that size needs, the two input images and FLIP's planes included.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  pixelRate(state, w, h);
}
// What the harness evaluates: visibility as grey (greyFromLinear), a penumbra ramp against a noisy
// one-ray-per-pixel estimate of it.
void BM_FlipErrorMapGrey(benchmark::State& state) {
  const auto w = static_cast<uint32_t>(state.range(0)), h = static_cast<uint32_t>(state.range(1));
  std::vector<float> truth(static_cast<size_t>(w) * h), estimate(truth.size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (size_t i = 0; i < truth.size(); ++i) {
    truth[i] = std::clamp(static_cast<float>(i % w) / static_cast<float>(w) * 3.0f - 1.0f, 0.0f, 1.0f);
    estimate[i] = u(rng) < truth[i] ? 1.0f : 0.0f;
  }
  const sb::RgbImage reference = sb::greyFromLinear(truth, w, h), test = sb::greyFromLinear(estimate, w, h);
  for (auto _ : state) benchmark::DoNotOptimize(sb::flipErrorMap(reference, test));
  pixelRate(state, w, h);
}
BENCHMARK(BM_FlipErrorMapGrey)->Args({320, 180})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_FlipErrorMap)->Args({640, 360, 0})->Args({640, 360, 1})->Args({1920, 1080, 0})->Args({1920, 1080, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
