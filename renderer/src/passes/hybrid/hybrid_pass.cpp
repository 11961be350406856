#include "passes/hybrid/hybrid_pass.h"

#include "passes/per_light_dispatch.h"

namespace sb::passes {

const SlotTable& HybridPass::slots() {
  static const SlotTable t = {
      {"depth", shared::kBindDepth, SlotUse::Input, "shading depth: each pixel's view depth"},
      {"normal", shared::kBindNormal, SlotUse::Input, "coverage: no surface, V 0"},
      {"visibility", shared::kBindVisibility, SlotUse::Input, "the rays' V per light"},
      {"shadowmap", shared::kBindShadowMap, SlotUse::Input, "the maps' V per light"},
      {"shadow_map_lights", shared::kBindShadowMapLights, SlotUse::Input, "each light's distance and band"},
      {"hybrid", shared::kBindHybrid, SlotUse::Output, "blended V per light"},
  };
  return t;
}

HybridPass::HybridPass(const vk::Device& device, const vk::FrameDescriptors& descriptors)
    : mDevice(device), mDescriptors(descriptors), mPipeline(device, descriptors.layout(), "hybrid_comp") {}

void HybridPass::prepare(FrameContext& frame) {
  const Scenario& s = frame.scenario;
  vk::ensureSize(mHybrid, mDevice, static_cast<size_t>(s.width) * s.height * std::max<size_t>(1, frame.lights.size()) * sizeof(float),
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  frame.descriptors.bindBuffer(shared::kBindHybrid, mHybrid);
}

const vk::Buffer* HybridPass::output(std::string_view slot) const { return slot == "hybrid" ? &mHybrid : nullptr; }

void HybridPass::record(VkCommandBuffer cmd, FrameContext& frame) {
  frame.timer.begin(cmd, Pass::Hybrid);
  // The rays' and the maps' visibility are written before this reads them.
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mPipeline.handle());
  mDescriptors.bind(cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
  dispatchPerLight(cmd, mDescriptors, frame);
  computeWritesVisibleToAll(cmd);
  frame.timer.end(cmd, Pass::Hybrid);
}

}  // namespace sb::passes
