#include "passes/gbuffer/gbuffer_pass.h"

#include "shared/host_device.h"

namespace sb::passes {

namespace {
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
// 32-bit float everywhere: the depth derivatives and motion feed exact tests, not just a display.
constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
}  // namespace

const SlotTable& GBufferPass::slots() {
  static const SlotTable t = {
      {"instances", shared::kBindInstances, SlotUse::Input, "transforms, this frame and last"},
      {"materials", shared::kBindMaterials, SlotUse::Input, "alpha test in the fragment shader"},
      {"depth", shared::kBindDepth, SlotUse::Output, "depth-buffer value, 0..1"},
      {"normal", shared::kBindNormal, SlotUse::Output, "world geometric normal facing the camera, coverage"},
      {"motion", shared::kBindMotion, SlotUse::Output, "motion in pixels, ddx and ddy of depth"},
  };
  return t;
}

GBufferPass::GBufferPass(const vk::Device& device, const vk::FrameDescriptors& descriptors, Pass pass, uint32_t camera)
    : mDevice(device), mDescriptors(descriptors), mPass(pass), mCamera(camera) {
  vk::GraphicsPipelineDesc d;
  d.vertex = "gbuffer_vert";
  d.fragment = "gbuffer_frag";
  d.colorFormats = {kColorFormat, kColorFormat};
  d.depthFormat = kDepthFormat;
  mPipeline = std::make_unique<vk::GraphicsPipeline>(device, descriptors.layout(), d);
}

std::unique_ptr<FramePass> GBufferPass::makeJittered(const PassDeps& deps) {
  return std::make_unique<GBufferPass>(deps.device, deps.descriptors, Pass::Gbuffer, shared::kCameraJittered);
}

std::unique_ptr<FramePass> GBufferPass::makeUnjittered(const PassDeps& deps) {
  return std::make_unique<GBufferPass>(deps.device, deps.descriptors, Pass::GbufferUnjittered, shared::kCameraUnjittered);
}

void GBufferPass::prepare(FrameContext& frame) {
  resize(frame.scenario.width, frame.scenario.height);
  frame.descriptors.bindBuffer(shared::kBindDepth, mDepthOut);
  frame.descriptors.bindBuffer(shared::kBindNormal, mNormalOut);
  frame.descriptors.bindBuffer(shared::kBindMotion, mMotionOut);
}

const vk::Buffer* GBufferPass::output(std::string_view slot) const {
  if (slot == "depth") return &mDepthOut;
  if (slot == "normal") return &mNormalOut;
  if (slot == "motion") return &mMotionOut;
  return nullptr;
}

void GBufferPass::resize(uint32_t width, uint32_t height) {
  if (width == mWidth && height == mHeight) return;
  mWidth = width;
  mHeight = height;
  VkImageUsageFlags color = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  mDepth = vk::Image(mDevice, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                     VK_IMAGE_ASPECT_DEPTH_BIT);
  mNormal = vk::Image(mDevice, width, height, kColorFormat, color, VK_IMAGE_ASPECT_COLOR_BIT);
  mMotion = vk::Image(mDevice, width, height, kColorFormat, color, VK_IMAGE_ASPECT_COLOR_BIT);
  size_t pixels = static_cast<size_t>(width) * height;
  VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  mDepthOut = vk::Buffer(mDevice, pixels * sizeof(float), usage);
  mNormalOut = vk::Buffer(mDevice, pixels * sizeof(glm::vec4), usage);
  mMotionOut = vk::Buffer(mDevice, pixels * sizeof(glm::vec4), usage);
}

void GBufferPass::record(VkCommandBuffer cmd, FrameContext& frame) {
  vk::PassTimer& timer = frame.timer;
  timer.begin(cmd, mPass);
  vk::transition(cmd, mDepth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  vk::transition(cmd, mNormal, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  vk::transition(cmd, mMotion, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo colors[2]{};
  const vk::Image* images[2] = {&mNormal, &mMotion};
  for (int i = 0; i < 2; ++i) {
    colors[i].sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    colors[i].imageView = images[i]->view();
    colors[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colors[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colors[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colors[i].clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};  // coverage 0 where nothing is drawn
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = mDepth.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {1.0f, 0};  // far plane (depth 0..1, LESS)
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {mWidth, mHeight}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 2;
  ri.pColorAttachments = colors;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &ri);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mPipeline->handle());
  mDescriptors.bind(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
  // Positive height: Vulkan's clip y points down, and so does the framebuffer's y (row 0 at the top).
  VkViewport vp{0.0f, 0.0f, static_cast<float>(mWidth), static_cast<float>(mHeight), 0.0f, 1.0f};
  VkRect2D sc{{0, 0}, {mWidth, mHeight}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
  frame.sceneBuffers.drawRaster(cmd, mDescriptors, mCamera);
  vkCmdEndRendering(cmd);
  vk::transition(cmd, mDepth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  vk::transition(cmd, mNormal, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  vk::transition(cmd, mMotion, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  auto copy = [&](const vk::Image& img, const vk::Buffer& buf) {
    VkBufferImageCopy c{};
    c.imageSubresource = {img.aspect(), 0, 0, 1};
    c.imageExtent = {mWidth, mHeight, 1};  // tightly packed rows (bufferRowLength 0)
    vkCmdCopyImageToBuffer(cmd, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf.handle(), 1, &c);
  };
  copy(mDepth, mDepthOut);
  copy(mNormal, mNormalOut);
  copy(mMotion, mMotionOut);
  // The copies must land before the shadow raygen (or the host) reads the buffers.
  vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_RAY_TRACING_SHADER_BIT_KHR | VK_PIPELINE_STAGE_2_HOST_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
  timer.end(cmd, mPass);
}
}  // namespace sb::passes
