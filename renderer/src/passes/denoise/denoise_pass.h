#pragma once
// Pass 4, the spatial shadow denoiser (shaders/denoise.comp says how): per light, a pass along x into
// a scratch plane and one along y into `denoised`, reading the shadow pass's visibility, hitT and
// rays, the shading normals and positions, and the lights. Runs when renderer.denoiser.enabled; timed
// as "denoise". Validated by tests/test_denoise.cpp.
#include "passes/frame_pass.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

namespace sb::passes {

class DenoisePass final : public FramePass {
 public:
  DenoisePass(const vk::Device& device, const vk::FrameDescriptors& descriptors);

  void prepare(FrameContext& frame) override;
  void record(VkCommandBuffer cmd, FrameContext& frame) override;
  const vk::Buffer* output(std::string_view slot) const override;

  static const SlotTable& slots();
  // Nothing traced, nothing to filter: the renderer then gives the (all-zero) visibility as denoised.
  static bool runs(const FrameContext& frame) { return frame.scenario.renderer.denoiser.enabled && frame.traced(); }
  static std::unique_ptr<FramePass> make(const PassDeps& deps) { return std::make_unique<DenoisePass>(deps.device, deps.descriptors); }

 private:
  void resize(uint32_t width, uint32_t height, uint32_t lights);
  const vk::Device& mDevice;
  const vk::FrameDescriptors& mDescriptors;
  vk::ComputePipeline mPipeline;
  uint32_t mWidth = 0, mHeight = 0, mLights = 0;
  vk::Buffer mScratch, mDenoised;
};

}  // namespace sb::passes
