#include "passes/shadow_maps/shadow_map_pass.h"

#include "passes/accel/scene_buffers.h"
#include "passes/per_light_dispatch.h"
#include "passes/shadow_maps/shadow_map_views.h"
#include "shared/host_device.h"

namespace sb::passes {

namespace {

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

vk::GraphicsPipelineDesc depthOnly() {
  vk::GraphicsPipelineDesc d;
  d.vertex = "shadow_map_vert";
  d.fragment = "shadow_map_frag";
  d.depthFormat = kDepthFormat;
  return d;
}

}  // namespace

const SlotTable& ShadowMapPass::slots() {
  static const SlotTable t = {
      {"instances", shared::kBindInstances, SlotUse::Input, "transforms of the casters"},
      {"materials", shared::kBindMaterials, SlotUse::Input, "alpha test of the casters"},
      {"lights", shared::kBindLights, SlotUse::Input, "ShadowLight per light: reach and cone, as the rays have them"},
      {"depth", shared::kBindDepth, SlotUse::Input, "shading depth: the receivers' positions"},
      {"normal", shared::kBindNormal, SlotUse::Input, "normal and coverage: the slope bias"},
      {"shadow_map_lights", shared::kBindShadowMapLights, SlotUse::Output, "ShadowMapLight per light: views and filter"},
      {"shadow_map_views", shared::kBindShadowMapViews, SlotUse::Output, "ShadowMapView per view: the light's cameras"},
      {"shadow_atlas", shared::kBindShadowAtlas, SlotUse::Output, "each view's depth map"},
      {"shadowmap", shared::kBindShadowMap, SlotUse::Output, "shadow-mapped V per light"},
  };
  return t;
}

ShadowMapPass::ShadowMapPass(const vk::Device& device, const vk::FrameDescriptors& descriptors)
    : mDevice(device), mDescriptors(descriptors), mDepthPipeline(device, descriptors.layout(), depthOnly()),
      mLookup(device, descriptors.layout(), "shadow_map_comp") {}

void ShadowMapPass::prepare(FrameContext& frame) {
  const Scenario& s = frame.scenario;
  ShadowMapFrame views = shadowMapViews(s, frame.frame, frame.lights, frame.geometry.bounds());
  const uint32_t resolution = s.renderer.shadowMaps.resolution;
  const uint32_t viewCount = static_cast<uint32_t>(views.views.size());
  if (resolution != mResolution) {
    mDepth = vk::Image(mDevice, resolution, resolution, kDepthFormat,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  }
  if (resolution != mResolution || viewCount != mViews) {
    mAtlas = vk::Buffer(mDevice, static_cast<size_t>(resolution) * resolution * viewCount * sizeof(float),
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  }
  mResolution = resolution;
  mViews = viewCount;
  vk::ensureSize(mLightInfo, mDevice, views.lights.size() * sizeof(shared::ShadowMapLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 vk::Memory::Upload);
  mLightInfo.write(views.lights.data(), views.lights.size() * sizeof(shared::ShadowMapLight));
  vk::ensureSize(mViewInfo, mDevice, views.views.size() * sizeof(shared::ShadowMapView), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 vk::Memory::Upload);
  mViewInfo.write(views.views.data(), views.views.size() * sizeof(shared::ShadowMapView));
  vk::ensureSize(mResult, mDevice, static_cast<size_t>(s.width) * s.height * views.lights.size() * sizeof(float),
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  frame.descriptors.bindBuffer(shared::kBindShadowMapLights, mLightInfo);
  frame.descriptors.bindBuffer(shared::kBindShadowMapViews, mViewInfo);
  frame.descriptors.bindBuffer(shared::kBindShadowAtlas, mAtlas);
  frame.descriptors.bindBuffer(shared::kBindShadowMap, mResult);
}

const vk::Buffer* ShadowMapPass::output(std::string_view slot) const {
  if (slot == "shadow_map_lights") return &mLightInfo;
  if (slot == "shadow_map_views") return &mViewInfo;
  if (slot == "shadow_atlas") return &mAtlas;
  if (slot == "shadowmap") return &mResult;
  return nullptr;
}

void ShadowMapPass::record(VkCommandBuffer cmd, FrameContext& frame) {
  frame.timer.begin(cmd, Pass::ShadowMaps);
  // One depth image, drawn and copied into the atlas view by view: a map's memory is its share of the
  // atlas, not a second image per view.
  for (uint32_t view = 0; view < mViews; ++view) {
    vk::transition(cmd, mDepth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = mDepth.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};  // nothing drawn: the far plane, which shadows nothing
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {mResolution, mResolution}};
    ri.layerCount = 1;
    ri.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mDepthPipeline.handle());
    mDescriptors.bind(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
    VkViewport vp{0.0f, 0.0f, static_cast<float>(mResolution), static_cast<float>(mResolution), 0.0f, 1.0f};
    VkRect2D sc{{0, 0}, {mResolution, mResolution}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    frame.sceneBuffers.drawRaster(cmd, mDescriptors, view);  // the view is the camera the vertex stage reads
    vkCmdEndRendering(cmd);
    vk::transition(cmd, mDepth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy c{};
    c.bufferOffset = static_cast<VkDeviceSize>(view) * mResolution * mResolution * sizeof(float);
    c.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    c.imageExtent = {mResolution, mResolution, 1};
    vkCmdCopyImageToBuffer(cmd, mDepth.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, mAtlas.handle(), 1, &c);
  }
  // The atlas copies, and the G-buffer's copies of depth and normals, land before the lookup reads them.
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, mLookup.handle());
  mDescriptors.bind(cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
  dispatchPerLight(cmd, mDescriptors, frame);
  computeWritesVisibleToAll(cmd);
  frame.timer.end(cmd, Pass::ShadowMaps);
}

}  // namespace sb::passes
