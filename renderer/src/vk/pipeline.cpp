#include "vk/pipeline.h"

#include "vk/shaders.h"

#include <memory>

namespace sb::vk {

namespace {
// Shadow rays are traced from raygen only; no hit or miss shader traces again.
constexpr uint32_t kMaxRecursionDepth = 1;
}  // namespace

RayTracingPipeline::RayTracingPipeline(const Device& device, VkPipelineLayout layout, const RayTracingPipelineDesc& desc)
    : mDevice(device), mDesc(desc) {
  std::vector<std::unique_ptr<ShaderModule>> modules;
  std::vector<VkPipelineShaderStageCreateInfo> stages;
  std::vector<VkRayTracingShaderGroupCreateInfoKHR> groups;
  auto addStage = [&](const std::string& name, VkShaderStageFlagBits stage) {
    modules.push_back(std::make_unique<ShaderModule>(device, name));
    VkPipelineShaderStageCreateInfo s{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    s.stage = stage;
    s.module = modules.back()->handle();
    s.pName = "main";
    stages.push_back(s);
    return static_cast<uint32_t>(stages.size() - 1);
  };
  auto general = [&](uint32_t stage) {
    VkRayTracingShaderGroupCreateInfoKHR g{VK_STRUCTURE_TYPE_RAY_TRACING_SHADER_GROUP_CREATE_INFO_KHR};
    g.type = VK_RAY_TRACING_SHADER_GROUP_TYPE_GENERAL_KHR;
    g.generalShader = stage;
    g.closestHitShader = VK_SHADER_UNUSED_KHR;
    g.anyHitShader = VK_SHADER_UNUSED_KHR;
    g.intersectionShader = VK_SHADER_UNUSED_KHR;
    groups.push_back(g);
  };
  for (const std::string& n : desc.raygen) general(addStage(n, VK_SHADER_STAGE_RAYGEN_BIT_KHR));
  for (const std::string& n : desc.miss) general(addStage(n, VK_SHADER_STAGE_MISS_BIT_KHR));
  for (const std::string& n : desc.anyHit) {
    VkRayTracingShaderGroupCreateInfoKHR g{VK_STRUCTURE_TYPE_RAY_TRACING_SHADER_GROUP_CREATE_INFO_KHR};
    g.type = VK_RAY_TRACING_SHADER_GROUP_TYPE_TRIANGLES_HIT_GROUP_KHR;
    g.generalShader = VK_SHADER_UNUSED_KHR;
    g.closestHitShader = VK_SHADER_UNUSED_KHR;  // skipped by the ray flags anyway
    g.anyHitShader = addStage(n, VK_SHADER_STAGE_ANY_HIT_BIT_KHR);
    g.intersectionShader = VK_SHADER_UNUSED_KHR;
    groups.push_back(g);
  }
  VkRayTracingPipelineCreateInfoKHR ci{VK_STRUCTURE_TYPE_RAY_TRACING_PIPELINE_CREATE_INFO_KHR};
  ci.stageCount = static_cast<uint32_t>(stages.size());
  ci.pStages = stages.data();
  ci.groupCount = static_cast<uint32_t>(groups.size());
  ci.pGroups = groups.data();
  ci.maxPipelineRayRecursionDepth = kMaxRecursionDepth;
  ci.layout = layout;
  check(device.rt().createPipelines(device.handle(), VK_NULL_HANDLE, VK_NULL_HANDLE, 1, &ci, nullptr, &mPipeline),
        "vkCreateRayTracingPipelinesKHR (shadows)");
}

RayTracingPipeline::~RayTracingPipeline() {
  if (mPipeline) vkDestroyPipeline(mDevice.handle(), mPipeline, nullptr);
}

ComputePipeline::ComputePipeline(const Device& device, VkPipelineLayout layout, const std::string& shader)
    : mDevice(device) {
  ShaderModule module(device, shader);
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module.handle();
  ci.stage.pName = "main";
  ci.layout = layout;
  check(vkCreateComputePipelines(device.handle(), VK_NULL_HANDLE, 1, &ci, nullptr, &mPipeline), "vkCreateComputePipelines " + shader);
}

ComputePipeline::~ComputePipeline() {
  if (mPipeline) vkDestroyPipeline(mDevice.handle(), mPipeline, nullptr);
}

GraphicsPipeline::GraphicsPipeline(const Device& device, VkPipelineLayout layout, const GraphicsPipelineDesc& desc)
    : mDevice(device) {
  ShaderModule vs(device, desc.vertex);
  ShaderModule fs(device, desc.fragment);
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs.handle(), "main", nullptr};
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs.handle(), "main", nullptr};
  // Two vertex streams from the scene's shared buffers: positions (vec3) and UVs (vec2).
  VkVertexInputBindingDescription bindings[2] = {{0, sizeof(float) * 3, VK_VERTEX_INPUT_RATE_VERTEX},
                                                 {1, sizeof(float) * 2, VK_VERTEX_INPUT_RATE_VERTEX}};
  VkVertexInputAttributeDescription attributes[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 1, VK_FORMAT_R32G32_SFLOAT, 0}};
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = 2;
  vi.pVertexBindingDescriptions = bindings;
  vi.vertexAttributeDescriptionCount = 2;
  vi.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;  // double-sided materials; the normal is turned to the camera anyway
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS;
  std::vector<VkPipelineColorBlendAttachmentState> blend(desc.colorFormats.size());
  for (auto& b : blend) b.colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = static_cast<uint32_t>(blend.size());
  cb.pAttachments = blend.data();
  VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dynamic;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = static_cast<uint32_t>(desc.colorFormats.size());
  rendering.pColorAttachmentFormats = desc.colorFormats.data();
  rendering.depthAttachmentFormat = desc.depthFormat;
  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  ci.pNext = &rendering;
  ci.stageCount = 2;
  ci.pStages = stages;
  ci.pVertexInputState = &vi;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vp;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pDepthStencilState = &ds;
  ci.pColorBlendState = &cb;
  ci.pDynamicState = &dy;
  ci.layout = layout;
  check(vkCreateGraphicsPipelines(device.handle(), VK_NULL_HANDLE, 1, &ci, nullptr, &mPipeline), ("vkCreateGraphicsPipelines (" + desc.vertex + ")").c_str());
}

GraphicsPipeline::~GraphicsPipeline() {
  if (mPipeline) vkDestroyPipeline(mDevice.handle(), mPipeline, nullptr);
}

}  // namespace sb::vk
