#include "vulkan/vk_common.h"

#include <cstdio>
#include <mutex>

#include "vulkan/vulkan_backend.h"

namespace smoothrt::vk {

const char* result_name(VkResult result) {
  switch (result) {
#define SMOOTHRT_RESULT_CASE(r) \
  case r:                       \
    return #r;
    SMOOTHRT_RESULT_CASE(VK_SUCCESS)
    SMOOTHRT_RESULT_CASE(VK_NOT_READY)
    SMOOTHRT_RESULT_CASE(VK_TIMEOUT)
    SMOOTHRT_RESULT_CASE(VK_EVENT_SET)
    SMOOTHRT_RESULT_CASE(VK_EVENT_RESET)
    SMOOTHRT_RESULT_CASE(VK_INCOMPLETE)
    SMOOTHRT_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    SMOOTHRT_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SMOOTHRT_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    SMOOTHRT_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    SMOOTHRT_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    SMOOTHRT_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    SMOOTHRT_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    SMOOTHRT_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    SMOOTHRT_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    SMOOTHRT_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    SMOOTHRT_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SMOOTHRT_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    SMOOTHRT_RESULT_CASE(VK_ERROR_UNKNOWN)
    SMOOTHRT_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    SMOOTHRT_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    SMOOTHRT_RESULT_CASE(VK_ERROR_FRAGMENTATION)
    SMOOTHRT_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
#undef SMOOTHRT_RESULT_CASE
    default:
      return "unknown VkResult";
  }
}

namespace {

std::string describe_failure(VkResult result, std::string_view what) {
  std::string message = std::string(what) + " failed: " + result_name(result) + " (" +
                        std::to_string(int(result)) + ")";
  if (result == VK_ERROR_DEVICE_LOST) message += "; the device was lost";
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    message += "; out of memory (try a lower --level or a smaller scene)";
  return message;
}

}  // namespace

void load_vulkan_loader() {
  static std::mutex mutex;
  static bool loaded = false;
  const std::lock_guard<std::mutex> lock(mutex);
  if (loaded) return;
  if (volkInitialize() != VK_SUCCESS)
    throw VulkanUnavailable("Vulkan is not available: the loader libvulkan.so.1 was not found");
  const std::uint32_t version = volkGetInstanceVersion();
  if (version < VK_API_VERSION_1_2)
    throw VulkanUnavailable("Vulkan is not available: the loader supports Vulkan " +
                            std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
                            std::to_string(VK_API_VERSION_MINOR(version)) +
                            ", the tracer needs 1.2");
  loaded = true;
}

void check(VkResult result, std::string_view what, std::string_view where) {
  if (result == VK_SUCCESS) return;
  throw RuntimeError(std::string(where) + ": " + describe_failure(result, what));
}

void check_available(VkResult result, std::string_view what) {
  if (result == VK_SUCCESS) return;
  if (result == VK_ERROR_OUT_OF_HOST_MEMORY || result == VK_ERROR_OUT_OF_DEVICE_MEMORY)
    throw RuntimeError("Vulkan: " + describe_failure(result, what));
  throw VulkanUnavailable("Vulkan is not available: " + describe_failure(result, what));
}

std::string format_bytes(VkDeviceSize bytes) {
  char text[64];
  const double mib = double(bytes) / (1024.0 * 1024.0);
  if (mib >= 1.0)
    std::snprintf(text, sizeof text, "%.1f MiB", mib);
  else
    std::snprintf(text, sizeof text, "%.1f KiB", double(bytes) / 1024.0);
  return text;
}

}  // namespace smoothrt::vk
