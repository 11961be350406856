#include "vk/tlas.h"

#include "vk/morton.h"

namespace sb::vk {

namespace {

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

VkAccelerationStructureGeometryKHR instanceGeometry(VkDeviceAddress instances) {
  VkAccelerationStructureGeometryKHR g{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
  g.geometryType = VK_GEOMETRY_TYPE_INSTANCES_KHR;
  g.geometry.instances.sType = VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_INSTANCES_DATA_KHR;
  g.geometry.instances.arrayOfPointers = VK_FALSE;
  g.geometry.instances.data.deviceAddress = instances;
  return g;
}

}  // namespace

Tlas::~Tlas() {
  if (mHandle) mDevice.rt().destroyAccelerationStructure(mDevice.handle(), mHandle, nullptr);
}

void Tlas::record(VkCommandBuffer cmd, std::vector<TlasInstance> instances) {
  std::vector<glm::vec3> centres;
  for (const TlasInstance& i : instances) centres.push_back(i.worldCentre);
  std::vector<uint32_t> order = mortonOrder(centres);
  std::vector<VkAccelerationStructureInstanceKHR> packed;
  for (uint32_t k : order) {
    const TlasInstance& in = instances[k];
    VkAccelerationStructureInstanceKHR out{};
    // VkTransformMatrixKHR is 3x4 row-major; glm is column-major: element [r][c] = m[c][r].
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) out.transform.matrix[r][c] = in.worldFromObject[c][r];
    }
    out.instanceCustomIndex = in.customIndex & 0xFFFFFFu;
    out.mask = 0xFF;
    out.instanceShaderBindingTableRecordOffset = in.sbtOffset;
    // Double-sided materials and shadow rays from either side: no facing culling anywhere.
    out.flags = VK_GEOMETRY_INSTANCE_TRIANGLE_FACING_CULL_DISABLE_BIT_KHR;
    out.accelerationStructureReference = in.blas;
    packed.push_back(out);
  }
  uint32_t count = static_cast<uint32_t>(packed.size());
  if (count > mCapacity || !mHandle) {
    // Grow with headroom so an animated instance count does not reallocate every frame.
    mCapacity = std::max<uint32_t>(count + count / 2, 16);
    mInstances = Buffer(mDevice, sizeof(VkAccelerationStructureInstanceKHR) * mCapacity,
                        VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR, Memory::Upload);
    VkAccelerationStructureGeometryKHR g = instanceGeometry(mInstances.address());
    VkAccelerationStructureBuildGeometryInfoKHR bi{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
    bi.type = VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR;
    bi.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR;
    bi.geometryCount = 1;
    bi.pGeometries = &g;
    VkAccelerationStructureBuildSizesInfoKHR sizes{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR};
    mDevice.rt().getBuildSizes(mDevice.handle(), VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR, &bi, &mCapacity, &sizes);
    if (mHandle) mDevice.rt().destroyAccelerationStructure(mDevice.handle(), mHandle, nullptr);
    mStorage = Buffer(mDevice, sizes.accelerationStructureSize, VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_STORAGE_BIT_KHR);
    VkDeviceSize align = mDevice.asProperties().minAccelerationStructureScratchOffsetAlignment;
    mScratch = Buffer(mDevice, sizes.buildScratchSize + align, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    VkAccelerationStructureCreateInfoKHR ci{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_CREATE_INFO_KHR};
    ci.buffer = mStorage.handle();
    ci.size = sizes.accelerationStructureSize;
    ci.type = VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR;
    check(mDevice.rt().createAccelerationStructure(mDevice.handle(), &ci, nullptr, &mHandle), "vkCreateAccelerationStructureKHR (TLAS)");
  }
  mInstances.write(packed.data(), packed.size() * sizeof(VkAccelerationStructureInstanceKHR));
  VkAccelerationStructureGeometryKHR g = instanceGeometry(mInstances.address());
  VkAccelerationStructureBuildGeometryInfoKHR bi{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
  bi.type = VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR;
  bi.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR;
  bi.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
  bi.dstAccelerationStructure = mHandle;
  bi.geometryCount = 1;
  bi.pGeometries = &g;
  bi.scratchData.deviceAddress = alignUp(mScratch.address(), mDevice.asProperties().minAccelerationStructureScratchOffsetAlignment);
  VkAccelerationStructureBuildRangeInfoKHR range{};
  range.primitiveCount = count;
  const VkAccelerationStructureBuildRangeInfoKHR* ranges = &range;
  mDevice.rt().cmdBuild(cmd, 1, &bi, &ranges);
}

}  // namespace sb::vk
