#include "vulkan/vk_device.h"

#include <algorithm>
#include <cstdint>

namespace smoothrt::vk {

int loop_budget_for(VkDriverId driver, std::uint32_t lanes) {
  if (driver == VK_DRIVER_ID_MESA_LLVMPIPE) {
    // LP_MAX_TGSI_LOOP_ITERATIONS (gallivm/lp_bld_limits.h): one counter for
    // every loop of an invocation, which llvmpipe runs as one SIMD vector of
    // `lanes` pixels; a vector runs at most the sum of its lanes' iterations.
    constexpr int kLlvmpipeLoopLimit = 65535;
    constexpr int kStepOverrun = 128;  // > kStepCost + kMaxLeafSize
    const int vector_lanes = int(std::max<std::uint32_t>(lanes, 1));
    return std::max(kLlvmpipeLoopLimit / vector_lanes - kStepOverrun, 1);
  }
  // No such limit elsewhere; a few million iterations keep a dispatch well
  // under a watchdog's timeout.
  return 1 << 22;
}

Device::Device(const Instance& /*instance*/, VkPhysicalDevice physical,
               const VulkanDeviceInfo& info)
    : physical_(physical), name_(info.name), where_("Vulkan device '" + info.name + "'") {
  // The device is Vulkan 1.2 or newer (describe_device refuses older ones),
  // so the driver, subgroup and float-control properties are there.
  VkPhysicalDeviceFloatControlsProperties controls{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FLOAT_CONTROLS_PROPERTIES};
  VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES,
                                          .pNext = &controls};
  VkPhysicalDeviceSubgroupProperties subgroup{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES, .pNext = &driver};
  VkPhysicalDeviceMaintenance3Properties maintenance3{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES, .pNext = &subgroup};
  VkPhysicalDeviceProperties2 properties{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                         .pNext = &maintenance3};
  vkGetPhysicalDeviceProperties2(physical_, &properties);
  limits_ = properties.properties.limits;
  max_allocation_size_ = maintenance3.maxMemoryAllocationSize;
  loop_budget_ = loop_budget_for(driver.driverID, subgroup.subgroupSize);
  float_controls_ = float_controls_from(controls);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

  const std::optional<std::uint32_t> family = compute_queue_family(physical_);
  if (!family) throw RuntimeError(where_ + " has no compute queue");
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                     .queueFamilyIndex = *family,
                                     .queueCount = 1,
                                     .pQueuePriorities = &priority};
  VkDeviceCreateInfo device_info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                 .queueCreateInfoCount = 1,
                                 .pQueueCreateInfos = &queue_info};
  check(vkCreateDevice(physical_, &device_info, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, *family, 0, &queue_);

  // From here on the destructor does not run if we throw, so clean up by hand.
  try {
    VkCommandPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                      .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                      .queueFamilyIndex = *family};
    check(vkCreateCommandPool(device_, &pool_info, nullptr, &pool_), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo alloc_info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                           .commandPool = pool_,
                                           .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                           .commandBufferCount = 1};
    check(vkAllocateCommandBuffers(device_, &alloc_info, &commands_), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fence_info{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device_, &fence_info, nullptr, &fence_), "vkCreateFence");
  } catch (...) {
    if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    throw;
  }
}

Device::~Device() {
  // Nothing may still run on buffers about to be freed, even after an error.
  vkDeviceWaitIdle(device_);
  if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device_, fence_, nullptr);
  vkDestroyCommandPool(device_, pool_, nullptr);
  vkDestroyDevice(device_, nullptr);
}

void Device::check(VkResult result, std::string_view what) const {
  vk::check(result, what, where_);
}

void Device::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  check(vkResetCommandBuffer(commands_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                 .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  check(vkBeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer");
  record(commands_);
  check(vkEndCommandBuffer(commands_), "vkEndCommandBuffer");
  check(vkResetFences(device_, 1, &fence_), "vkResetFences");
  VkSubmitInfo submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                      .commandBufferCount = 1,
                      .pCommandBuffers = &commands_};
  check(vkQueueSubmit(queue_, 1, &submit, fence_), "vkQueueSubmit");
  check(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

}  // namespace smoothrt::vk
