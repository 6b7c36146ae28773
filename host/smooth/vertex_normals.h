// Blended vertex normals: the paper's step 1 of section 3.1.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/half_edge.h"
#include "mesh/poly_mesh.h"
#include "smooth/smoothing_options.h"

namespace smoothrt {

// N(v) = normalize(sum of w_f * n_f) over the faces f around v, n_f the unit
// face normal (diagonal cross product for quads) times the face's orientation
// sign, w_f = 1 (uniform, the paper's), the face area (area) or the corner
// angle at v (angle). A vertex whose sum cancels takes its first face's normal.
std::vector<glm::dvec3> blended_vertex_normals(const PolyMesh& mesh,
                                               const std::vector<std::int8_t>& face_orientation,
                                               NormalWeighting weighting);

// Normals per face corner where sharp edges split the faces around a vertex
// into wedges (the faces reached from one another across smooth edges): each
// wedge gets the blended normal of its own faces, by the same rule as above.
// A vertex without a sharp edge is one wedge, whatever its connectivity, so
// without sharp edges every corner gets blended_vertex_normals exactly.
struct CornerNormals {
  std::vector<glm::dvec3> normals;  // by normal id; id v is vertex v's first wedge
  std::vector<std::uint32_t> corner;  // per corner (slot of mesh.face_vertices): its normal id
};
CornerNormals corner_normals(const PolyMesh& mesh, const HalfEdgeMesh& topology,
                             const std::vector<std::uint8_t>& sharp_edges,
                             NormalWeighting weighting);

// v / |v|, or `fallback` when v has no length.
glm::dvec3 normalize_or(const glm::dvec3& v, const glm::dvec3& fallback);

}  // namespace smoothrt
