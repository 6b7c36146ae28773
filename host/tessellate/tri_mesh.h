// The triangle mesh the tracer intersects and `tessellate` writes.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace smoothrt {

struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::uvec3> triangles;
  // Per triangle corner normal indices; empty when normals[i] belongs to
  // positions[i] (every smooth mode). Flat shading needs one normal per face.
  std::vector<glm::uvec3> normal_indices;

  glm::uvec3 normal_index(std::size_t t) const {
    return normal_indices.empty() ? triangles[t] : normal_indices[t];
  }
};

}  // namespace smoothrt
