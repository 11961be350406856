#pragma once
// Every VkResult goes through check(): a failure becomes a RenderError that says what was being done.
#include "shadowbench/renderer/device_info.h"

#include <vulkan/vulkan.h>

#include <string_view>

namespace sb::vk {

std::string_view resultName(VkResult result);

[[noreturn]] void throwVulkanError(VkResult result, std::string_view what);

inline void check(VkResult result, std::string_view what) {
  if (result != VK_SUCCESS) throwVulkanError(result, what);
}

}  // namespace sb::vk
