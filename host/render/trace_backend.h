// What a backend does: trace a packed scene into one PixelOut per pixel.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/packed_scene.h"
#include "render/tiling.h"

namespace smoothrt {

struct TraceOptions {
  unsigned threads = 0;          // CPU only; 0 = all cores
  std::uint32_t tile_size = 32;  // pixels per tile side; any value gives the same bytes
  // Called with the finished fraction (0..1) from the calling thread, at most
  // a few times a second; may be empty.
  std::function<void(double)> progress;
  // Loop iterations a pixel runs before the kernel stops and resumes it
  // (render_pixel.glsl). Any value gives the same bytes; unset: unlimited on
  // the CPU, the device's budget on Vulkan. Tests set it small.
  std::optional<int> loop_budget;
  // Only these rows of the frame (render --tile); every row when unset. A
  // pixel's bytes do not depend on which rows are traced with it.
  std::optional<RowBand> rows;
};

struct TraceResult {
  std::uint32_t width = 0, height = 0;  // of the rows traced: the frame's, or a band's
  std::uint32_t y0 = 0;                // the frame row of the first row held
  std::vector<gpu::PixelOut> pixels;   // row-major, row 0 the top
  std::uint64_t rays = 0;             // every ray traced: primary, shadow and mirror
  std::uint32_t dispatch_rounds = 0;  // Vulkan: most rounds any batch of tiles needed
  std::uint64_t primary_rays = 0;
  double upload_ms = 0.0;             // 0 on the CPU
  double trace_ms = 0.0;
};

// The rows `options` asks for of a frame `height` rows tall.
inline RowBand traced_rows(const TraceOptions& options, std::uint32_t height) {
  return options.rows.value_or(RowBand{0, height});
}

class TraceBackend {
 public:
  virtual ~TraceBackend() = default;
  virtual std::string name() const = 0;         // "cpu" or "vulkan"
  virtual std::string device_name() const = 0;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  virtual TraceResult trace(const PackedScene& scene, const TraceOptions& options) = 0;
  // The most bytes of scene buffers (estimate_scene_bytes) this backend can
  // hold, or nothing where it sets no limit of its own (the CPU reference reads
  // host memory, which build_scene checks).
  virtual std::optional<std::uint64_t> scene_bytes_limit() const { return std::nullopt; }
};

}  // namespace smoothrt
