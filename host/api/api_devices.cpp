// The public API's Vulkan devices (`smoothrt devices`).
#include "smoothrt/smoothrt.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt {

VulkanDevices vulkan_devices() {
  VulkanDevices out;
#ifdef SMOOTHRT_HAVE_VULKAN
  std::vector<VulkanDeviceInfo> found;
  try {
    found = enumerate_vulkan_devices();
  } catch (const VulkanUnavailable& e) {
    out.no_vulkan_reason = e.what();
    return out;
  }
  for (const VulkanDeviceInfo& d : found)
    out.devices.push_back(DeviceInfo{d.index, d.name, d.type, d.driver, d.api_version,
                                     d.unusable_reason, d.float_controls,
                                     d.bit_identity_caveats});
  out.auto_pick = pick_best_device(found);
#else
  out.compiled_in = false;
  out.no_vulkan_reason = "built without Vulkan";
#endif
  return out;
}

}  // namespace smoothrt
