#include "vk/device.h"

#include "vk/memory.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <regex>

namespace sb::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
// Keep the first messages for test output; count all of them.
constexpr size_t kKeptMessages = 16;

const std::vector<const char*> kRequiredExtensions = {
    VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME,
    VK_KHR_RAY_TRACING_PIPELINE_EXTENSION_NAME,
    VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME,
};

// SHADOWBENCH_VALIDATION_LOG=FILE: each instance that ran under the layer appends its counts and
// first messages there when it ends, one write with O_APPEND, so that a test wrapper can check every
// process a command started (a run's workers included) whatever the command does with its output.
void appendValidationLog(const ValidationCounts& counts) {
  const char* path = std::getenv("SHADOWBENCH_VALIDATION_LOG");
  if (!path || !*path) return;
  std::string text = "instance pid=" + std::to_string(getpid()) + " errors=" + std::to_string(counts.errors) +
                     " warnings=" + std::to_string(counts.warnings) + "\n";
  for (const std::string& m : counts.messages) text += "  " + m.substr(0, 2000) + "\n";
  const int fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return;  // the wrapper then finds no line for this process and fails
  [[maybe_unused]] const ssize_t written = write(fd, text.data(), text.size());
  close(fd);
}

bool layerAvailable(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::vector<std::string> deviceExtensions(VkPhysicalDevice p) {
  uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(p, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> ext(n);
  vkEnumerateDeviceExtensionProperties(p, nullptr, &n, ext.data());
  // SHADOWBENCH_HIDE_DEVICE_EXTENSIONS (comma-separated): a test hook that makes a device without ray
  // tracing out of one with it, to prove what a user with such a device is told (docs/reliability.md).
  std::string hidden = std::getenv("SHADOWBENCH_HIDE_DEVICE_EXTENSIONS") ? std::getenv("SHADOWBENCH_HIDE_DEVICE_EXTENSIONS") : "";
  hidden = "," + hidden + ",";
  std::vector<std::string> names;
  for (const auto& e : ext)
    if (hidden.find("," + std::string(e.extensionName) + ",") == std::string::npos) names.emplace_back(e.extensionName);
  return names;
}

std::string versionString(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

// Vendors pack driverVersion differently; NVIDIA uses 10.8.8.6 bits, Mesa and most others VK_MAKE_VERSION.
std::string driverVersionString(uint32_t vendor, uint32_t v) {
  if (vendor == 0x10DE) {
    return std::to_string((v >> 22) & 0x3ff) + "." + std::to_string((v >> 14) & 0xff) + "." +
           std::to_string((v >> 6) & 0xff) + "." + std::to_string(v & 0x3f);
  }
  return versionString(v);
}

std::string typeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

// The feature chain the renderer asks for; queried and enabled with the same structs.
struct FeatureChain {
  VkPhysicalDeviceRayQueryFeaturesKHR rayQuery{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR};
  VkPhysicalDeviceRayTracingPipelineFeaturesKHR rtPipeline{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_TRACING_PIPELINE_FEATURES_KHR};
  VkPhysicalDeviceAccelerationStructureFeaturesKHR as{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 root{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  // The chain points into this object: no copies or moves.
  FeatureChain(bool withRayQuery, bool withRt) {
    root.pNext = &v12;
    v12.pNext = &v13;
    v13.pNext = withRt ? static_cast<void*>(&as) : nullptr;
    as.pNext = &rtPipeline;
    rtPipeline.pNext = withRayQuery ? &rayQuery : nullptr;
  }
  FeatureChain(const FeatureChain&) = delete;
};

}  // namespace

// ---- Instance ----

Instance::Instance(bool validation) {
  const char* env = std::getenv("SHADOWBENCH_VALIDATION");
  if (env && std::string(env) == "1") validation = true;
  validation = validation && layerAvailable(kValidationLayer);
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "shadowbench";
  app.apiVersion = VK_API_VERSION_1_3;
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = static_cast<uint32_t>(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  const VkResult created = vkCreateInstance(&ci, nullptr, &mInstance);
  // The loader's answer when it found no driver to load: say that, not just the code.
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER) {
    const char* files = std::getenv("VK_DRIVER_FILES") ? std::getenv("VK_DRIVER_FILES") : std::getenv("VK_ICD_FILENAMES");
    throw RenderError(std::string("no Vulkan driver: vkCreateInstance found none that offers Vulkan 1.3 (VK_ERROR_INCOMPATIBLE_DRIVER); ") +
                      (files ? "the loader read only VK_DRIVER_FILES=" + std::string(files)
                             : std::string("install one (ci/setup installs Mesa's lavapipe) or see `vulkaninfo`")));
  }
  check(created, "vkCreateInstance (Vulkan 1.3)");
  if (validation) {
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    mi.pfnUserCallback = &Instance::onMessage;
    mi.pUserData = this;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(mInstance, "vkCreateDebugUtilsMessengerEXT"));
    if (create) check(create(mInstance, &mi, nullptr, &mMessenger), "vkCreateDebugUtilsMessengerEXT");
  }
}

Instance::~Instance() {
  if (mMessenger) {
    appendValidationLog(validation());
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(mInstance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(mInstance, mMessenger, nullptr);
  }
  if (mInstance) vkDestroyInstance(mInstance, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Instance::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<Instance*>(user);
  std::lock_guard lock(self->mMutex);
  bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  (error ? self->mCounts.errors : self->mCounts.warnings)++;
  if (self->mCounts.messages.size() < kKeptMessages) {
    self->mCounts.messages.push_back(std::string(error ? "error: " : "warning: ") + (data->pMessage ? data->pMessage : ""));
  }
  return VK_FALSE;  // never abort the call: the test reads the counts
}

std::vector<VkPhysicalDevice> Instance::physicalDevices() const {
  uint32_t n = 0;
  check(vkEnumeratePhysicalDevices(mInstance, &n, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> out(n);
  check(vkEnumeratePhysicalDevices(mInstance, &n, out.data()), "vkEnumeratePhysicalDevices");
  return out;
}

ValidationCounts Instance::validation() const {
  std::lock_guard lock(mMutex);
  ValidationCounts c = mCounts;
  c.enabled = mMessenger != VK_NULL_HANDLE;
  return c;
}

// ---- describing a device ----

DeviceInfo describeDevice(VkPhysicalDevice p, uint32_t index) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &driver;
  vkGetPhysicalDeviceProperties2(p, &props);
  DeviceInfo info;
  info.index = index;
  info.name = props.properties.deviceName;
  info.type = typeName(props.properties.deviceType);
  // Buffers take the first device-local memory type (buffers.cpp): its flags decide how they are reached.
  const std::optional<MemoryType> local = firstMemoryType(p, ~0u, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  info.uploads = local && (local->flags & kHostFlags) == kHostFlags ? "mapped" : "staged";
  info.apiVersion = versionString(props.properties.apiVersion);
  info.driverName = driver.driverName;
  info.driverInfo = driver.driverInfo;
  info.driverVersion = driverVersionString(props.properties.vendorID, props.properties.driverVersion);
  std::smatch m;
  if (std::regex_search(info.driverInfo, m, std::regex(R"(Mesa ([0-9]+\.[0-9]+\.[0-9]+\S*))"))) info.mesaVersion = m[1];

  if (props.properties.apiVersion < VK_API_VERSION_1_3) info.missing.push_back("Vulkan 1.3 (device has " + info.apiVersion + ")");
  std::vector<std::string> ext = deviceExtensions(p);
  auto has = [&](const char* e) { return std::find(ext.begin(), ext.end(), e) != ext.end(); };
  bool extensionsOk = true;
  for (const char* e : kRequiredExtensions) {
    if (!has(e)) {
      info.missing.push_back(e);
      extensionsOk = false;
    }
  }
  bool rayQueryExt = has(VK_KHR_RAY_QUERY_EXTENSION_NAME);
  if (props.properties.apiVersion >= VK_API_VERSION_1_3) {
    FeatureChain f(rayQueryExt && extensionsOk, extensionsOk);
    vkGetPhysicalDeviceFeatures2(p, &f.root);
    if (!f.v12.bufferDeviceAddress) info.missing.push_back("feature bufferDeviceAddress");
    if (!f.v13.dynamicRendering) info.missing.push_back("feature dynamicRendering");
    if (!f.v13.synchronization2) info.missing.push_back("feature synchronization2");
    if (extensionsOk) {
      if (!f.as.accelerationStructure) info.missing.push_back("feature accelerationStructure");
      if (!f.rtPipeline.rayTracingPipeline) info.missing.push_back("feature rayTracingPipeline");
      info.rayQuery = rayQueryExt && f.rayQuery.rayQuery;
    }
  }
  info.rayTracing = info.missing.empty();
  return info;
}


// ---- Device ----

namespace {

// The device named by `choice` (an index or a name substring), else the first discrete GPU with ray
// tracing, else any device with it. Throws RenderError saying what each candidate lacks.
uint32_t pickDevice(const std::vector<DeviceInfo>& infos, const std::string& choice) {
  int picked = -1;
  if (!choice.empty()) {
    bool numeric = std::all_of(choice.begin(), choice.end(), [](char c) { return c >= '0' && c <= '9'; });
    for (const DeviceInfo& d : infos) {
      if ((numeric && std::to_string(d.index) == choice) || (!numeric && d.name.find(choice) != std::string::npos)) {
        picked = static_cast<int>(d.index);
        break;
      }
    }
    if (picked < 0) throw RenderError("no Vulkan device matches --device '" + choice + "' (see `shadowbench devices`)");
    if (!infos[picked].rayTracing) {
      std::string missing;
      for (const std::string& m : infos[picked].missing) missing += "\n  missing: " + m;
      throw RenderError("device '" + infos[picked].name + "' cannot run the renderer:" + missing);
    }
    return static_cast<uint32_t>(picked);
  }
  for (const DeviceInfo& d : infos) {
    if (d.rayTracing && d.type == "discrete") return d.index;
  }
  for (const DeviceInfo& d : infos) {
    if (d.rayTracing) return d.index;
  }
  std::string text = "no Vulkan device supports ray tracing:";
  for (const DeviceInfo& d : infos) {
    text += "\n  " + d.name + ":";
    for (const std::string& m : d.missing) text += " " + m;
  }
  if (infos.empty()) text += " (the loader reports no devices)";
  throw RenderError(text);
}

}  // namespace

Device::Device(const Instance& instance, const std::string& choice, bool forceStaging) : mForceStaging(forceStaging) {
  std::vector<VkPhysicalDevice> devices = instance.physicalDevices();
  std::vector<DeviceInfo> infos;
  for (uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describeDevice(devices[i], i));
  const uint32_t picked = pickDevice(infos, choice);
  mPhysical = devices[picked];
  mInfo = infos[picked];
  if (mForceStaging) mInfo.uploads = "staged";
  findQueueFamily();
  createLogicalDevice();
  loadEntryPoints();
  readProperties();
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pi.queueFamilyIndex = mQueueFamily;
  check(vkCreateCommandPool(mDevice, &pi, nullptr, &mPool), "vkCreateCommandPool");
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  check(vkCreateFence(mDevice, &fi, nullptr, &mFence), "vkCreateFence");
}

void Device::findQueueFamily() {
  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(mPhysical, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> families(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(mPhysical, &nq, families.data());
  bool found = false;
  for (uint32_t i = 0; i < nq; ++i) {
    // Graphics and compute on one queue: raster, AS builds and ray tracing share one command buffer.
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
      mQueueFamily = i;
      mTimestampBits = families[i].timestampValidBits;
      found = true;
      break;
    }
  }
  if (!found) throw RenderError("device '" + mInfo.name + "' has no graphics+compute queue");
}

void Device::createLogicalDevice() {
  std::vector<const char*> extensions = kRequiredExtensions;
  if (mInfo.rayQuery) extensions.push_back(VK_KHR_RAY_QUERY_EXTENSION_NAME);
  FeatureChain f(mInfo.rayQuery, true);
  // Only what the renderer uses: enabling everything (robustBufferAccess among it) would slow tracing.
  f.rayQuery.rayQuery = mInfo.rayQuery ? VK_TRUE : VK_FALSE;
  f.v12.bufferDeviceAddress = VK_TRUE;
  f.v13.dynamicRendering = VK_TRUE;
  f.v13.synchronization2 = VK_TRUE;  // the barriers are vkCmdPipelineBarrier2
  // glslc for Vulkan 1.3 (SPIR-V 1.6) gives compute shaders (the ray-query shadow variant) their
  // workgroup size as LocalSizeId, which needs maintenance4; Vulkan 1.3 requires every device to have it.
  f.v13.maintenance4 = VK_TRUE;
  f.as.accelerationStructure = VK_TRUE;
  f.rtPipeline.rayTracingPipeline = VK_TRUE;
  float priority = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = mQueueFamily;
  qi.queueCount = 1;
  qi.pQueuePriorities = &priority;
  VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  ci.pNext = &f.root;
  ci.queueCreateInfoCount = 1;
  ci.pQueueCreateInfos = &qi;
  ci.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  check(vkCreateDevice(mPhysical, &ci, nullptr, &mDevice), "vkCreateDevice on " + mInfo.name);
  vkGetDeviceQueue(mDevice, mQueueFamily, 0, &mQueue);
}

void Device::loadEntryPoints() {
  auto load = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(vkGetDeviceProcAddr(mDevice, name));
    if (!fn) throw RenderError(std::string("device lacks entry point ") + name);
  };
  load(mRt.createAccelerationStructure, "vkCreateAccelerationStructureKHR");
  load(mRt.destroyAccelerationStructure, "vkDestroyAccelerationStructureKHR");
  load(mRt.getBuildSizes, "vkGetAccelerationStructureBuildSizesKHR");
  load(mRt.cmdBuild, "vkCmdBuildAccelerationStructuresKHR");
  load(mRt.getAddress, "vkGetAccelerationStructureDeviceAddressKHR");
  load(mRt.createPipelines, "vkCreateRayTracingPipelinesKHR");
  load(mRt.getGroupHandles, "vkGetRayTracingShaderGroupHandlesKHR");
  load(mRt.cmdTraceRays, "vkCmdTraceRaysKHR");
}

void Device::readProperties() {
  mRtProps = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_TRACING_PIPELINE_PROPERTIES_KHR};
  mAsProps = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_PROPERTIES_KHR};
  mRtProps.pNext = &mAsProps;
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &mRtProps;
  vkGetPhysicalDeviceProperties2(mPhysical, &props);
  mRtProps.pNext = nullptr;
  mAsProps.pNext = nullptr;
  mTimestampPeriod = props.properties.limits.timestampPeriod;
}

Device::~Device() {
  if (mDevice) {
    vkDeviceWaitIdle(mDevice);
    vkDestroyFence(mDevice, mFence, nullptr);
    vkDestroyCommandPool(mDevice, mPool, nullptr);
    vkDestroyDevice(mDevice, nullptr);
  }
}

VkCommandBuffer Device::beginCommands() const {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = mPool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(mDevice, &ai, &cmd), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
  return cmd;
}

void Device::submitAndWait(VkCommandBuffer cmd) const {
  check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  check(vkResetFences(mDevice, 1, &mFence), "vkResetFences");
  check(vkQueueSubmit(mQueue, 1, &si, mFence), "vkQueueSubmit");
  check(vkWaitForFences(mDevice, 1, &mFence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  vkFreeCommandBuffers(mDevice, mPool, 1, &cmd);
}

void Device::waitOnUnsignalledFence() const {
  check(vkResetFences(mDevice, 1, &mFence), "vkResetFences");
  check(vkWaitForFences(mDevice, 1, &mFence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  throw RenderError("vkWaitForFences returned on a fence nothing signals");
}

void Device::createBufferWithoutUsage() const {
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = 256;
  ci.usage = 0;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  check(vkCreateBuffer(mDevice, &ci, nullptr, &buffer), "vkCreateBuffer (debug.fault invalid_vulkan_use)");
  vkDestroyBuffer(mDevice, buffer, nullptr);
}

}  // namespace sb::vk

namespace sb {

std::vector<DeviceInfo> listDevices() {
  vk::Instance instance(false);
  std::vector<DeviceInfo> out;
  std::vector<VkPhysicalDevice> devices = instance.physicalDevices();
  for (uint32_t i = 0; i < devices.size(); ++i) out.push_back(vk::describeDevice(devices[i], i));
  return out;
}

}  // namespace sb
