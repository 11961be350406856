#include "vk/sbt.h"

#include <cstring>
#include <vector>

namespace sb::vk {

namespace {
VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }
}  // namespace

ShaderBindingTable::ShaderBindingTable(const Device& device, const RayTracingPipeline& pipeline) {
  const auto& props = device.rtProperties();
  const VkDeviceSize handleSize = props.shaderGroupHandleSize;  // 32 on lavapipe and NVIDIA
  // A record is just a handle (no inline data); its stride must be a multiple of the handle alignment.
  const VkDeviceSize recordStride = alignUp(handleSize, props.shaderGroupHandleAlignment);
  // Each region must start at a multiple of shaderGroupBaseAlignment.
  const VkDeviceSize base = props.shaderGroupBaseAlignment;
  const auto& desc = pipeline.desc();
  const uint32_t nRaygen = static_cast<uint32_t>(desc.raygen.size());
  const uint32_t nMiss = static_cast<uint32_t>(desc.miss.size());
  const uint32_t nHit = static_cast<uint32_t>(desc.anyHit.size());
  const uint32_t groups = nRaygen + nMiss + nHit;

  std::vector<uint8_t> handles(groups * handleSize);
  check(device.rt().getGroupHandles(device.handle(), pipeline.handle(), 0, groups, handles.size(), handles.data()),
        "vkGetRayTracingShaderGroupHandlesKHR");

  // Raygen regions: size == stride, so each raygen gets a base-aligned slot of its own.
  mRaygenStride = alignUp(recordStride, base);
  VkDeviceSize missOffset = alignUp(mRaygenStride * nRaygen, base);
  VkDeviceSize hitOffset = alignUp(missOffset + recordStride * nMiss, base);
  VkDeviceSize total = hitOffset + recordStride * nHit;
  // The SBT buffer's address must itself be base-aligned: over-allocate and shift.
  mBuffer = Buffer(device, total + base, VK_BUFFER_USAGE_SHADER_BINDING_TABLE_BIT_KHR);
  VkDeviceSize shift = alignUp(mBuffer.address(), base) - mBuffer.address();
  std::vector<uint8_t> table(static_cast<size_t>(total + base), 0);
  auto put = [&](uint32_t group, VkDeviceSize offset) {
    std::memcpy(table.data() + shift + offset, handles.data() + group * handleSize, handleSize);
  };
  for (uint32_t i = 0; i < nRaygen; ++i) put(i, i * mRaygenStride);
  for (uint32_t i = 0; i < nMiss; ++i) put(nRaygen + i, missOffset + i * recordStride);
  for (uint32_t i = 0; i < nHit; ++i) put(nRaygen + nMiss + i, hitOffset + i * recordStride);
  upload(device, mBuffer, table.data(), table.size());
  VkDeviceAddress a = mBuffer.address() + shift;
  mMiss = {a + missOffset, recordStride, recordStride * nMiss};
  mHit = {a + hitOffset, recordStride, recordStride * nHit};
  mCallable = {0, 0, 0};
  mBufferBase = a;
}

VkStridedDeviceAddressRegionKHR ShaderBindingTable::raygen(uint32_t index) const {
  return {mBufferBase + index * mRaygenStride, mRaygenStride, mRaygenStride};
}

}  // namespace sb::vk
