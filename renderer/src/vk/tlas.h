#pragma once
// The top-level acceleration structure, rebuilt every frame from the instances (Morton-sorted by the
// centre of their world bounds, for lavapipe's BVH builder), into storage kept across frames while the
// instance count fits.
#include "vk/buffers.h"

#include <glm/glm.hpp>

#include <vector>

namespace sb::vk {

struct TlasInstance {
  glm::mat4 worldFromObject{1.0f};
  VkDeviceAddress blas = 0;
  uint32_t customIndex = 0;  // gl_InstanceCustomIndexEXT: the mesh index (24 bits)
  uint32_t sbtOffset = 0;    // hit group of the material kind (host_device.h kHitGroup*)
  glm::vec3 worldCentre{0.0f};  // sort key
};

class Tlas {
 public:
  explicit Tlas(const Device& device) : mDevice(device) {}
  ~Tlas();
  Tlas(const Tlas&) = delete;
  Tlas& operator=(const Tlas&) = delete;

  // Writes the instances (sorted) and records the build.
  void record(VkCommandBuffer cmd, std::vector<TlasInstance> instances);
  VkAccelerationStructureKHR handle() const { return mHandle; }
  VkDeviceSize bytes() const { return mStorage.size(); }
  VkDeviceSize scratchBytes() const { return mScratch.size(); }

 private:
  const Device& mDevice;
  Buffer mInstances;
  Buffer mStorage;
  Buffer mScratch;
  uint32_t mCapacity = 0;
  VkAccelerationStructureKHR mHandle = VK_NULL_HANDLE;
};

}  // namespace sb::vk
