#pragma once
// Pass 4, the spatial shadow denoiser (shaders/denoise.comp says how): per light, a pass along x into
// a scratch plane and one along y into `denoised`, reading the shadow pass's visibility, hitT and
// rays, the shading normals and positions, and the lights. Runs when renderer.denoiser.enabled; timed
// as "denoise". Validated by tests/test_denoise.cpp.
#include "passes/pass.h"
#include "vk/buffers.h"
#include "vk/descriptors.h"
#include "vk/pipeline.h"
#include "vk/timer.h"

namespace sb::passes {

class DenoisePass {
 public:
  DenoisePass(const vk::Device& device, const vk::FrameDescriptors& descriptors);

  void resize(uint32_t width, uint32_t height, uint32_t lights);
  void bindOutputs(vk::FrameDescriptors& descriptors) const;
  void record(VkCommandBuffer cmd, vk::PassTimer& timer, uint32_t lights);

  const vk::Buffer& denoised() const { return mDenoised; }

  static const SlotTable& slots();

 private:
  const vk::Device& mDevice;
  const vk::FrameDescriptors& mDescriptors;
  vk::ComputePipeline mPipeline;
  uint32_t mWidth = 0, mHeight = 0, mLights = 0;
  vk::Buffer mScratch, mDenoised;
};

}  // namespace sb::passes
