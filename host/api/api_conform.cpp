// The public API's conformance (`smoothrt conform`): one Vulkan device
// against the CPU reference, scene after scene.
#include <chrono>

#include "api/api_options.h"
#include "api/backend_factory.h"
#include "api/image_buffers.h"
#include "api/scene_handle.h"
#include "cpu_ref/cpu_backend.h"
#include "image/image_io.h"
#include "render/conformance.h"
#include "render/render_stats.h"
#include "util/atomic_file.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt {

struct Conformance::State {
  RenderSettings settings;
  std::unique_ptr<TraceBackend> gpu;
  std::string device, float_controls;
  std::vector<std::string> caveats;
};

Conformance::Conformance(const RenderSettings& settings) : state_(std::make_unique<State>()) {
  state_->settings = settings;
  state_->settings.backend = "vulkan";  // what it is, whatever the settings say
  api::check_backend(state_->settings);
  state_->settings.aov = "all";  // every AOV is compared
  (void)api::scene_overrides(state_->settings);  // bad values refused before the device opens
  state_->gpu = create_backend("vulkan", settings.device, settings.quiet,
                               settings.gpu_math == "exact");
  state_->device = state_->gpu->device_name();
#ifdef SMOOTHRT_HAVE_VULKAN
  if (const std::optional<VulkanMathReport> report = vulkan_math_report(*state_->gpu)) {
    state_->float_controls = report->float_controls;
    state_->caveats = report->bit_identity_caveats;
  }
#endif
}

Conformance::Conformance(Conformance&&) noexcept = default;
Conformance& Conformance::operator=(Conformance&&) noexcept = default;
Conformance::~Conformance() = default;

const std::string& Conformance::device() const { return state_->device; }
const std::string& Conformance::float_controls() const { return state_->float_controls; }
const std::vector<std::string>& Conformance::bit_identity_caveats() const {
  return state_->caveats;
}

ConformanceResult Conformance::compare(const Scene& scene, const ConformanceAovs& aovs,
                                       bool bit_identical) {
  SceneOverrides overrides = api::scene_overrides(state_->settings);
  overrides.check_size = scene_size_check(state_->gpu, false, state_->settings.quiet);
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  const auto start = Clock::now();
  SceneStats stats;
  const PackedScene packed = build_scene(scene.desc().scene, overrides, stats);
  const double build_ms = ms_since(start);
  auto now = Clock::now();
  const TraceResult on_gpu = state_->gpu->trace(packed, {});
  const double gpu_ms = ms_since(now);
  now = Clock::now();
  const TraceResult on_cpu = CpuBackend().trace(packed, {});
  const double cpu_ms = ms_since(now);
  const ConformanceReport r = compare_traces(on_gpu, on_cpu);
  const ConformanceCriteria criteria{aovs.color, aovs.depth, aovs.normal, aovs.primid, aovs.objid};
  ConformanceResult out;
  out.passed = conforms(r, criteria) && (!bit_identical || r.bit_different == 0);
  out.pixels = r.pixels;
  out.bit_different = r.bit_different;
  out.primid_mismatches = r.primid_mismatches;
  out.objid_mismatches = r.objid_mismatches;
  out.max_color_diff = r.max_color_diff;
  out.p999_color_diff = r.p999_color_diff;
  out.over_tolerance = r.over_tolerance;
  out.max_depth_rel_diff = r.max_depth_rel_diff;
  out.max_normal_diff = r.max_normal_diff;
  out.ray_count_difference = std::int64_t(r.rays_a) - std::int64_t(r.rays_b);
  out.vulkan = api::image_from_trace(on_gpu, Aov::All, packed.frame.height);
  out.vulkan.backend = state_->gpu->name();
  out.vulkan.device = state_->device;
  // Each render's stats as `render --stats` gives them, the scene build counted in both.
  out.vulkan.stats_json = make_stats_json(out.vulkan.backend, out.vulkan.device, packed, stats,
                                          on_gpu, build_ms + gpu_ms).dump(2) + "\n";
  out.cpu = api::image_from_trace(on_cpu, Aov::All, packed.frame.height);
  out.cpu.backend = "cpu";
  out.cpu.device = CpuBackend().device_name();
  out.cpu.stats_json = make_stats_json(out.cpu.backend, out.cpu.device, packed, stats, on_cpu,
                                       build_ms + cpu_ms).dump(2) + "\n";
  out.diff_rgb8 = diff_image(on_gpu, on_cpu);
  return out;
}

std::uint64_t Conformance::validation_messages() {
#ifdef SMOOTHRT_HAVE_VULKAN
  return vulkan_validation_message_count();
#else
  return 0;
#endif
}

void save_png(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgb,
              const std::string& path) {
  // PNG has no empty image: a 0-pixel IHDR is a file no reader opens.
  if (width == 0 || height == 0)
    throw InputError(path, 0,
                     "a PNG needs at least one pixel, not " + std::to_string(width) + "x" +
                         std::to_string(height));
  if (rgb.size() != std::size_t(width) * height * 3)
    throw InputError(path, 0, "the image holds " + std::to_string(rgb.size()) + " bytes, not " +
                                  std::to_string(std::size_t(width) * height * 3) +
                                  " (3 a pixel)");
  write_file_atomically(path, encode_png_rgb8(width, height, {rgb.begin(), rgb.end()}));
}

}  // namespace smoothrt
