// "Smart" edges (the paper, section 2.2): per half-edge, the blended normal at
// its origin corner (sharp edges give a vertex one normal per side), the unit
// tangent toward the other end in that normal's plane, and the edge's length;
// quads add two diagonal pseudo-edges per corner pair.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "mesh/half_edge.h"
#include "smooth/patch_mesh.h"

namespace smoothrt {

struct SmartEdge {
  glm::dvec3 normal;   // blended normal at the origin corner
  glm::dvec3 tangent;  // unit projection of the edge onto the origin's tangent plane
  double length;       // |end - origin|
};

// T = normalize(e - (e.N)N) for e = end - origin. An edge parallel to the
// normal has no tangent direction; it falls back to the edge direction.
SmartEdge make_smart_edge(const glm::dvec3& origin, const glm::dvec3& end,
                          const glm::dvec3& origin_normal);

struct SmartEdges {
  std::vector<SmartEdge> along;     // one per half-edge of the patch mesh
  std::vector<SmartEdge> diagonal;  // per half-edge of a quad: its origin to the opposite corner
};

SmartEdges build_smart_edges(const PatchMesh& patches, const HalfEdgeMesh& topology);

}  // namespace smoothrt
