#pragma once
// The compute passes' common shape: one dispatch per light over the frame in 8x8 workgroups, the light
// in PushConstants::light (and a pass index in PushConstants::camera, the denoiser's direction), then
// their writes made visible to the passes after them and to the readback.
#include "passes/frame_pass.h"
#include "shared/host_device.h"

namespace sb::passes {

// The compute pipeline and the descriptor set must be bound; the shaders' workgroups are 8x8.
inline void dispatchPerLight(VkCommandBuffer cmd, const vk::FrameDescriptors& descriptors, const FrameContext& frame, uint32_t pass = 0) {
  const uint32_t width = frame.scenario.width, height = frame.scenario.height;
  for (uint32_t light = 0; light < frame.lights.size(); ++light) {
    shared::PushConstants pc{0, light, pass, 0};
    vkCmdPushConstants(cmd, descriptors.layout(), vk::FrameDescriptors::kStages, 0, sizeof(pc), &pc);
    vkCmdDispatch(cmd, (width + 7) / 8, (height + 7) / 8, 1);
  }
}

inline void computeWritesVisibleToAll(VkCommandBuffer cmd) {
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                    VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
}

}  // namespace sb::passes
