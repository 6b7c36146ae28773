// Blended vertex normals: the paper's step 1 of section 3.1.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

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

// v / |v|, or `fallback` when v has no length.
glm::dvec3 normalize_or(const glm::dvec3& v, const glm::dvec3& fallback);

}  // namespace smoothrt
