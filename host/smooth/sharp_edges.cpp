#include "smooth/sharp_edges.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "mesh/mesh_cleanup.h"

namespace smoothrt {
namespace {

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
}

void mark_crease_tags(const PolyMesh& mesh, const HalfEdgeMesh& topo,
                      std::vector<std::uint8_t>& sharp, MeshDiagnostics& diag) {
  if (mesh.creases.empty()) return;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_of;
  edge_of.reserve(topo.edge_vertices.size());
  for (std::uint32_t e = 0; e < topo.edge_vertices.size(); ++e)
    edge_of.emplace(pair_key(topo.edge_vertices[e][0], topo.edge_vertices[e][1]), e);
  for (const CreaseTag& c : mesh.creases) {
    const auto it = edge_of.find(pair_key(c.vertices[0], c.vertices[1]));
    if (it != edge_of.end()) {
      sharp[it->second] = 1;
    } else if (diag.unmatched_creases++ == 0) {
      diag.first_unmatched_crease_line = c.line;
    }
  }
}

}  // namespace

std::vector<std::uint8_t> find_sharp_edges(const PolyMesh& mesh, const HalfEdgeMesh& topo,
                                           const SharpEdgeOptions& options,
                                           MeshDiagnostics& diag) {
  std::vector<std::uint8_t> sharp(topo.edge_vertices.size(), 0);
  mark_crease_tags(mesh, topo, sharp, diag);

  const bool by_groups = options.smoothing_groups;
  const bool by_angle = options.crease_angle_degrees.has_value();
  std::vector<glm::dvec3> face_normal;
  double min_cos = 1.0;
  if (by_angle) {
    face_normal.resize(mesh.face_count());
    for (std::size_t f = 0; f < mesh.face_count(); ++f)
      face_normal[f] = polygon_normal(mesh, f) * double(topo.face_orientation[f]);
    min_cos = std::cos(*options.crease_angle_degrees * (std::numbers::pi / 180.0));
  }
  // Every other face on an edge against the edge's first one.
  std::vector<std::uint32_t> first_face(topo.edge_vertices.size(), kNoHalfEdge);
  for (const HalfEdge& he : topo.half_edges) {
    std::uint32_t& first = first_face[he.edge];
    if (first == kNoHalfEdge) {
      first = he.face;
      continue;
    }
    const std::uint32_t ga = mesh.smoothing_group(first), gb = mesh.smoothing_group(he.face);
    if (by_groups && (ga != gb || ga == kSmoothingOff)) sharp[he.edge] = 1;
    if (by_angle && glm::dot(face_normal[first], face_normal[he.face]) < min_cos)
      sharp[he.edge] = 1;
  }
  for (std::size_t e = 0; e < sharp.size(); ++e) {
    if (topo.edge_face_count[e] < 2) sharp[e] = 0;  // a tagged boundary stays a boundary
    diag.sharp_edges += sharp[e];
  }
  return sharp;
}

}  // namespace smoothrt
