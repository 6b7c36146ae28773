#include "api/backend_factory.h"

#include <iostream>

#include "cpu_ref/cpu_backend.h"
#include "util/errors.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt {

bool vulkan_compiled_in() {
#ifdef SMOOTHRT_HAVE_VULKAN
  return true;
#else
  return false;
#endif
}

std::unique_ptr<TraceBackend> create_backend(const std::string& name,
                                             std::optional<std::uint32_t> device, bool quiet,
                                             bool exact_gpu_math) {
  if (name == "cpu") return std::make_unique<CpuBackend>();
#ifdef SMOOTHRT_HAVE_VULKAN
  VulkanBackendOptions options;
  options.exact_math = exact_gpu_math;
  if (name == "vulkan") return create_vulkan_backend(device, options);
  try {
    return create_vulkan_backend(device, options);
  } catch (const VulkanUnavailable& e) {
    if (!quiet)
      std::cerr << "smoothrt: notice: no usable Vulkan device (" << e.what()
                << "); rendering on the CPU reference\n";
    return std::make_unique<CpuBackend>();
  }
#else
  (void)device;
  (void)exact_gpu_math;
  if (name == "vulkan") throw RuntimeError("this smoothrt was built without the Vulkan backend");
  if (!quiet)
    std::cerr << "smoothrt: notice: built without Vulkan; rendering on the CPU reference\n";
  return std::make_unique<CpuBackend>();
#endif
}

std::function<void(const SceneCounts&)> scene_size_check(std::unique_ptr<TraceBackend>& backend,
                                                         bool fall_back_to_cpu, bool quiet) {
  return [&backend, fall_back_to_cpu, quiet](const SceneCounts& counts) {
    const std::optional<std::uint64_t> limit = backend->scene_bytes_limit();
    const std::uint64_t bytes = estimate_scene_bytes(counts);
    if (!limit || bytes <= *limit) return;
    const std::string sizes = std::to_string(counts.triangles) + " triangles need about " +
                              std::to_string(bytes >> 20) + " MiB of device memory, " +
                              backend->name() + " device '" + backend->device_name() +
                              "' holds " + std::to_string(*limit >> 20) + " MiB";
    if (!fall_back_to_cpu)
      throw RuntimeError("the scene does not fit on the device: " + sizes +
                         " (its largest device-local heap, less the tracer's own buffers). "
                         "Use a lower --level, or --backend cpu.");
    if (!quiet)
      std::cerr << "smoothrt: notice: the scene is too big for the device (" << sizes
                << "); rendering on the CPU reference\n";
    backend = std::make_unique<CpuBackend>();
  };
}

}  // namespace smoothrt
