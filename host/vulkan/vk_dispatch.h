// Tiled dispatch: one dispatch per tile of the image, several tiles per
// submission with a fence each, every tile writing its own slot of the output
// buffers, which are copied back and scattered into the image per batch. A
// batch is dispatched again, resuming each pixel's saved state, until no
// pixel is left unfinished (kernel/render_pixel.glsl says why).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gpu_layout/gpu_layout.h"
#include "render/tiling.h"
#include "vulkan/vk_buffers.h"
#include "vulkan/vk_pipeline.h"

namespace smoothrt::vk {

class TileDispatcher {
 public:
  // Throws InputError when the tile size does not suit the device.
  TileDispatcher(const Device& device, TracePipeline& pipeline, std::uint32_t tile_size,
                 std::uint32_t max_tiles_per_batch);

  // The output bindings (one slot's range; the offset is dynamic).
  void fill(TraceDescriptors& descriptors) const;
  // Device memory of the output and readback buffers.
  VkDeviceSize device_bytes() const;

  // Makes the pipeline variant's pipeline for the first round or the later
  // ones if it is new, with one dispatch that writes nothing so the driver's
  // shader compile is over; returns whether it did.
  bool prepare_round(bool resume_round);

  // What run() did besides tracing.
  struct RunStats {
    std::uint32_t rounds = 0;  // the most dispatch rounds a batch needed
    double compile_ms = 0.0;   // making the later rounds' pipeline, if a pixel resumed
  };
  // Traces every tile of rows `band` of an image `width` wide into `pixels`
  // (row-major, the band's first row first, already sized), each pixel
  // running at most `loop_budget` loop iterations per dispatch. The first
  // round's pipeline must be prepared. Throws RuntimeError when the device
  // broke a pixel's loops.
  RunStats run(std::uint32_t width, RowBand band, int loop_budget,
               const std::function<void(double)>& progress, std::vector<gpu::PixelOut>& pixels);

 private:
  void record_tile(VkCommandBuffer commands, const gpu::TileParams& tile,
                   std::uint32_t slot) const;

  const Device& device_;
  TracePipeline& pipeline_;  // prepare_round makes a round's pipeline
  std::uint32_t tile_size_, slots_;
  VkDeviceSize pixel_stride_, state_stride_;  // bytes per slot, aligned for dynamic offsets
  Buffer pixels_, states_, status_, pixels_readback_, status_readback_;
};

}  // namespace smoothrt::vk
