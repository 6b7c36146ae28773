#include "smooth/smooth_surface.h"

#include <unordered_set>
#include <utility>

#include "smooth/sharp_edges.h"
#include "smooth/vertex_normals.h"

namespace smoothrt {

HalfEdgeMesh analyse_input_topology(const PolyMesh& mesh, MeshDiagnostics& diagnostics) {
  HalfEdgeMesh topo = build_half_edge_mesh(mesh.face_offsets, mesh.face_vertices);
  diagnostics.boundary_edges = topo.boundary_edges;
  diagnostics.nonmanifold_edges = topo.nonmanifold_edges;
  diagnostics.inconsistent_edges = topo.inconsistent_edges;
  return topo;
}

namespace {

// The input's sharp edges on the patches' own edges, where splitting faces
// gave the patches a topology of their own: the outline edges keep their
// flags, the new diagonals and spokes are smooth.
std::vector<std::uint8_t> sharp_patch_edges(const HalfEdgeMesh& input_topology,
                                            const std::vector<std::uint8_t>& input_sharp,
                                            const HalfEdgeMesh& patch_topology) {
  std::unordered_set<std::uint64_t> sharp_pairs;
  for (std::size_t e = 0; e < input_sharp.size(); ++e)
    if (input_sharp[e])
      sharp_pairs.insert(std::uint64_t(input_topology.edge_vertices[e][0]) << 32 |
                         input_topology.edge_vertices[e][1]);
  std::vector<std::uint8_t> sharp(patch_topology.edge_vertices.size(), 0);
  if (sharp_pairs.empty()) return sharp;
  for (std::size_t e = 0; e < sharp.size(); ++e)
    sharp[e] = sharp_pairs.count(std::uint64_t(patch_topology.edge_vertices[e][0]) << 32 |
                                 patch_topology.edge_vertices[e][1]);
  return sharp;
}

}  // namespace

SmoothSurface build_smooth_surface(const PolyMesh& mesh, HalfEdgeMesh input_topology,
                                   const SmoothOptions& options, MeshDiagnostics* diagnostics) {
  SmoothSurface s;
  MeshDiagnostics ignored;
  std::vector<std::uint8_t> input_sharp = find_sharp_edges(
      mesh, input_topology, options.sharp, diagnostics ? *diagnostics : ignored);
  const CornerNormals normals =
      corner_normals(mesh, input_topology, input_sharp, options.weighting);
  s.patches = build_patch_mesh(mesh, normals, input_topology.face_orientation, options.mode);
  // Without n-gons (or quads split for pn) the patches are the input faces,
  // whose connectivity is already built: the same function of the same
  // arrays, so it is taken over rather than built again.
  const bool same_faces = s.patches.face_offsets == mesh.face_offsets &&
                          s.patches.face_vertices == mesh.face_vertices;
  if (same_faces) {
    s.topology = std::move(input_topology);
    s.sharp = std::move(input_sharp);
  } else {
    s.topology = build_half_edge_mesh(s.patches.face_offsets, s.patches.face_vertices);
    s.sharp = sharp_patch_edges(input_topology, input_sharp, s.topology);
  }
  s.smart_edges = build_smart_edges(s.patches, s.topology);
  s.curves = build_edge_curves(s.patches, s.topology, s.smart_edges, s.sharp,
                               options.tangent_scale);
  s.nets = build_control_nets(s.patches, s.topology, s.smart_edges, s.curves,
                              options.tangent_scale);
  return s;
}

}  // namespace smoothrt
