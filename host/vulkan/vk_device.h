// One logical device with one compute queue, a command buffer and a fence:
// everything the tracer submits goes through submit_and_wait.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "vulkan/vk_float_controls.h"
#include "vulkan/vk_instance.h"

namespace smoothrt::vk {

class Device {
 public:
  Device(const Instance& instance, VkPhysicalDevice physical, const VulkanDeviceInfo& info);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkDevice handle() const { return device_; }
  VkPhysicalDevice physical() const { return physical_; }
  const std::string& name() const { return name_; }
  const VkPhysicalDeviceLimits& limits() const { return limits_; }
  const VkPhysicalDeviceMemoryProperties& memory() const { return memory_; }
  VkDeviceSize max_allocation_size() const { return max_allocation_size_; }
  // Loop iterations one pixel may run in one dispatch (TileParams::budget).
  int loop_budget() const { return loop_budget_; }
  // The float-control modes the tracer's SPIR-V declares on this device.
  const FloatControls& float_controls() const { return float_controls_; }

  // Throws RuntimeError naming this device unless result is VK_SUCCESS.
  void check(VkResult result, std::string_view what) const;

  // Records commands with `record` into the device's command buffer, submits
  // them and blocks until they have finished.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

 private:
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::string name_, where_;
  VkPhysicalDeviceLimits limits_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDeviceSize max_allocation_size_ = 0;
  int loop_budget_ = 0;
  FloatControls float_controls_;
};

// The per-pixel loop budget of a dispatch on a device: on llvmpipe, the share
// of its 65535 loop iterations per SIMD vector that one of `lanes` lanes may
// use (less the overrun of one state-machine step); elsewhere a bound that
// keeps one dispatch short.
int loop_budget_for(VkDriverId driver, std::uint32_t lanes);

}  // namespace smoothrt::vk
