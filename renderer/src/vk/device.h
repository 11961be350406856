#pragma once
// The Vulkan instance and the one logical device the renderer uses: device choice, the ray-tracing
// extensions and features it needs, the validation layer's message counter, a queue and a command pool.
#include "shadowbench/renderer/device_info.h"
#include "vk/check.h"

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

namespace sb::vk {

// Extension entry points the loader does not export; fetched with vkGetDeviceProcAddr.
struct RayTracingFunctions {
  PFN_vkCreateAccelerationStructureKHR createAccelerationStructure = nullptr;
  PFN_vkDestroyAccelerationStructureKHR destroyAccelerationStructure = nullptr;
  PFN_vkGetAccelerationStructureBuildSizesKHR getBuildSizes = nullptr;
  PFN_vkCmdBuildAccelerationStructuresKHR cmdBuild = nullptr;
  PFN_vkGetAccelerationStructureDeviceAddressKHR getAddress = nullptr;
  PFN_vkCreateRayTracingPipelinesKHR createPipelines = nullptr;
  PFN_vkGetRayTracingShaderGroupHandlesKHR getGroupHandles = nullptr;
  PFN_vkCmdTraceRaysKHR cmdTraceRays = nullptr;
};

// The instance, alone, so that listDevices() can probe without creating a device.
class Instance {
 public:
  explicit Instance(bool validation);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return mInstance; }
  std::vector<VkPhysicalDevice> physicalDevices() const;
  ValidationCounts validation() const;
  bool validationEnabled() const { return mMessenger != VK_NULL_HANDLE; }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  VkInstance mInstance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT mMessenger = VK_NULL_HANDLE;
  mutable std::mutex mMutex;
  ValidationCounts mCounts;
};

// What a physical device offers, and what it lacks for ray tracing.
DeviceInfo describeDevice(VkPhysicalDevice physical, uint32_t index);

class Device {
 public:
  // Picks options.device (name substring or index), else the first discrete GPU with ray tracing, else
  // any device with it (lavapipe). Throws RenderError listing what each candidate lacks.
  // forceStaging: see RendererOptions.
  Device(const Instance& instance, const std::string& choice, bool forceStaging = false);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkDevice handle() const { return mDevice; }
  VkPhysicalDevice physical() const { return mPhysical; }
  VkQueue queue() const { return mQueue; }
  uint32_t queueFamily() const { return mQueueFamily; }
  const DeviceInfo& info() const { return mInfo; }
  const RayTracingFunctions& rt() const { return mRt; }
  const VkPhysicalDeviceRayTracingPipelinePropertiesKHR& rtProperties() const { return mRtProps; }
  const VkPhysicalDeviceAccelerationStructurePropertiesKHR& asProperties() const { return mAsProps; }
  float timestampPeriodNs() const { return mTimestampPeriod; }
  uint32_t timestampValidBits() const { return mTimestampBits; }
  bool forceStaging() const { return mForceStaging; }

  // A primary command buffer from the device's pool, begun for one submission.
  VkCommandBuffer beginCommands() const;
  // Ends, submits and waits (the renderer runs one frame at a time), then frees the buffer.
  void submitAndWait(VkCommandBuffer cmd) const;
  // Waits with no timeout on a fence nothing will signal: a GPU hang as the harness sees one, a
  // Vulkan call that never returns (debug.fault "hang").
  void waitOnUnsignalledFence() const;
  // A call that breaks a valid-usage rule (VkBufferCreateInfo::usage must not be 0) and that drivers
  // survive: what the validation check of the tests is tested with (debug.fault "invalid_vulkan_use").
  void createBufferWithoutUsage() const;

 private:
  // The constructor's steps, in order, once mPhysical and mInfo are chosen.
  void findQueueFamily();      // one queue for graphics and compute
  void createLogicalDevice();  // with only the extensions and features the renderer uses
  void loadEntryPoints();      // the ray-tracing functions
  void readProperties();       // ray-tracing and AS limits, the timestamp period

  VkPhysicalDevice mPhysical = VK_NULL_HANDLE;
  VkDevice mDevice = VK_NULL_HANDLE;
  VkQueue mQueue = VK_NULL_HANDLE;
  uint32_t mQueueFamily = 0;
  VkCommandPool mPool = VK_NULL_HANDLE;
  VkFence mFence = VK_NULL_HANDLE;
  DeviceInfo mInfo;
  RayTracingFunctions mRt;
  VkPhysicalDeviceRayTracingPipelinePropertiesKHR mRtProps{};
  VkPhysicalDeviceAccelerationStructurePropertiesKHR mAsProps{};
  float mTimestampPeriod = 1.0f;
  uint32_t mTimestampBits = 0;
  bool mForceStaging = false;
};

}  // namespace sb::vk
