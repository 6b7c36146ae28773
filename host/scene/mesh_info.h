// What `smoothrt info MESH` reports: the mesh as loaded (after the repairs
// every render applies), its edges, its OBJ sharpness statements, and what
// each tessellation level would cost.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bvh/aabb.h"
#include "mesh/obj_tag_count.h"
#include "mesh/poly_mesh.h"
#include "tessellate/surface_pipeline.h"

namespace smoothrt {

struct LevelCost {
  std::uint32_t level = 0;
  std::uint64_t triangles = 0;
  std::uint64_t host_bytes = 0;    // the peak of loading to tracing (kBytesPerTriangleEstimate)
  std::uint64_t device_bytes = 0;  // the scene buffers a Vulkan device holds (estimate_scene_bytes)
};

struct MeshInfo {
  std::string path, format;  // format: the extension without the dot
  std::size_t vertices = 0;  // after welding; unreferenced ones included
  std::size_t faces = 0;
  std::size_t edges = 0;
  MeshDiagnostics diagnostics;       // face kinds, edge counts, repairs
  std::optional<ObjTagCounts> tags;  // OBJ only
  Aabb bounds;                       // of the vertices the faces use
  SmoothingMode mode = SmoothingMode::Auto;
  std::vector<LevelCost> levels;  // 1, 2, 4, ..., 64
  LevelCost render;               // at options.level: what `render` would need
};

inline constexpr std::uint32_t kInfoLevels[] = {1, 2, 4, 8, 16, 32, 64};

// Loads `path` as `render` would (options.weld, keep_duplicates) and counts.
// Throws InputError as loading does.
MeshInfo mesh_info(const std::string& path, const SurfaceOptions& options);

std::string format_mesh_info(const MeshInfo& info);
nlohmann::json mesh_info_json(const MeshInfo& info);

}  // namespace smoothrt
