#include "vulkan/vk_dispatch.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace smoothrt::vk {
namespace {

using Clock = std::chrono::steady_clock;

// Batches grow while they finish quickly and shrink when they run long, so
// the progress bar moves and no submission runs for more than a fraction of
// a second, whatever the device's speed.
constexpr double kGrowBelowMs = 30.0;
constexpr double kShrinkAboveMs = 250.0;
constexpr double kProgressEveryMs = 100.0;
// StatusBlock of trace.comp: unfinished and broken pixel counts.
constexpr VkDeviceSize kStatusBytes = 2 * sizeof(std::uint32_t);

// trace.comp stores the pixel and state slots as 16-byte words
// (trace_pixel_words.glsl), in these structs' layout.
static_assert(sizeof(gpu::PixelOut) == kPixelOutWords * kTexelBytes);
static_assert(sizeof(gpu::PixelState) == kPixelStateWords * kTexelBytes);
static_assert(offsetof(gpu::PixelState, phase) == kStatePhaseWord * kTexelBytes + 12);

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void memory_barrier(VkCommandBuffer commands, VkPipelineStageFlags src_stage,
                    VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                    VkAccessFlags dst_access) {
  VkMemoryBarrier barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                          .srcAccessMask = src_access,
                          .dstAccessMask = dst_access};
  vkCmdPipelineBarrier(commands, src_stage, dst_stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace

TileDispatcher::TileDispatcher(const Device& device, TracePipeline& pipeline,
                               std::uint32_t tile_size, std::uint32_t max_tiles_per_batch)
    : device_(device),
      pipeline_(pipeline),
      tile_size_(tile_size),
      slots_(std::max<std::uint32_t>(max_tiles_per_batch, 1)) {
  const VkPhysicalDeviceLimits& limits = device.limits();
  const VkDeviceSize slot_pixels = VkDeviceSize(tile_size) * tile_size;
  const std::uint32_t groups = (tile_size + gpu::kWorkgroupSizeX - 1) / gpu::kWorkgroupSizeX;
  if (tile_size == 0 || slot_pixels * sizeof(gpu::PixelOut) > limits.maxStorageBufferRange ||
      groups > limits.maxComputeWorkGroupCount[0] || groups > limits.maxComputeWorkGroupCount[1])
    throw InputError("Vulkan tile size " + std::to_string(tile_size) +
                     " does not suit device '" + device.name() + "'");
  const VkDeviceSize align = std::max<VkDeviceSize>(limits.minStorageBufferOffsetAlignment, 1);
  pixel_stride_ = align_up(slot_pixels * sizeof(gpu::PixelOut), align);
  state_stride_ = align_up(slot_pixels * sizeof(gpu::PixelState), align);
  if (slot_pixels * sizeof(gpu::PixelState) > limits.maxStorageBufferRange)
    throw InputError("Vulkan tile size " + std::to_string(tile_size) +
                     " needs more pixel state than one binding of device '" + device.name() +
                     "' holds");

  const VkBufferUsageFlags out = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  pixels_ = Buffer(device, pixel_stride_ * slots_, out, MemoryUse::kDeviceLocal, "pixel output");
  states_ = Buffer(device, state_stride_ * slots_, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                   MemoryUse::kDeviceLocal, "pixel states");
  // Cleared by vkCmdFillBuffer before each round, hence TRANSFER_DST too.
  status_ = Buffer(device, kStatusBytes, out | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                   MemoryUse::kDeviceLocal, "dispatch status");
  pixels_readback_ = Buffer(device, pixels_.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            MemoryUse::kReadback, "pixel readback");
  status_readback_ = Buffer(device, kStatusBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            MemoryUse::kReadback, "status readback");
}

void TileDispatcher::fill(TraceDescriptors& descriptors) const {
  const VkDeviceSize slot_pixels = VkDeviceSize(tile_size_) * tile_size_;
  descriptors.pixels = {pixels_.handle(), slot_pixels * sizeof(gpu::PixelOut)};
  descriptors.states = {states_.handle(), slot_pixels * sizeof(gpu::PixelState)};
  descriptors.status = {status_.handle(), kStatusBytes};
}

VkDeviceSize TileDispatcher::device_bytes() const {
  return pixels_.size() + states_.size() + status_.size();
}

void TileDispatcher::record_tile(VkCommandBuffer commands, const gpu::TileParams& tile,
                                 std::uint32_t slot) const {
  pipeline_.bind_set(commands, std::uint32_t(slot * pixel_stride_),
                     std::uint32_t(slot * state_stride_));
  vkCmdPushConstants(commands, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                     sizeof(gpu::TileParams), &tile);
  vkCmdDispatch(commands, (tile.width + gpu::kWorkgroupSizeX - 1) / gpu::kWorkgroupSizeX,
                (tile.height + gpu::kWorkgroupSizeY - 1) / gpu::kWorkgroupSizeY, 1);
}

bool TileDispatcher::prepare_round(bool resume_round) {
  if (!pipeline_.prepare_round(resume_round)) return false;
  device_.submit_and_wait([&](VkCommandBuffer commands) {
    pipeline_.bind_pipeline(commands, resume_round);
    pipeline_.bind_set(commands, 0, 0);
    const gpu::TileParams empty{0, 0, 0, 0, 0, 0, 0, 0};  // every invocation returns at once
    vkCmdPushConstants(commands, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       sizeof(gpu::TileParams), &empty);
    vkCmdDispatch(commands, 1, 1, 1);
  });
  return true;
}

TileDispatcher::RunStats TileDispatcher::run(std::uint32_t width, RowBand band, int loop_budget,
                                             const std::function<void(double)>& progress,
                                             std::vector<gpu::PixelOut>& pixels) {
  std::vector<gpu::TileParams> tiles;
  for (std::uint32_t y0 = band.y0; y0 < band.y1; y0 += tile_size_)
    for (std::uint32_t x0 = 0; x0 < width; x0 += tile_size_)
      tiles.push_back({x0, y0, std::min(tile_size_, width - x0), std::min(tile_size_, band.y1 - y0),
                       std::max(loop_budget, 1), 0, 0, 0});

  RunStats stats;
  std::uint32_t batch = 1;
  auto last_progress = Clock::now();
  for (std::size_t next = 0; next < tiles.size();) {
    const std::uint32_t count = std::uint32_t(std::min<std::size_t>({batch, slots_, tiles.size() - next}));
    auto start = Clock::now();
    // Rounds: the first starts every pixel, each later one resumes the
    // pixels still unfinished, until the status counts none.
    for (std::uint32_t round = 0;; ++round) {
      if (round == 1) {
        // The first resume of the trace (or of this variant) compiles its
        // pipeline: not tracing, and not this batch's time either.
        const auto compile_start = Clock::now();
        if (prepare_round(true)) {
          stats.compile_ms += ms_since(compile_start);
          start += Clock::now() - compile_start;
        }
      }
      device_.submit_and_wait([&](VkCommandBuffer commands) {
        vkCmdFillBuffer(commands, status_.handle(), 0, kStatusBytes, 0);
        // The slots were last written by a shader and read by a copy; the
        // status was just cleared.
        memory_barrier(commands,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
        pipeline_.bind_pipeline(commands, round > 0);
        for (std::uint32_t slot = 0; slot < count; ++slot) record_tile(commands, tiles[next + slot], slot);
        memory_barrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
        const VkBufferCopy pixel_copy{0, 0, pixel_stride_ * count};
        const VkBufferCopy status_copy{0, 0, kStatusBytes};
        vkCmdCopyBuffer(commands, pixels_.handle(), pixels_readback_.handle(), 1, &pixel_copy);
        vkCmdCopyBuffer(commands, status_.handle(), status_readback_.handle(), 1, &status_copy);
        memory_barrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
      });
      const auto* status = static_cast<const std::uint32_t*>(status_readback_.mapped());
      if (status[1] != 0)
        throw RuntimeError("Vulkan device '" + device_.name() + "' stopped the loops of " +
                           std::to_string(status[1]) +
                           " pixels early (a driver limit on loop iterations?): the image "
                           "would be wrong. Render with --backend cpu");
      if (status[0] == 0) {
        stats.rounds = std::max(stats.rounds, round + 1);
        break;
      }
    }
    const double elapsed = ms_since(start);

    // Scatter each slot's rows into the image.
    for (std::uint32_t slot = 0; slot < count; ++slot) {
      const gpu::TileParams& tile = tiles[next + slot];
      const auto* src = reinterpret_cast<const gpu::PixelOut*>(
          static_cast<const unsigned char*>(pixels_readback_.mapped()) + slot * pixel_stride_);
      for (std::uint32_t y = 0; y < tile.height; ++y)
        std::memcpy(&pixels[std::size_t(tile.y0 - band.y0 + y) * width + tile.x0], src + y * tile.width,
                    tile.width * sizeof(gpu::PixelOut));
    }
    next += count;

    if (elapsed < kGrowBelowMs && batch < slots_) batch *= 2;
    if (elapsed > kShrinkAboveMs && batch > 1) batch /= 2;
    if (progress && ms_since(last_progress) >= kProgressEveryMs) {
      progress(double(next) / double(tiles.size()));
      last_progress = Clock::now();
    }
  }
  if (progress) progress(1.0);
  return stats;
}

}  // namespace smoothrt::vk
