// The Vulkan instance (with the validation layer when SMOOTHRT_VALIDATION=1)
// and what the tracer needs to know about each physical device.
#pragma once

#include <cstdint>
#include <vector>

#include "vulkan/trace_bindings.h"
#include "vulkan/vk_common.h"
#include "vulkan/vulkan_backend.h"

namespace smoothrt::vk {

// Storage-buffer descriptors trace.comp uses in its one stage: pixels, pixel
// states and the round's status.
inline constexpr std::uint32_t kStorageBuffersNeeded = 3;
// Uniform texel buffers (they count as sampled images): five chunked arrays
// (nodes, TriGeom, TriShade, patches, pieces), the frame, the materials, the
// lights and the samples.
inline constexpr std::uint32_t kTexelBuffersNeeded = 5 * kMaxChunks + 4;

class Instance {
 public:
  // A fresh instance: the loader rescans drivers (VK_ICD_FILENAMES and the
  // like) each time. Throws VulkanUnavailable when none can be created.
  Instance();
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_; }
  std::vector<VkPhysicalDevice> physical_devices() const;

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_messenger_ = nullptr;
};

// Name, type, driver, version and whether the tracer can run on it.
VulkanDeviceInfo describe_device(VkPhysicalDevice device, std::uint32_t index);

// The first queue family with compute, if any.
std::optional<std::uint32_t> compute_queue_family(VkPhysicalDevice device);

}  // namespace smoothrt::vk
