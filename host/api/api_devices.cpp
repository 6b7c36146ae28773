// The public API's Vulkan devices and conformance (`smoothrt devices`,
// `smoothrt conform`).
#include "api/api_options.h"
#include "api/backend_factory.h"
#include "api/image_buffers.h"
#include "api/scene_handle.h"
#include "cpu_ref/cpu_backend.h"
#include "render/conformance.h"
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

ConformanceResult conform(const Scene& scene, const RenderSettings& settings, bool bit_identical) {
  api::check_backend(settings);
  const Aov aov = api::render_aov(settings.aov);
  std::unique_ptr<TraceBackend> gpu = create_backend(
      "vulkan", settings.device, settings.quiet, settings.gpu_math == "exact");
  SceneOverrides overrides = api::scene_overrides(settings);
  overrides.check_size = scene_size_check(gpu, false, settings.quiet);
  SceneStats stats;
  const PackedScene packed = build_scene(scene.desc().scene, overrides, stats);
  const TraceResult on_gpu = gpu->trace(packed, {});
  const TraceResult on_cpu = CpuBackend().trace(packed, {});
  const ConformanceReport r = compare_traces(on_gpu, on_cpu);
  ConformanceResult out;
  out.passed = conforms(r) && (!bit_identical || r.bit_different == 0);
  out.device = gpu->device_name();
  out.pixels = r.pixels;
  out.bit_different = r.bit_different;
  out.primid_mismatches = r.primid_mismatches;
  out.objid_mismatches = r.objid_mismatches;
  out.max_color_diff = r.max_color_diff;
  out.ray_count_difference = std::int64_t(r.rays_a) - std::int64_t(r.rays_b);
  out.vulkan = api::image_from_trace(on_gpu, aov);
  out.vulkan.backend = gpu->name();
  out.vulkan.device = gpu->device_name();
  out.cpu = api::image_from_trace(on_cpu, aov);
  out.cpu.backend = "cpu";
  out.cpu.device = CpuBackend().device_name();
  return out;
}

}  // namespace smoothrt
