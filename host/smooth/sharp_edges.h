// Which input edges are sharp (SPEC section 8): OpenSubdiv crease tags, OBJ
// smoothing groups and a crease angle, each on its own or together.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/half_edge.h"
#include "mesh/poly_mesh.h"
#include "smooth/smoothing_options.h"

namespace smoothrt {

// One flag per undirected edge of `topology` (the input mesh's own), 1 where
//  - a crease tag names the edge's two vertices;
//  - with options.smoothing_groups, two faces on the edge are in different
//    smoothing groups, or one of them has smoothing off;
//  - with a crease angle, two faces on it meet at a dihedral angle above it
//    (the angle between their oriented unit normals).
// Boundary edges are not marked: a boundary has one side only. Counts the
// sharp edges, and the tags that name no edge, in `diagnostics`.
std::vector<std::uint8_t> find_sharp_edges(const PolyMesh& mesh, const HalfEdgeMesh& topology,
                                           const SharpEdgeOptions& options,
                                           MeshDiagnostics& diagnostics);

}  // namespace smoothrt
