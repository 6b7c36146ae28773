// Repairs applied to every loaded mesh before smoothing.
#pragma once

#include "mesh/poly_mesh.h"

namespace smoothrt {

struct CleanupOptions {
  bool weld = true;              // merge vertices at exactly the same position
  bool keep_duplicates = false;  // keep faces with the same corners as an earlier face
};

// Welds vertices at exactly equal positions (when `weld`), removes repeated
// consecutive indices inside a face, drops faces that are left with fewer than
// three distinct vertices or with zero area (recording why the first one
// went), drops exact duplicates (unless `keep_duplicates`: the same cycle of
// vertex indices as an earlier face, from any starting corner, in either
// direction), and counts unreferenced vertices, the face kinds and the
// n-gons whose outline crosses itself. Vertex indices stay those of the file
// unless welded; the first of a set of duplicates is the one kept.
// `kept_faces`, when given, receives the index in the input of every face
// kept, in order (the library API's per-triangle face ids).
void clean_mesh(PolyMesh& mesh, const CleanupOptions& options, MeshDiagnostics& diagnostics,
                std::vector<std::uint32_t>* kept_faces = nullptr);

// Unit normal of a polygon: cross product of the diagonals for a quad (robust
// for non-planar quads, METHOD.md), of two edges for a triangle, Newell's
// method for an n-gon. Returns the unnormalised vector through `raw`.
glm::dvec3 polygon_normal(const PolyMesh& mesh, std::size_t face, glm::dvec3* raw = nullptr);

}  // namespace smoothrt
