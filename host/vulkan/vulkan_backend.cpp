// VulkanBackend: picks the device, and per trace() uploads the scene, makes
// the pipeline variant it needs (once per variant) and runs the tiles. The
// pieces live in vk_*.cpp.
#include "vulkan/vulkan_backend.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>

#include "util/huge_pages.h"
#include "vulkan/vk_buffers.h"
#include "vulkan/vk_device.h"
#include "vulkan/vk_dispatch.h"
#include "vulkan/vk_instance.h"
#include "vulkan/vk_pipeline.h"
#include "vulkan/vk_scene_buffers.h"

namespace smoothrt {
namespace {

using Clock = std::chrono::steady_clock;

constexpr VkDeviceSize kStagingBytes = VkDeviceSize(32) << 20;
constexpr VkDeviceSize kDummyBytes = 256;  // stands in for any empty array

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The environment variable `name` as an integer from 0 to `max`; nothing when unset.
std::optional<std::uint32_t> env_integer(const char* name, std::uint32_t max) {
  const char* env = std::getenv(name);
  if (env == nullptr || *env == '\0') return std::nullopt;
  char* end = nullptr;
  const unsigned long value = std::strtoul(env, &end, 10);
  if (*end != '\0' || *env == '-' || value > max)
    throw InputError(std::string(name) + "=" + env + ": expected an integer from 0 to " +
                     std::to_string(max));
  return std::uint32_t(value);
}

// options.chunk_shift, else SMOOTHRT_VK_CHUNK_SHIFT, else the device's maximum.
std::uint32_t resolve_chunk_shift(const VulkanBackendOptions& options, const vk::Device& device) {
  const std::uint32_t max_shift = vk::max_chunk_shift(device);
  std::optional<std::uint32_t> shift = options.chunk_shift;
  if (!shift) shift = env_integer("SMOOTHRT_VK_CHUNK_SHIFT", max_shift);
  if (shift && *shift > max_shift)
    throw InputError("Vulkan chunk shift " + std::to_string(*shift) + " exceeds the device's " +
                     std::to_string(max_shift));
  return shift.value_or(max_shift);
}

// options.heap_limit, else SMOOTHRT_VK_HEAP_LIMIT, else no limit of our own.
VkDeviceSize resolve_heap_limit(const VulkanBackendOptions& options) {
  if (options.heap_limit) return *options.heap_limit;
  const char* env = std::getenv("SMOOTHRT_VK_HEAP_LIMIT");
  if (env == nullptr || *env == '\0') return std::numeric_limits<VkDeviceSize>::max();
  char* end = nullptr;
  const unsigned long long value = std::strtoull(env, &end, 10);
  if (*end != '\0' || *env == '-')
    throw InputError("SMOOTHRT_VK_HEAP_LIMIT=" + std::string(env) + ": expected a number of bytes");
  return value;
}

// options' kernel math, the ulps from SMOOTHRT_VK_IMPRECISE unless given.
// Beyond 32 ulp exact_math.glsl's square-root remainders could overflow.
// The exact routines check the device's own result first except on a device
// of type cpu, which runs both sides of every branch anyway (kSpecExactCheck);
// SMOOTHRT_VK_EXACT_CHECK (0 or 1) overrides, so that tests can run either
// path on any device.
vk::KernelMath resolve_kernel_math(const VulkanBackendOptions& options,
                                   const VulkanDeviceInfo& info) {
  constexpr std::uint32_t kMaxImpreciseUlps = 32;
  const std::uint32_t ulps =
      options.imprecise_ulps.value_or(env_integer("SMOOTHRT_VK_IMPRECISE", kMaxImpreciseUlps).value_or(0));
  const std::optional<std::uint32_t> check = env_integer("SMOOTHRT_VK_EXACT_CHECK", 1);
  return {options.exact_math, check ? *check == 1 : info.type != "cpu", ulps};
}

class VulkanBackend final : public TraceBackend {
 public:
  VulkanBackend(std::unique_ptr<vk::Instance> instance, VkPhysicalDevice physical,
                const VulkanDeviceInfo& info, const VulkanBackendOptions& options)
      : instance_(std::move(instance)),
        device_(*instance_, physical, info),
        chunk_shift_(resolve_chunk_shift(options, device_)),
        heap_limit_(resolve_heap_limit(options)),
        math_(resolve_kernel_math(options, info)),
        pipeline_(device_, chunk_shift_, math_),
        dispatcher_(device_, pipeline_, options.tile_size, options.max_tiles_per_batch),
        scene_(device_, chunk_shift_),
        dummy_(device_, kDummyBytes,
               VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
               vk::MemoryUse::kDeviceLocal, "placeholder"),
        dummy_texels_(device_, dummy_.handle(), kDummyBytes) {
    // No pipeline yet: each trace makes (and warms up) the variant its scene
    // needs, so a render compiles the shader once, not once more for a
    // default variant it may not use (a second or so on lavapipe).
  }

  ~VulkanBackend() override { vkDeviceWaitIdle(device_.handle()); }

  std::string name() const override { return "vulkan"; }
  std::string device_name() const override { return device_.name(); }

  VulkanMathReport math_report() const {
    VulkanMathReport report{vk::describe(device_.float_controls()),
                            vk::bit_identity_caveats(device_.float_controls(), math_.exact)};
    if (math_.imprecise_ulps > 0)
      report.bit_identity_caveats.push_back(
          "SMOOTHRT_VK_IMPRECISE=" + std::to_string(math_.imprecise_ulps) +
          ": the device's own division and square root are made off by up to " +
          std::to_string(math_.imprecise_ulps) + " ulp");
    return report;
  }

  // What trace()'s footprint check allows, less the chunk limits (256 M
  // elements per array on lavapipe, past any heap).
  std::optional<std::uint64_t> scene_bytes_limit() const override {
    const VkDeviceSize heap = std::min(vk::device_local_heap_size(device_), heap_limit_);
    const VkDeviceSize own = dispatcher_.device_bytes();
    return heap > own ? heap - own : 0;
  }

  TraceResult trace(const PackedScene& scene, const TraceOptions& options) override {
    const gpu::FrameParams& frame = scene.frame;
    const RowBand band = traced_rows(options, frame.height);
    TraceResult result;
    result.width = frame.width;
    result.height = band.rows();
    result.y0 = band.y0;
    const std::uint64_t samples = gpu::samples_per_pixel(frame.mode, frame.spp);
    result.primary_rays = std::uint64_t(frame.width) * band.rows() * samples;
    if (frame.width == 0 || frame.height == 0) return result;

    vk::check_scene_consistency(scene);
    const vk::SceneFootprint footprint =
        vk::scene_footprint(scene, device_, chunk_shift_, dispatcher_.device_bytes());
    if (!footprint.problem.empty()) throw RuntimeError(footprint.problem);

    const auto upload_start = Clock::now();
    // Staging big enough for the whole upload, up to kStagingBytes (fresh
    // pages are costly to touch the first time).
    const VkDeviceSize staging_bytes =
        std::min(kStagingBytes, vk::align_up(vk::scene_upload_bytes(scene), VkDeviceSize(1) << 20));
    vk::ensure_buffer(staging_, device_, staging_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                      vk::MemoryUse::kUpload, "staging");
    scene_.upload(scene, staging_);
    vk::TraceDescriptors descriptors;
    scene_.fill(descriptors, dummy_texels_.handle());
    dispatcher_.fill(descriptors);
    pipeline_.write(descriptors);
    // A scene in another number of chunks, mode or leaf kinds than before may
    // need a pipeline of its own; compile it now so that trace_ms stays
    // tracing only (a later round's pipeline, made during run(), is taken
    // out of trace_ms below).
    pipeline_.use_variant(scene_.chunk_count(), frame.mode, vk::leaf_kinds(scene));
    dispatcher_.prepare_round(false);
    result.upload_ms = ms_since(upload_start);

    const auto trace_start = Clock::now();
    resize_on_huge_pages(result.pixels, std::size_t(frame.width) * band.rows());
    const vk::TileDispatcher::RunStats run =
        dispatcher_.run(frame.width, band, options.loop_budget.value_or(device_.loop_budget()),
                        options.progress, result.pixels);
    result.dispatch_rounds = run.rounds;
    for (const gpu::PixelOut& p : result.pixels) result.rays += p.rays;
    result.trace_ms = ms_since(trace_start) - run.compile_ms;
    result.upload_ms += run.compile_ms;
    return result;
  }

 private:
  // Declared in dependency order: destroyed in reverse, the device last but one.
  std::unique_ptr<vk::Instance> instance_;
  vk::Device device_;
  std::uint32_t chunk_shift_;
  VkDeviceSize heap_limit_;
  vk::KernelMath math_;
  vk::TracePipeline pipeline_;
  vk::TileDispatcher dispatcher_;
  vk::SceneBuffers scene_;
  vk::Buffer dummy_;
  vk::TexelView dummy_texels_;
  vk::Buffer staging_;
};

}  // namespace

std::optional<VulkanMathReport> vulkan_math_report(const TraceBackend& backend) {
  const auto* vulkan = dynamic_cast<const VulkanBackend*>(&backend);
  if (vulkan == nullptr) return std::nullopt;
  return vulkan->math_report();
}

std::unique_ptr<TraceBackend> create_vulkan_backend(std::optional<std::uint32_t> device_index,
                                                    const VulkanBackendOptions& options) {
  auto instance = std::make_unique<vk::Instance>();
  const std::vector<VkPhysicalDevice> physical = instance->physical_devices();
  if (physical.empty()) throw VulkanUnavailable("Vulkan is not available: no Vulkan devices");
  std::vector<VulkanDeviceInfo> infos;
  for (std::uint32_t i = 0; i < physical.size(); ++i)
    infos.push_back(vk::describe_device(physical[i], i));

  std::uint32_t index = 0;
  if (device_index) {
    if (*device_index >= physical.size())
      throw InputError("--device " + std::to_string(*device_index) + ": there " +
                       (physical.size() == 1 ? "is 1 Vulkan device"
                                             : "are " + std::to_string(physical.size()) +
                                                   " Vulkan devices") +
                       " (see `smoothrt devices`)");
    index = *device_index;
    if (!infos[index].unusable_reason.empty())
      throw RuntimeError("Vulkan device " + std::to_string(index) + " '" + infos[index].name +
                         "' cannot run the tracer: " + infos[index].unusable_reason);
  } else {
    const std::optional<std::uint32_t> best = pick_best_device(infos);
    if (!best) {
      std::string reasons;
      for (const VulkanDeviceInfo& info : infos)
        reasons += (reasons.empty() ? "" : "; ") + std::to_string(info.index) + " '" + info.name +
                   "': " + info.unusable_reason;
      throw VulkanUnavailable("Vulkan is not available: no usable device (" + reasons + ")");
    }
    index = *best;
  }
  return std::make_unique<VulkanBackend>(std::move(instance), physical[index], infos[index],
                                         options);
}

}  // namespace smoothrt
