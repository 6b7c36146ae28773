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
  std::optional<bool> ordered_bvh;  // SceneOverrides::ordered_bvh; default: as pack_geometry picks
};

// BVH nodes per triangle the builder makes (leaves of two on average): 1.00 on
// a regular quad grid, 1.06 to 1.13 on the pawn and the bunnies at levels 8 and
// 24. The estimate errs high; the backend's exact check after packing stays.
inline constexpr double kBvhNodesPerTriangleEstimate = 1.15;

// Bytes of the PackedScene's arrays and FrameParams (what the Vulkan backend
// uploads) for a scene of these counts.
std::uint64_t estimate_scene_bytes(const SceneCounts& counts);

}  // namespace smoothrt
