#include "passes/denoise/denoise_pass.h"

#include "passes/per_light_dispatch.h"

namespace sb::passes {

const SlotTable& DenoisePass::slots() {
  static const SlotTable t = {
      {"lights", shared::kBindLights, SlotUse::Input, "ShadowLight per light: its size sets the penumbra"},
      {"normal", shared::kBindNormal, SlotUse::Input, "normal and coverage (edge stopping)"},
      {"position", shared::kBindPosition, SlotUse::Input, "world position (edge stopping, footprint)"},
      {"visibility", shared::kBindVisibility, SlotUse::Input, "V per light"},
      {"hitT", shared::kBindHitT, SlotUse::Input, "blocker distance per light (penumbra width)"},
      {"rays", shared::kBindRays, SlotUse::Input, "rays per pixel: pixels without rays are left alone"},
      {"denoise_scratch", shared::kBindDenoiseScratch, SlotUse::Output, "the pass along x, and each pixel's radius"},
      {"denoised", shared::kBindDenoised, SlotUse::Output, "denoised V per light"},
  };
  return t;
}

DenoisePass::DenoisePass(const vk::Device& device, const vk::FrameDescriptors& descriptors)
    : mDevice(device), mDescriptors(descriptors), mPipeline(device, descriptors.layout(), "denoise_comp") {}

void DenoisePass::resize(uint32_t width, uint32_t height, uint32_t lights) {
  lights = std::max(lights, 1u);
  if (width == mWidth && height == mHeight && lights == mLights) return;
  mWidth = width;
  mHeight = height;
  mLights = lights;
  const size_t bytes = static_cast<size_t>(width) * height * lights * sizeof(float);
  mScratch = vk::Buffer(mDevice, 2 * bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);  // (V along x, radius)
  mDenoised = vk::Buffer(mDevice, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

void DenoisePass::prepare(FrameContext& frame) {
  resize(frame.scenario.width, frame.scenario.height, static_cast<uint32_t>(frame.lights.size()));
  frame.descriptors.bindBuffer(shared::kBindDenoiseScratch, mScratch);
  frame.descriptors.bindBuffer(shared::kBindDenoised, mDenoised);
}

const vk::Buffer* DenoisePass::output(std::string_view slot) const {
  if (slot == "denoise_scratch") return &mScratch;
  if (slot == "denoised") return &mDenoised;
  return nullptr;
}

void DenoisePass::record(VkCommandBuffer cmd, FrameContext& frame) {
  vk::PassTimer& timer = frame.timer;
  timer.begin(cmd, Pass::Denoise);
  // The shadow pass's outputs are written before this reads them.
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.handle());
  mDescriptors.bind(cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
  for (uint32_t pass = 0; pass < 2; ++pass) {
    dispatchPerLight(cmd, mDescriptors, frame, pass);
    // The pass along y reads what the pass along x wrote, neighbours included.
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_MEMORY_READ_BIT);
  }
  timer.end(cmd, Pass::Denoise);
}

}  // namespace sb::passes
