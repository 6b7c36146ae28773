#include "scene/mesh_info.h"

#include <cstdio>
#include <sstream>

#include "mesh/mesh_import.h"
#include "scene/scene_size_estimate.h"
#include "smooth/smooth_surface.h"
#include "tessellate/tessellator.h"
#include "util/input_file.h"

namespace smoothrt {
namespace {

LevelCost level_cost(const PolyMesh& mesh, SmoothingMode mode, std::uint32_t level) {
  LevelCost cost;
  cost.level = level;
  cost.triangles = predicted_triangle_count(mesh, mode, level);
  cost.host_bytes = cost.triangles * kBytesPerTriangleEstimate;
  SceneCounts counts;  // a bare mesh: one material, the default light, 1 spp
  counts.triangles = cost.triangles;
  cost.device_bytes = estimate_scene_bytes(counts);
  return cost;
}

std::string mib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
  return text;
}

std::string vec(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", double(v.x), double(v.y), double(v.z));
  return text;
}

nlohmann::json cost_json(const LevelCost& c) {
  return {{"level", c.level},
          {"triangles", c.triangles},
          {"host_bytes", c.host_bytes},
          {"device_bytes", c.device_bytes}};
}

}  // namespace

MeshInfo mesh_info(const std::string& path, const SurfaceOptions& options) {
  MeshInfo info;
  info.path = path;
  info.format = mesh_extension(path).substr(mesh_extension(path).empty() ? 0 : 1);
  LoadedMesh loaded = load_mesh(path, CleanupOptions{options.weld, options.keep_duplicates});
  const PolyMesh& mesh = loaded.mesh;
  info.diagnostics = loaded.diagnostics;
  const HalfEdgeMesh topology = analyse_input_topology(mesh, info.diagnostics);
  info.vertices = mesh.positions.size();
  info.faces = mesh.face_count();
  info.edges = topology.edge_vertices.size();
  for (std::uint32_t v : mesh.face_vertices) info.bounds.grow(mesh.positions[v]);
  if (info.format == "obj") info.tags = count_obj_tags(read_input_file(path));
  info.mode = options.smooth.mode;
  for (std::uint32_t level : kInfoLevels) info.levels.push_back(level_cost(mesh, info.mode, level));
  info.render = level_cost(mesh, info.mode, options.level);
  return info;
}

std::string format_mesh_info(const MeshInfo& info) {
  const MeshDiagnostics& d = info.diagnostics;
  std::ostringstream out;
  out << info.path << " (" << info.format << ")\n";
  out << "  vertices          " << info.vertices << " (" << d.welded_vertices << " welded, "
      << d.unreferenced_vertices << " unreferenced)\n";
  out << "  faces             " << info.faces << ": " << d.triangles << " triangles, " << d.quads
      << " quads, " << d.ngons << " n-gons (dropped: " << d.degenerate_faces_dropped
      << " degenerate, " << d.duplicate_faces_dropped << " duplicate)\n";
  out << "  edges             " << info.edges << ": " << d.boundary_edges << " boundary, "
      << d.nonmanifold_edges << " non-manifold, " << d.inconsistent_edges
      << " between inconsistently oriented faces\n";
  if (info.tags) {
    const ObjTagCounts& t = *info.tags;
    out << "  smoothing groups  " << t.smoothing_groups << " (" << t.smoothing_statements
        << " 's' lines, " << t.smoothing_off << " off)\n";
    out << "  crease tags       " << t.crease_tags << " (" << t.crease_edges << " edges)\n";
  } else {
    out << "  smoothing groups  none (only OBJ has them)\n";
    out << "  crease tags       none (only OBJ has them)\n";
  }
  out << "  bounding box      min " << vec(info.bounds.lo) << ", max " << vec(info.bounds.hi)
      << ", size " << vec(info.bounds.extent()) << "\n";
  out << "  smoothing         " << to_string(info.mode) << "\n";
  char row[128];
  std::snprintf(row, sizeof row, "  %5s %14s %14s %14s\n", "level", "triangles", "host memory",
                "device memory");
  out << row;
  for (const LevelCost& c : info.levels) {
    std::snprintf(row, sizeof row, "  %5u %14llu %14s %14s\n", c.level,
                  static_cast<unsigned long long>(c.triangles), mib(c.host_bytes).c_str(),
                  mib(c.device_bytes).c_str());
    out << row;
  }
  out << "  render at level " << info.render.level << ": " << info.render.triangles
      << " triangles, about " << mib(info.render.host_bytes) << " of host memory and "
      << mib(info.render.device_bytes) << " of Vulkan device memory\n";
  return out.str();
}

nlohmann::json mesh_info_json(const MeshInfo& info) {
  const MeshDiagnostics& d = info.diagnostics;
  nlohmann::json j;
  j["file"] = info.path;
  j["format"] = info.format;
  j["vertices"] = info.vertices;
  j["welded_vertices"] = d.welded_vertices;
  j["unreferenced_vertices"] = d.unreferenced_vertices;
  j["faces"] = {{"total", info.faces},
                {"triangles", d.triangles},
                {"quads", d.quads},
                {"ngons", d.ngons},
                {"degenerate_dropped", d.degenerate_faces_dropped},
                {"duplicate_dropped", d.duplicate_faces_dropped}};
  j["edges"] = {{"total", info.edges},
                {"boundary", d.boundary_edges},
                {"nonmanifold", d.nonmanifold_edges},
                {"inconsistent", d.inconsistent_edges}};
  if (info.tags) {
    j["smoothing_groups"] = {{"groups", info.tags->smoothing_groups},
                             {"statements", info.tags->smoothing_statements},
                             {"off", info.tags->smoothing_off}};
    j["crease_tags"] = {{"tags", info.tags->crease_tags}, {"edges", info.tags->crease_edges}};
  } else {
    j["smoothing_groups"] = nullptr;
    j["crease_tags"] = nullptr;
  }
  auto arr = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  j["bounds"] = {{"min", arr(info.bounds.lo)},
                 {"max", arr(info.bounds.hi)},
                 {"size", arr(info.bounds.extent())}};
  j["smoothing"] = to_string(info.mode);
  j["levels"] = nlohmann::json::array();
  for (const LevelCost& c : info.levels) j["levels"].push_back(cost_json(c));
  j["render"] = cost_json(info.render);
  return j;
}

}  // namespace smoothrt
