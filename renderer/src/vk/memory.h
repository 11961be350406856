#pragma once
// Choosing memory types: one rule for the buffers that are made and for the device's description of
// how they will be reached (DeviceInfo::uploads).
#include "vk/check.h"

#include <optional>

namespace sb::vk {

struct MemoryType {
  uint32_t index;
  VkMemoryPropertyFlags flags;
};

inline constexpr VkMemoryPropertyFlags kHostFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

// The first type allowed by typeBits with every `wanted` flag: Vulkan orders types so that the first
// match is the best (fastest) one for those flags.
inline std::optional<MemoryType> firstMemoryType(VkPhysicalDevice physical, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(physical, &mp);
  for (uint32_t i = 0; i < mp.memoryTypeCount; ++i) {
    if ((typeBits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & wanted) == wanted) return MemoryType{i, mp.memoryTypes[i].propertyFlags};
  }
  return std::nullopt;
}

inline MemoryType findMemoryType(VkPhysicalDevice physical, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
  if (std::optional<MemoryType> t = firstMemoryType(physical, typeBits, wanted)) return *t;
  throw RenderError("no Vulkan memory type with the properties the renderer needs");
}

}  // namespace sb::vk
