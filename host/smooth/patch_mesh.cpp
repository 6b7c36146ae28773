#include "smooth/patch_mesh.h"

#include <unordered_map>

#include "mesh/mesh_cleanup.h"
#include "mesh/polygon_triangulation.h"

namespace smoothrt {

PatchMesh build_patch_mesh(const PolyMesh& mesh, const CornerNormals& normals,
                           const std::vector<std::int8_t>& face_orientation, SmoothingMode mode) {
  PatchMesh pm;
  pm.positions.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) pm.positions.emplace_back(p);
  pm.normals = normals.normals;
  pm.corner_normals.reserve(mesh.face_vertices.size());
  std::size_t face = 0;
  auto add_corner = [&](std::uint32_t vertex, std::uint32_t normal) {
    pm.face_vertices.push_back(vertex);
    pm.corner_normals.push_back(normal);
  };
  auto close_patch = [&] {
    pm.face_offsets.push_back(static_cast<std::uint32_t>(pm.face_vertices.size()));
    pm.source_face.push_back(static_cast<std::uint32_t>(face));
  };
  // A patch of corners k of the current input face.
  auto add = [&](std::initializer_list<std::uint32_t> ks) {
    for (std::uint32_t k : ks) {
      const std::uint32_t slot = mesh.face_offsets[face] + k;
      add_corner(mesh.face_vertices[slot], normals.corner[slot]);
    }
    close_patch();
  };
  std::unordered_map<std::uint32_t, std::uint32_t> ngon_normal;  // vertex -> normal id
  for (; face < mesh.face_count(); ++face) {
    auto c = mesh.face(face);
    if (c.size() == 3) {
      add({0, 1, 2});
    } else if (c.size() == 4 && mode != SmoothingMode::Pn) {
      add({0, 1, 2, 3});
    } else if (c.size() == 4) {
      add({0, 1, 2});
      add({0, 2, 3});
    } else {
      // A fan's hub is a vertex of its own, with the n-gon's normal. Ear
      // diagonals become edges between two PN triangles with curves of their
      // own; the outline keeps the curves shared with the neighbours.
      const PolygonTriangulation split = triangulate_polygon(mesh, face);
      const auto hub = static_cast<std::uint32_t>(pm.positions.size());
      ngon_normal.clear();
      for (std::uint32_t k = 0; k < c.size(); ++k)
        ngon_normal.emplace(c[k], normals.corner[mesh.face_offsets[face] + k]);
      if (split.is_fan()) {
        pm.positions.push_back(split.hub);
        ngon_normal.emplace(hub, static_cast<std::uint32_t>(pm.normals.size()));
        pm.normals.push_back(polygon_normal(mesh, face) * double(face_orientation[face]));
      }
      split.for_each_triangle(c, hub, [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
        for (std::uint32_t v : {a, b, d}) add_corner(v, ngon_normal.at(v));
        close_patch();
      });
    }
  }
  return pm;
}

}  // namespace smoothrt
