#pragma once
// Pipelines: the shadow ray-tracing pipeline (raygen groups, miss groups, triangle hit groups with an
// anyhit each), the ray-query variant's compute pipelines, and the G-buffer raster pipeline (dynamic
// rendering, no render pass objects), for the G-buffer and the shadow maps.
#include "vk/device.h"

#include <string>
#include <vector>

namespace sb::vk {

struct RayTracingPipelineDesc {
  std::vector<std::string> raygen;   // group i = raygen[i]
  std::vector<std::string> miss;     // then the miss groups
  std::vector<std::string> anyHit;   // then one triangle hit group per entry (anyhit only)
};

class RayTracingPipeline {
 public:
  RayTracingPipeline(const Device& device, VkPipelineLayout layout, const RayTracingPipelineDesc& desc);
  ~RayTracingPipeline();
  RayTracingPipeline(const RayTracingPipeline&) = delete;
  RayTracingPipeline& operator=(const RayTracingPipeline&) = delete;
  VkPipeline handle() const { return mPipeline; }
  const RayTracingPipelineDesc& desc() const { return mDesc; }

 private:
  const Device& mDevice;
  RayTracingPipelineDesc mDesc;
  VkPipeline mPipeline = VK_NULL_HANDLE;
};

// One compute shader (the ray-query shadow variant), on the frame's one pipeline layout.
class ComputePipeline {
 public:
  ComputePipeline(const Device& device, VkPipelineLayout layout, const std::string& shader);
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;
  VkPipeline handle() const { return mPipeline; }

 private:
  const Device& mDevice;
  VkPipeline mPipeline = VK_NULL_HANDLE;
};

struct GraphicsPipelineDesc {
  std::string vertex;
  std::string fragment;
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
};

class GraphicsPipeline {
 public:
  GraphicsPipeline(const Device& device, VkPipelineLayout layout, const GraphicsPipelineDesc& desc);
  ~GraphicsPipeline();
  GraphicsPipeline(const GraphicsPipeline&) = delete;
  GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;
  VkPipeline handle() const { return mPipeline; }

 private:
  const Device& mDevice;
  VkPipeline mPipeline = VK_NULL_HANDLE;
};

}  // namespace sb::vk
