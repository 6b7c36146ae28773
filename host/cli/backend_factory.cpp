#include "cli/backend_factory.h"

#include <iostream>

#include "cpu_ref/cpu_backend.h"
#include "util/errors.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt::cli {

bool vulkan_compiled_in() {
#ifdef SMOOTHRT_HAVE_VULKAN
  return true;
#else
  return false;
#endif
}

std::unique_ptr<TraceBackend> create_backend(const std::string& name,
                                             std::optional<std::uint32_t> device, bool quiet) {
  if (name == "cpu") return std::make_unique<CpuBackend>();
#ifdef SMOOTHRT_HAVE_VULKAN
  if (name == "vulkan") return create_vulkan_backend(device);
  try {
    return create_vulkan_backend(device);
  } catch (const VulkanUnavailable& e) {
    if (!quiet)
      std::cerr << "smoothrt: notice: no usable Vulkan device (" << e.what()
                << "); rendering on the CPU reference\n";
    return std::make_unique<CpuBackend>();
  }
#else
  (void)device;
  if (name == "vulkan") throw RuntimeError("this smoothrt was built without the Vulkan backend");
  if (!quiet)
    std::cerr << "smoothrt: notice: built without Vulkan; rendering on the CPU reference\n";
  return std::make_unique<CpuBackend>();
#endif
}

}  // namespace smoothrt::cli
