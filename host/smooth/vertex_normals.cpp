#include "smooth/vertex_normals.h"

#include <cmath>

#include "mesh/mesh_cleanup.h"

namespace smoothrt {

glm::dvec3 normalize_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = std::sqrt(glm::dot(v, v));
  return len > 0.0 && std::isfinite(len) ? v / len : fallback;
}

std::vector<glm::dvec3> blended_vertex_normals(const PolyMesh& mesh,
                                               const std::vector<std::int8_t>& face_orientation,
                                               NormalWeighting weighting) {
  std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
  std::vector<glm::dvec3> first(mesh.positions.size(), glm::dvec3(0.0));
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    glm::dvec3 raw;
    glm::dvec3 n = polygon_normal(mesh, f, &raw) * double(face_orientation[f]);
    const double area = 0.5 * glm::length(raw);
    auto corners = mesh.face(f);
    const std::size_t k = corners.size();
    for (std::size_t c = 0; c < k; ++c) {
      const std::uint32_t v = corners[c];
      double w = 1.0;
      if (weighting == NormalWeighting::Area) {
        w = area;
      } else if (weighting == NormalWeighting::Angle) {
        const glm::dvec3 p = mesh.positions[v];
        const glm::dvec3 a = normalize_or(glm::dvec3(mesh.positions[corners[(c + 1) % k]]) - p, {});
        const glm::dvec3 b =
            normalize_or(glm::dvec3(mesh.positions[corners[(c + k - 1) % k]]) - p, {});
        w = std::acos(glm::clamp(glm::dot(a, b), -1.0, 1.0));
      }
      if (first[v] == glm::dvec3(0.0)) first[v] = n;
      sum[v] += w * n;
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v) sum[v] = normalize_or(sum[v], first[v]);
  return sum;
}

}  // namespace smoothrt
