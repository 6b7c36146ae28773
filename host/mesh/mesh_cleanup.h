// Repairs applied to every loaded mesh before smoothing.
#pragma once

#include "mesh/poly_mesh.h"

namespace smoothrt {

// Welds vertices at exactly equal positions (when `weld`), removes repeated
// consecutive indices inside a face, drops faces that are left with fewer than
// three distinct vertices or with zero area, and counts unreferenced vertices
// and the face kinds. Vertex indices stay those of the file unless welded.
void clean_mesh(PolyMesh& mesh, bool weld, MeshDiagnostics& diagnostics);

// Unit normal of a polygon: cross product of the diagonals for a quad (robust
// for non-planar quads, METHOD.md), of two edges for a triangle, Newell's
// method for an n-gon. Returns the unnormalised vector through `raw`.
glm::dvec3 polygon_normal(const PolyMesh& mesh, std::size_t face, glm::dvec3* raw = nullptr);

}  // namespace smoothrt
