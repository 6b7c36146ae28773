#include "smooth/smooth_surface.h"

#include <utility>

#include "smooth/vertex_normals.h"

namespace smoothrt {

HalfEdgeMesh analyse_input_topology(const PolyMesh& mesh, MeshDiagnostics& diagnostics) {
  HalfEdgeMesh topo = build_half_edge_mesh(mesh.face_offsets, mesh.face_vertices);
  diagnostics.boundary_edges = topo.boundary_edges;
  diagnostics.nonmanifold_edges = topo.nonmanifold_edges;
  diagnostics.inconsistent_edges = topo.inconsistent_edges;
  return topo;
}

SmoothSurface build_smooth_surface(const PolyMesh& mesh, HalfEdgeMesh input_topology,
                                   const SmoothOptions& options) {
  SmoothSurface s;
  const auto normals =
      blended_vertex_normals(mesh, input_topology.face_orientation, options.weighting);
  s.patches = build_patch_mesh(mesh, normals, input_topology.face_orientation, options.mode);
  // Without n-gons (or quads split for pn) the patches are the input faces,
  // whose connectivity is already built: the same function of the same
  // arrays, so it is taken over rather than built again.
  const bool same_faces = s.patches.face_offsets == mesh.face_offsets &&
                          s.patches.face_vertices == mesh.face_vertices;
  s.topology = same_faces
                   ? std::move(input_topology)
                   : build_half_edge_mesh(s.patches.face_offsets, s.patches.face_vertices);
  s.smart_edges = build_smart_edges(s.patches, s.topology);
  s.curves = build_edge_curves(s.patches, s.topology, s.smart_edges, options.tangent_scale);
  s.nets = build_control_nets(s.patches, s.topology, s.smart_edges, s.curves,
                              options.tangent_scale);
  return s;
}

}  // namespace smoothrt
