// What a scene's buffers will take, from counts known before any smoothing
// or tessellation, so that a scene too big for the device is refused (or sent
// to the CPU reference) before the work rather than after it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace smoothrt {

struct SceneCounts {
  std::uint64_t triangles = 0;  // every object's predicted triangles and the floor's
  std::size_t materials = 1;
  std::size_t lights = 1;
  std::uint32_t samples = 1;        // samples per pixel
  std::uint32_t bvh_width = 4;      // SceneOverrides::bvh_width
};

// BVH nodes per triangle the builder makes (leaves of one or two triangles
// on average), for 4-wide and binary trees: 0.27 and about 0.55 on the
// bunnies at levels 8 to 22, 0.31 and 0.58 on a regular quad grid. The estimate errs
// high; the backend's exact check after packing stays.
inline constexpr double kWideNodesPerTriangleEstimate = 0.33;
inline constexpr double kBinaryNodesPerTriangleEstimate = 0.6;

// Bytes of the PackedScene's arrays and FrameParams (what the Vulkan backend
// uploads) for a scene of these counts.
std::uint64_t estimate_scene_bytes(const SceneCounts& counts);

}  // namespace smoothrt
