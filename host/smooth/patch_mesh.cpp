#include "smooth/patch_mesh.h"

#include "mesh/mesh_cleanup.h"
#include "mesh/polygon_triangulation.h"

namespace smoothrt {

PatchMesh build_patch_mesh(const PolyMesh& mesh, const std::vector<glm::dvec3>& normals,
                           const std::vector<std::int8_t>& face_orientation, SmoothingMode mode) {
  PatchMesh pm;
  pm.positions.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) pm.positions.emplace_back(p);
  pm.normals = normals;
  auto add = [&](std::initializer_list<std::uint32_t> corners, std::size_t face) {
    pm.face_vertices.insert(pm.face_vertices.end(), corners);
    pm.face_offsets.push_back(static_cast<std::uint32_t>(pm.face_vertices.size()));
    pm.source_face.push_back(static_cast<std::uint32_t>(face));
  };
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    auto c = mesh.face(f);
    if (c.size() == 3) {
      add({c[0], c[1], c[2]}, f);
    } else if (c.size() == 4 && mode != SmoothingMode::Pn) {
      add({c[0], c[1], c[2], c[3]}, f);
    } else if (c.size() == 4) {
      add({c[0], c[1], c[2]}, f);
      add({c[0], c[2], c[3]}, f);
    } else {
      // A fan's hub is a vertex of its own, with the n-gon's normal. Ear
      // diagonals become edges between two PN triangles with curves of their
      // own; the outline keeps the curves shared with the neighbours.
      const PolygonTriangulation split = triangulate_polygon(mesh, f);
      const auto hub = static_cast<std::uint32_t>(pm.positions.size());
      if (split.is_fan()) {
        pm.positions.push_back(split.hub);
        pm.normals.push_back(polygon_normal(mesh, f) * double(face_orientation[f]));
      }
      split.for_each_triangle(c, hub, [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
        add({a, b, d}, f);
      });
    }
  }
  return pm;
}

}  // namespace smoothrt
