// The curve of a sharp edge, built from the crease line itself as a curve
// through a polyline would be: at a vertex where the crease runs on (two
// sharp edges), the tangent of the circle through the vertex and its two
// crease neighbours; where it ends in a smooth surface (the vertex keeps one
// normal), the tangent plane of that normal, like any edge; at a corner
// (three or more sharp edges, or a crease meeting a boundary), the straight
// edge. Handles are sized for a circular arc, |chord| * 2 / (3 (1 + cos a))
// with a the angle between tangent and chord, so a regular polygon's crease
// (a cylinder's rim) stays on its circle and a straight crease stays straight
// with uniform speed.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/half_edge.h"
#include "smooth/patch_mesh.h"

namespace smoothrt {

class CreaseFrames {
 public:
  // `sharp`: one flag per edge of `topology`.
  CreaseFrames(const PatchMesh& patches, const HalfEdgeMesh& topology,
               const std::vector<std::uint8_t>& sharp);

  // The control point next to `v` on the sharp edge from v to b.
  glm::dvec3 crease_handle(std::uint32_t v, std::uint32_t b) const;

 private:
  const PatchMesh& pm_;
  std::vector<std::uint8_t> sharp_count_;               // sharp edges at each vertex (up to 3)
  std::vector<std::array<std::uint32_t, 2>> neighbour_;  // the first two's other ends
  std::vector<std::uint32_t> normal_id_;                // a corner normal of each vertex
  std::vector<std::uint8_t> one_normal_;                // 1: every corner of the vertex agrees
};

}  // namespace smoothrt
