#pragma once
// Pass 3, ray-traced shadows. Computes, per light: visibility (mean of the shadow rays), hitT (distance to
// the blocker the anyhit accepted), rays per pixel, and skip/ray counters; plus the world position each
// pixel's rays start from. One raygen per light type; hit groups for opaque, alpha-tested and
// translucent geometry (anyhit only, selected by the instance's SBT offset); its own miss shader.
// Adaptive (settings.adaptive.enabled): phase 1 one ray per pixel, phase 2 up to two more where the 8
// neighbours disagree (shaders/shadow_common.glsl says the rule). Traced either through the ray-tracing
// pipeline (the main path) or, as an option, with ray queries from compute shaders (shadow_query.comp),
// which apply the anyhit shaders' rules inline. Does not: denoise, or trace shadow maps.
// Validated by tests/test_shadows.cpp (analytic edge, translucent layers, alpha test, adaptive, spot) and
// tests/test_ray_query.cpp (the ray-query variant gives the pipeline's results bit for bit).
#include "passes/frame_pass.h"
#include "shadowbench/renderer/renderer.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/sbt.h"
#include "vk/timer.h"

#include <memory>

namespace sb::passes {

class ShadowPass final : public FramePass {
 public:
  ShadowPass(const vk::Device& device, const vk::FrameDescriptors& descriptors, ShadowTracing tracing);

  void prepare(FrameContext& frame) override;
  // One raygen per light, of its type (frame.lights); phase 2 when renderer.adaptive.enabled.
  void record(VkCommandBuffer cmd, FrameContext& frame) override;
  const vk::Buffer* output(std::string_view slot) const override;

  static const SlotTable& slots();
  static bool runs(const FrameContext& frame) { return frame.traced(); }
  static std::unique_ptr<FramePass> make(const PassDeps& deps) {
    return std::make_unique<ShadowPass>(deps.device, deps.descriptors, deps.tracing);
  }

 private:
  void resize(uint32_t width, uint32_t height, uint32_t lights);
  void trace(VkCommandBuffer cmd, uint32_t phase, uint32_t lightType, uint32_t light);
  const vk::Device& mDevice;
  const vk::FrameDescriptors& mDescriptors;
  ShadowTracing mTracing;
  VkPipelineStageFlags2 mStage;  // where the shadow shaders run: ray tracing or compute
  std::unique_ptr<vk::RayTracingPipeline> mPipeline;  // ShadowTracing::Pipeline and Minimal
  std::unique_ptr<vk::ShaderBindingTable> mSbt;
  std::vector<std::unique_ptr<vk::ComputePipeline>> mQueries;  // ShadowTracing::RayQuery, by raygenGroup
  uint32_t mWidth = 0, mHeight = 0, mLights = 0;
  vk::Buffer mVisibility, mHitT, mRays, mPhase1, mPosition, mCounters;
};

}  // namespace sb::passes
