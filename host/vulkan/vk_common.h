// What every Vulkan source file needs: the API through volk (loaded at run
// time, so a machine without libvulkan.so.1 still starts and falls back to
// the CPU) and VkResult checking that names the device.
#pragma once

#include <volk.h>

#include <string>
#include <string_view>

namespace smoothrt::vk {

// "VK_ERROR_DEVICE_LOST" and the like.
const char* result_name(VkResult result);

// Loads libvulkan through volk once per process; throws VulkanUnavailable
// when there is no loader or it is older than Vulkan 1.2.
void load_vulkan_loader();

// Throws RuntimeError "<where>: <what> failed: <result>" unless result is
// VK_SUCCESS. `where` names the device ("Vulkan device 'llvmpipe ...'").
void check(VkResult result, std::string_view what, std::string_view where);

// Like check, but throws VulkanUnavailable: for instance creation and device
// enumeration, where a failure means "no Vulkan here" rather than a fault.
void check_available(VkResult result, std::string_view what);

constexpr VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
  return alignment > 1 ? (value + alignment - 1) / alignment * alignment : value;
}

// "12.5 MiB" for messages.
std::string format_bytes(VkDeviceSize bytes);

}  // namespace smoothrt::vk
