// The faces the surface is made of: every input face becomes triangle and
// quad patches, according to the smoothing mode.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/poly_mesh.h"
#include "smooth/smoothing_options.h"
#include "smooth/vertex_normals.h"

namespace smoothrt {

struct PatchMesh {
  // Input vertices first (same indices), then the hub of each fanned n-gon.
  std::vector<glm::dvec3> positions;
  // Blended normals by normal id: the input's corner normals (one per vertex
  // where no sharp edge splits its faces), then each hub's.
  std::vector<glm::dvec3> normals;
  std::vector<std::uint32_t> face_offsets{0};
  std::vector<std::uint32_t> face_vertices;  // 3 or 4 corners per patch
  std::vector<std::uint32_t> corner_normals;  // normal id of each corner, beside face_vertices
  std::vector<std::uint32_t> source_face;    // input face of each patch

  std::size_t patch_count() const { return face_offsets.size() - 1; }
  std::uint32_t patch_size(std::size_t p) const { return face_offsets[p + 1] - face_offsets[p]; }
  const std::uint32_t* patch(std::size_t p) const { return face_vertices.data() + face_offsets[p]; }
  // The blended normal at corner `slot` (an index of face_vertices; of a
  // half-edge of the patches' topology, which leaves that corner).
  const glm::dvec3& corner_normal(std::size_t slot) const { return normals[corner_normals[slot]]; }
};

// Splits the input faces into patches:
//  - triangles stay triangles;
//  - quads stay quads, except in `pn` mode, where they are split along the
//    diagonal from corner 0 to corner 2;
//  - an n-gon (n > 4) becomes triangles inside its outline (triangulate_polygon):
//    a fan of n around a hub whose normal is the n-gon's own, or n - 2 ears
//    between its own corners. Its boundary edges are untouched, so it meets
//    its neighbours on their edge curves and stays crack-free.
// `normals` are the blended normals of the input's corners; a patch corner
// takes the normal of the input corner at the same vertex of its face.
PatchMesh build_patch_mesh(const PolyMesh& mesh, const CornerNormals& normals,
                           const std::vector<std::int8_t>& face_orientation, SmoothingMode mode);

}  // namespace smoothrt
