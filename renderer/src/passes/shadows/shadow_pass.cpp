#include "passes/shadows/shadow_pass.h"

#include "shadowbench/scene/shadow_light.h"
#include "shared/host_device.h"

#include <string>

namespace sb::passes {

namespace {
// Raygen group index: phase 1 groups 0..3, phase 2 groups 4..7, each in kLight* order.
constexpr uint32_t kLightTypes = 4;
uint32_t raygenGroup(uint32_t phase, uint32_t lightType) { return (phase - 1) * kLightTypes + lightType; }
}  // namespace

const SlotTable& ShadowPass::slots() {
  static const SlotTable t = {
      {"tlas", shared::kBindTlas, SlotUse::Input, "the frame's TLAS"},
      {"lights", shared::kBindLights, SlotUse::Input, "ShadowLight per light"},
      {"depth", shared::kBindDepth, SlotUse::Input, "shading depth"},
      {"normal", shared::kBindNormal, SlotUse::Input, "normal and coverage"},
      {"motion", shared::kBindMotion, SlotUse::Input, "depth derivatives (reconstructed mode)"},
      {"position", shared::kBindPosition, SlotUse::Output, "world position of the ray origins (before offset)"},
      {"visibility", shared::kBindVisibility, SlotUse::Output, "V per light"},
      {"hitT", shared::kBindHitT, SlotUse::Output, "blocker distance per light"},
      {"rays", shared::kBindRays, SlotUse::Output, "rays per pixel per light"},
      {"phase1", shared::kBindPhase1, SlotUse::Output, "phase-1 (V, hitT), read by phase 2"},
      {"counters", shared::kBindCounters, SlotUse::Output, "rays traced and skipped by reason, per light"},
  };
  return t;
}

ShadowPass::ShadowPass(const vk::Device& device, const vk::FrameDescriptors& descriptors, ShadowTracing tracing)
    : mDevice(device), mDescriptors(descriptors), mTracing(tracing),
      mStage(tracing == ShadowTracing::RayQuery ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT : VK_PIPELINE_STAGE_2_RAY_TRACING_SHADER_BIT_KHR) {
  if (tracing == ShadowTracing::RayQuery) {
    if (!device.info().rayQuery) {
      throw RenderError("device '" + device.info().name + "' has no VK_KHR_ray_query (rayQuery): the ray-query shadow variant cannot run");
    }
    for (uint32_t phase = 1; phase <= 2; ++phase) {
      for (uint32_t light = 0; light < kLightTypes; ++light) {
        mQueries.push_back(std::make_unique<vk::ComputePipeline>(
            device, descriptors.layout(), "shadow_query_p" + std::to_string(phase) + "_l" + std::to_string(light) + "_comp"));
      }
    }
    return;
  }
  vk::RayTracingPipelineDesc d;
  for (uint32_t phase = 1; phase <= 2; ++phase) {
    for (uint32_t light = 0; light < kLightTypes; ++light) {
      // Minimal has phase 1 alone: groups 0..3, which raygenGroup gives for phase 1.
      if (tracing == ShadowTracing::Minimal && phase == 2) continue;
      d.raygen.push_back(tracing == ShadowTracing::Minimal ? "shadow_min_l" + std::to_string(light) + "_rgen"
                                                           : "shadow_p" + std::to_string(phase) + "_l" + std::to_string(light) + "_rgen");
    }
  }
  d.miss = {"shadow_rmiss"};
  // Hit group order = kHitGroupOpaque, kHitGroupAlphaTested, kHitGroupTranslucent.
  d.anyHit = {"opaque_rahit", "alpha_rahit", "translucent_rahit"};
  mPipeline = std::make_unique<vk::RayTracingPipeline>(device, descriptors.layout(), d);
  mSbt = std::make_unique<vk::ShaderBindingTable>(device, *mPipeline);
}

void ShadowPass::resize(uint32_t width, uint32_t height, uint32_t lights) {
  lights = std::max(lights, 1u);
  if (width == mWidth && height == mHeight && lights == mLights) return;
  mWidth = width;
  mHeight = height;
  mLights = lights;
  size_t n = static_cast<size_t>(width) * height;
  VkBufferUsageFlags u = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  mVisibility = vk::Buffer(mDevice, n * lights * sizeof(float), u);
  mHitT = vk::Buffer(mDevice, n * lights * sizeof(float), u);
  mRays = vk::Buffer(mDevice, n * lights * sizeof(float), u);
  mPhase1 = vk::Buffer(mDevice, n * lights * sizeof(glm::vec2), u);
  mPosition = vk::Buffer(mDevice, n * sizeof(glm::vec4), u);
  mCounters = vk::Buffer(mDevice, lights * shared::kCounterCount * sizeof(uint32_t), u);
}

void ShadowPass::prepare(FrameContext& frame) {
  // Before anything is recorded, so that a refused frame leaves no command buffer half written.
  if (frame.scenario.renderer.adaptive.enabled && mTracing == ShadowTracing::Minimal)
    throw RenderError("scenario '" + frame.scenario.name + "': the minimal shadow raygen (renderer_bench) traces phase 1 only, and renderer.adaptive.enabled is true");
  resize(frame.scenario.width, frame.scenario.height, static_cast<uint32_t>(frame.lights.size()));
  vk::FrameDescriptors& d = frame.descriptors;
  d.bindBuffer(shared::kBindPosition, mPosition);
  d.bindBuffer(shared::kBindVisibility, mVisibility);
  d.bindBuffer(shared::kBindHitT, mHitT);
  d.bindBuffer(shared::kBindRays, mRays);
  d.bindBuffer(shared::kBindPhase1, mPhase1);
  d.bindBuffer(shared::kBindCounters, mCounters);
}

const vk::Buffer* ShadowPass::output(std::string_view slot) const {
  if (slot == "position") return &mPosition;
  if (slot == "visibility") return &mVisibility;
  if (slot == "hitT") return &mHitT;
  if (slot == "rays") return &mRays;
  if (slot == "phase1") return &mPhase1;
  if (slot == "counters") return &mCounters;
  return nullptr;
}

void ShadowPass::trace(VkCommandBuffer cmd, uint32_t phase, uint32_t lightType, uint32_t light) {
  shared::PushConstants pc{0, light, 0, 0};
  vkCmdPushConstants(cmd, mDescriptors.layout(), vk::FrameDescriptors::kStages, 0, sizeof(pc), &pc);
  const uint32_t group = raygenGroup(phase, lightType);
  if (mTracing == ShadowTracing::RayQuery) {
    // One invocation per pixel in 8x8 workgroups (shadow_query.comp's local size); the overhang returns.
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mQueries[group]->handle());
    vkCmdDispatch(cmd, (mWidth + 7) / 8, (mHeight + 7) / 8, 1);
    return;
  }
  VkStridedDeviceAddressRegionKHR rg = mSbt->raygen(group);
  mDevice.rt().cmdTraceRays(cmd, &rg, &mSbt->miss(), &mSbt->hit(), &mSbt->callable(), mWidth, mHeight, 1);
}

void ShadowPass::record(VkCommandBuffer cmd, FrameContext& frame) {
  vk::PassTimer& timer = frame.timer;
  const std::vector<Light>& lights = frame.lights;
  const bool adaptive = frame.scenario.renderer.adaptive.enabled;
  const VkPipelineBindPoint point = mTracing == ShadowTracing::RayQuery ? VK_PIPELINE_BIND_POINT_COMPUTE : VK_PIPELINE_BIND_POINT_RAY_TRACING_KHR;
  timer.begin(cmd, Pass::Shadows);
  vkCmdFillBuffer(cmd, mCounters.handle(), 0, VK_WHOLE_SIZE, 0);
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    mStage, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  if (mTracing != ShadowTracing::RayQuery) vkCmdBindPipeline(cmd, point, mPipeline->handle());
  mDescriptors.bind(cmd, point);
  for (uint32_t i = 0; i < lights.size(); ++i) trace(cmd, 1, shadowLightType(lights[i].type), i);
  if (adaptive) {
    // Phase 2 reads the neighbours' phase-1 results: all of phase 1 must have landed.
    vk::memoryBarrier(cmd, mStage, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      mStage, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    for (uint32_t i = 0; i < lights.size(); ++i) trace(cmd, 2, shadowLightType(lights[i].type), i);
  }
  vk::memoryBarrier(cmd, mStage, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_MEMORY_READ_BIT);
  timer.end(cmd, Pass::Shadows);
}

}  // namespace sb::passes
