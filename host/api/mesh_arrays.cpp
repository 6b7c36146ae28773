#include "api/mesh_arrays.h"

#include <cmath>

#include "util/errors.h"

namespace smoothrt::api {

PolyMesh poly_mesh_from_arrays(std::span<const float> positions,
                               std::span<const std::uint32_t> face_sizes,
                               std::span<const std::uint32_t> face_vertices,
                               const std::string& name) {
  if (positions.size() % 3 != 0)
    throw InputError(name, 0, "positions hold " + std::to_string(positions.size()) +
                                  " floats, not 3 per vertex");
  if (face_sizes.empty()) throw InputError(name, 0, "no faces");
  PolyMesh mesh;
  const std::size_t vertex_count = positions.size() / 3;
  mesh.positions.reserve(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const glm::vec3 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(name, 0, "vertex " + std::to_string(v) + " is not a finite point");
    mesh.positions.push_back(p);
  }
  std::size_t next = 0;
  for (std::size_t f = 0; f < face_sizes.size(); ++f) {
    const std::uint32_t n = face_sizes[f];
    if (n < 3)
      throw InputError(name, 0, "face " + std::to_string(f) + " has " + std::to_string(n) +
                                    " corners; a face needs at least 3");
    if (n > face_vertices.size() - next)
      throw InputError(name, 0, "face_sizes add up to more than the " +
                                    std::to_string(face_vertices.size()) + " face_vertices");
    const std::span<const std::uint32_t> corners = face_vertices.subspan(next, n);
    for (std::uint32_t v : corners)
      if (v >= vertex_count)
        throw InputError(name, 0, "face " + std::to_string(f) + " uses vertex " +
                                      std::to_string(v) + " of " + std::to_string(vertex_count));
    mesh.add_face(corners);
    next += n;
  }
  if (next != face_vertices.size())
    throw InputError(name, 0, "face_sizes add up to " + std::to_string(next) + ", not the " +
                                  std::to_string(face_vertices.size()) + " face_vertices");
  return mesh;
}

}  // namespace smoothrt::api
