#include "vulkan/vk_instance.h"

#include "vulkan/vk_float_controls.h"

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace smoothrt {
namespace {

std::atomic<std::uint64_t> g_validation_messages{0};

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* /*user*/) {
  ++g_validation_messages;
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error"
                                                                                : "warning";
  const char* source = (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)    ? "validation"
                       : (types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) ? "performance"
                                                                                   : "loader/general";
  std::fprintf(stderr, "smoothrt: Vulkan %s %s: %s\n", source, level,
               data && data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;  // never abort the call that triggered it
}

bool layer_has_extension(const char* layer, const char* extension) {
  std::uint32_t count = 0;
  if (vkEnumerateInstanceExtensionProperties(layer, &count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(count);
  if (vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()) != VK_SUCCESS)
    return false;
  for (const VkExtensionProperties& e : extensions)
    if (std::strcmp(e.extensionName, extension) == 0) return true;
  return false;
}

bool has_instance_layer(const char* name) {
  std::uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

std::string version_string(std::uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
         std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

const char* type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

// Lower is better: discrete > integrated > virtual > cpu > other.
int type_rank(const std::string& type) {
  static constexpr std::array<const char*, 4> kOrder = {"discrete", "integrated", "virtual", "cpu"};
  for (std::size_t i = 0; i < kOrder.size(); ++i)
    if (type == kOrder[i]) return int(i);
  return int(kOrder.size());
}

}  // namespace

bool vulkan_validation_requested() {
  const char* value = std::getenv("SMOOTHRT_VALIDATION");
  return value != nullptr && std::strcmp(value, "1") == 0;
}

std::uint64_t vulkan_validation_message_count() { return g_validation_messages.load(); }

std::optional<std::uint32_t> pick_best_device(const std::vector<VulkanDeviceInfo>& devices) {
  std::optional<std::uint32_t> best;
  int best_rank = 0;
  for (const VulkanDeviceInfo& device : devices) {
    if (!device.has_compute || !device.unusable_reason.empty()) continue;
    const int rank = type_rank(device.type);
    if (!best || rank < best_rank || (rank == best_rank && device.index < *best)) {
      best = device.index;
      best_rank = rank;
    }
  }
  return best;
}

std::vector<VulkanDeviceInfo> enumerate_vulkan_devices() {
  const vk::Instance instance;
  const std::vector<VkPhysicalDevice> devices = instance.physical_devices();
  std::vector<VulkanDeviceInfo> infos;
  for (std::uint32_t i = 0; i < devices.size(); ++i)
    infos.push_back(vk::describe_device(devices[i], i));
  return infos;
}

namespace vk {

Instance::Instance() {
  load_vulkan_loader();
  const bool validation = vulkan_validation_requested();
  if (validation && !has_instance_layer(kValidationLayer))
    throw RuntimeError(std::string("SMOOTHRT_VALIDATION=1, but ") + kValidationLayer +
                       " is not installed (Debian: vulkan-validationlayers)");

  VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                        .pApplicationName = "smoothrt",
                        .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
                        .pEngineName = "smoothrt",
                        .apiVersion = VK_API_VERSION_1_2};
  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
      .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
      .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
      .pfnUserCallback = on_debug_message};
  // Synchronization validation catches missing barriers, which the default
  // checks do not.
  const std::array<VkValidationFeatureEnableEXT, 1> features = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT validation_features{
      .sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
      .pNext = &messenger_info,
      .enabledValidationFeatureCount = std::uint32_t(features.size()),
      .pEnabledValidationFeatures = features.data()};
  VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                            .pApplicationInfo = &app};
  if (validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    // Messages during vkCreateInstance / vkDestroyInstance reach the callback too.
    info.pNext = &messenger_info;
    if (layer_has_extension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      info.pNext = &validation_features;
    }
  }
  info.enabledLayerCount = std::uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = std::uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  check_available(vkCreateInstance(&info, nullptr, &instance_), "vkCreateInstance");
  // Core entry points resolve to the loader's trampolines, which dispatch on
  // the handle, so loading them again for a second instance is harmless.
  volkLoadInstance(instance_);

  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    destroy_messenger_ = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (create == nullptr || destroy_messenger_ == nullptr) {
      vkDestroyInstance(instance_, nullptr);
      throw RuntimeError("Vulkan: VK_EXT_debug_utils is enabled but its functions are missing");
    }
    const VkResult result = create(instance_, &messenger_info, nullptr, &messenger_);
    if (result != VK_SUCCESS) {
      vkDestroyInstance(instance_, nullptr);
      check(result, "vkCreateDebugUtilsMessengerEXT", "Vulkan instance");
    }
  }
}

Instance::~Instance() {
  if (messenger_ != VK_NULL_HANDLE) destroy_messenger_(instance_, messenger_, nullptr);
  vkDestroyInstance(instance_, nullptr);
}

std::vector<VkPhysicalDevice> Instance::physical_devices() const {
  std::uint32_t count = 0;
  check_available(vkEnumeratePhysicalDevices(instance_, &count, nullptr),
                  "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  VkResult result = vkEnumeratePhysicalDevices(instance_, &count, devices.data());
  if (result == VK_INCOMPLETE) result = VK_SUCCESS;  // a device vanished in between
  check_available(result, "vkEnumeratePhysicalDevices");
  devices.resize(count);
  return devices;
}

std::optional<std::uint32_t> compute_queue_family(VkPhysicalDevice device) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (std::uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && families[i].queueCount > 0) return i;
  return std::nullopt;
}

namespace {

// Vulkan requires it of every device; checked so that a driver that lacks it
// is refused with a reason rather than failing in vkCreateBufferView.
bool has_uniform_texel_format(VkPhysicalDevice device) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(device, VK_FORMAT_R32G32B32A32_UINT, &properties);
  return (properties.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT) != 0;
}

}  // namespace

VulkanDeviceInfo describe_device(VkPhysicalDevice device, std::uint32_t index) {
  VkPhysicalDeviceProperties properties{};
  vkGetPhysicalDeviceProperties(device, &properties);
  VulkanDeviceInfo info;
  info.index = index;
  info.name = properties.deviceName;
  info.type = type_name(properties.deviceType);
  info.api_version = version_string(properties.apiVersion);
  info.has_compute = compute_queue_family(device).has_value();
  if (properties.apiVersion >= VK_API_VERSION_1_2) {
    VkPhysicalDeviceDriverProperties driver{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                            .pNext = &driver};
    vkGetPhysicalDeviceProperties2(device, &properties2);
    info.driver = driver.driverName;
    if (driver.driverInfo[0] != '\0') info.driver += std::string(", ") + driver.driverInfo;
    const FloatControls controls = query_float_controls(device);
    info.float_controls = describe(controls);
    info.bit_identity_caveats = bit_identity_caveats(controls, true);
  } else {
    info.driver = "driver version " + std::to_string(properties.driverVersion);
  }

  const VkPhysicalDeviceLimits& limits = properties.limits;
  if (!info.has_compute)
    info.unusable_reason = "no compute queue";
  else if (properties.apiVersion < VK_API_VERSION_1_2)
    info.unusable_reason = "Vulkan " + info.api_version + " device; the tracer needs 1.2";
  else if (limits.maxPerStageDescriptorStorageBuffers < kStorageBuffersNeeded ||
           limits.maxDescriptorSetStorageBuffers < kStorageBuffersNeeded)
    info.unusable_reason = "only " + std::to_string(limits.maxPerStageDescriptorStorageBuffers) +
                           " storage buffers per shader stage; the tracer needs " +
                           std::to_string(kStorageBuffersNeeded);
  else if (limits.maxDescriptorSetStorageBuffersDynamic < 2)
    info.unusable_reason = "fewer than 2 dynamic storage buffers";
  else if (limits.maxPerStageDescriptorSampledImages < kTexelBuffersNeeded)
    info.unusable_reason = "only " + std::to_string(limits.maxPerStageDescriptorSampledImages) +
                           " sampled images (texel buffers) per shader stage; the tracer needs " +
                           std::to_string(kTexelBuffersNeeded);
  else if (limits.maxDescriptorSetSampledImages < kTexelBuffersNeeded)
    info.unusable_reason = "only " + std::to_string(limits.maxDescriptorSetSampledImages) +
                           " sampled images (texel buffers) per descriptor set; the tracer needs " +
                           std::to_string(kTexelBuffersNeeded);
  else if (limits.maxPerStageResources < kStorageBuffersNeeded + kTexelBuffersNeeded)
    info.unusable_reason = "only " + std::to_string(limits.maxPerStageResources) +
                           " resources per shader stage; the tracer needs " +
                           std::to_string(kStorageBuffersNeeded + kTexelBuffersNeeded);
  else if (!has_uniform_texel_format(device))
    info.unusable_reason = "no uniform texel buffers of VK_FORMAT_R32G32B32A32_UINT";
  return info;
}

}  // namespace vk
}  // namespace smoothrt
