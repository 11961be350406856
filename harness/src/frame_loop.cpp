#include "shadowbench/harness/frame_loop.h"

#include <chrono>
#include <thread>

namespace sb {

FrameLoop::FrameLoop(RendererEngine& renderer, const Scenario& scenario, const Scene& scene)
    : mRenderer(renderer), mScenario(scenario) {
  mRenderer.begin(scenario, scene);
}

std::optional<RenderedFrame> FrameLoop::warmUp() {
  std::optional<RenderedFrame> first;
  for (uint32_t w = 0; w < mScenario.warmupFrames; ++w) {
    RenderedFrame f = render(0);
    if (w == 0) first = std::move(f);
  }
  return first;
}

RenderedFrame FrameLoop::render(uint32_t frame) {
  RenderedFrame f = mRenderer.render(frame);
  blendHistory(frame, f.buffers);
  delay(f.passMs);
  return f;
}

std::map<std::string, double> FrameLoop::renderForTiming(uint32_t frame) {
  std::map<std::string, double> passMs = mRenderer.renderForTiming(frame);
  delay(passMs);
  return passMs;
}

void FrameLoop::delay(std::map<std::string, double>& passMs) const {
  for (const auto& [pass, ms] : mScenario.renderer.debug.delayMs) {
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
    passMs[pass] += ms;
  }
}

void FrameLoop::blendHistory(uint32_t frame, ChannelImage& buffers) {
  const float w = mScenario.renderer.debug.historyWeight;
  if (w <= 0.0f) return;
  const size_t lights = mScenario.lights.size();
  bool valid = frame != 0 && mHistory.size() == lights;
  for (size_t i = 0; valid && i < lights; ++i) valid = mHistory[i].size() == buffers.pixelCount();
  mHistory.resize(lights);
  for (size_t i = 0; i < lights; ++i) {
    std::vector<float>& v = buffers.at(channelName(LightChannel::Visibility, i));
    if (valid)
      for (size_t p = 0; p < v.size(); ++p) v[p] = (1.0f - w) * v[p] + w * mHistory[i][p];
    mHistory[i] = v;
  }
}

void CastingRays::add(const RenderedFrame& frame, size_t lights) {
  for (size_t light = 0; light < lights; ++light)
    if (const std::vector<float>* rays = frame.buffers.find(channelName(LightChannel::Rays, light)))
      for (float v : *rays)
        if (v > 0.0f) {
          mRays += v;
          ++mPixels;
        }
}

std::optional<double> CastingRays::perPixel() const {
  if (mPixels == 0) return std::nullopt;
  return mRays / static_cast<double>(mPixels);
}

std::optional<double> raysPerCastingPixel(const std::vector<const RenderedFrame*>& frames, size_t lights) {
  CastingRays c;
  for (const RenderedFrame* f : frames) c.add(*f, lights);
  return c.perPixel();
}

}  // namespace sb
