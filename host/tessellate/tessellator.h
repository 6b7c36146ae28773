// Uniform tessellation of the smooth surface (SPEC section 3).
#pragma once

#include <cstdint>

#include "mesh/half_edge.h"
#include "mesh/poly_mesh.h"
#include "smooth/smooth_surface.h"
#include "tessellate/tri_mesh.h"

namespace smoothrt {

// Samples every quad patch at (i/L, j/L) and every triangle patch at the
// barycentric lattice (i/L, j/L, 1 - i/L - j/L). Vertices are written in three
// blocks: the corners (input vertex order), L-1 per edge (edge id order,
// computed from the edge curve alone so neighbours meet exactly), then each
// patch's interior. Triangles come patch by patch in input face order.
// Normals share their vertex's index, except where they cannot
// (normal_indices is then filled): along sharp edges the second side's
// normals follow the vertices, one block of L-1 per side edge and one per
// further corner normal, in the order the patches first need them; with
// `geometric` normals every patch writes its own, lattice point by lattice
// point, in the order of its vertices.
TriMesh tessellate(const SmoothSurface& surface, std::uint32_t level,
                   NormalsMode normals = NormalsMode::Interpolated);

// The input polygons as they are, with face normals: triangles unchanged,
// quads split along the corner 0 -> 2 diagonal, n-gons split inside their
// outline as triangulate_polygon says. The level does not apply.
TriMesh tessellate_flat(const PolyMesh& mesh, const HalfEdgeMesh& input_topology);

// The face of `surface`'s input mesh that each triangle of
// tessellate(surface, level) comes from (PatchMesh::source_face, patch by
// patch), and the same for tessellate_flat(mesh).
std::vector<std::uint32_t> triangle_source_faces(const SmoothSurface& surface, std::uint32_t level);
std::vector<std::uint32_t> triangle_source_faces_flat(const PolyMesh& mesh);

// Number of triangles `tessellate` will produce, without producing them (for
// limits and progress).
std::uint64_t predicted_triangle_count(const PolyMesh& mesh, SmoothingMode mode,
                                       std::uint32_t level);

}  // namespace smoothrt
