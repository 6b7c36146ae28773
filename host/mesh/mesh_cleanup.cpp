#include "mesh/mesh_cleanup.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "mesh/polygon_triangulation.h"

namespace smoothrt {
namespace {

struct PositionHash {
  std::size_t operator()(const glm::vec3& p) const {
    auto bits = [](float f) {
      std::uint32_t u;
      std::memcpy(&u, &f, sizeof u);
      return u == 0x80000000u ? 0u : u;  // -0 and +0 are one position
    };
    std::size_t h = bits(p.x);
    h = h * 0x9E3779B97F4A7C15ull ^ bits(p.y);
    h = h * 0x9E3779B97F4A7C15ull ^ bits(p.z);
    return h;
  }
};

// Maps every vertex to the first vertex with the same position.
std::vector<std::uint32_t> weld_map(const std::vector<glm::vec3>& positions,
                                    std::size_t& welded) {
  std::unordered_map<glm::vec3, std::uint32_t, PositionHash> first;
  first.reserve(positions.size());
  std::vector<std::uint32_t> map(positions.size());
  for (std::uint32_t v = 0; v < positions.size(); ++v) {
    auto [it, inserted] = first.try_emplace(positions[v], v);
    map[v] = it->second;
    if (!inserted) ++welded;
  }
  return map;
}

}  // namespace

glm::dvec3 polygon_normal(const PolyMesh& mesh, std::size_t face, glm::dvec3* raw) {
  auto f = mesh.face(face);
  auto P = [&](std::size_t i) { return glm::dvec3(mesh.positions[f[i % f.size()]]); };
  glm::dvec3 n(0.0);
  if (f.size() == 3) {
    n = glm::cross(P(1) - P(0), P(2) - P(0));
  } else if (f.size() == 4) {
    n = glm::cross(P(2) - P(0), P(3) - P(1));
  } else {
    for (std::size_t i = 0; i < f.size(); ++i) n += glm::cross(P(i), P(i + 1));
  }
  if (raw) *raw = n;
  double len = glm::length(n);
  return len > 0.0 ? n / len : glm::dvec3(0.0);
}

void clean_mesh(PolyMesh& mesh, bool weld, MeshDiagnostics& diag) {
  std::vector<std::uint32_t> remap;
  if (weld) remap = weld_map(mesh.positions, diag.welded_vertices);

  PolyMesh cleaned;
  cleaned.positions = mesh.positions;
  std::vector<std::uint32_t> corners;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    corners.clear();
    for (std::uint32_t v : mesh.face(f)) {
      std::uint32_t w = weld ? remap[v] : v;
      if (!corners.empty() && corners.back() == w) {
        ++diag.repeated_indices_removed;
        continue;
      }
      corners.push_back(w);
    }
    while (corners.size() > 1 && corners.front() == corners.back()) {
      corners.pop_back();
      ++diag.repeated_indices_removed;
    }
    // A vertex repeated non-consecutively pinches the face into two loops;
    // no patch can be made of it, so it counts as degenerate.
    std::vector<std::uint32_t> sorted = corners;
    std::sort(sorted.begin(), sorted.end());
    bool pinched = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    if (corners.size() < 3 || pinched) {
      ++diag.degenerate_faces_dropped;
      continue;
    }
    cleaned.add_face(corners, mesh.face_lines[f]);
    glm::dvec3 raw;
    polygon_normal(cleaned, cleaned.face_count() - 1, &raw);
    if (!(glm::length(raw) > 0.0)) {
      // Zero area: drop it again.
      cleaned.face_vertices.resize(cleaned.face_offsets[cleaned.face_count() - 1]);
      cleaned.face_offsets.pop_back();
      cleaned.face_lines.pop_back();
      ++diag.degenerate_faces_dropped;
      continue;
    }
    std::size_t n = corners.size();
    (n == 3 ? diag.triangles : n == 4 ? diag.quads : diag.ngons)++;
    if (n > 4 && triangulate_polygon(cleaned, cleaned.face_count() - 1).method ==
                     PolygonTriangulation::Method::FallbackFan)
      ++diag.self_intersecting_ngons;
  }

  std::vector<bool> referenced(cleaned.positions.size(), false);
  for (std::uint32_t v : cleaned.face_vertices) referenced[v] = true;
  diag.unreferenced_vertices = 0;
  for (std::size_t v = 0; v < referenced.size(); ++v)
    if (!referenced[v] && (!weld || remap[v] == v)) ++diag.unreferenced_vertices;
  mesh = std::move(cleaned);
}

std::vector<std::string> MeshDiagnostics::warnings() const {
  std::vector<std::string> out;
  auto add = [&](std::size_t n, const char* what) {
    if (n) out.push_back(std::to_string(n) + " " + what);
  };
  add(degenerate_faces_dropped, "degenerate face(s) dropped (zero area or repeated vertices)");
  add(self_intersecting_ngons,
      "self-intersecting n-gon(s): fanned around the centroid of their corners, which may "
      "cover more than their outline");
  add(repeated_indices_removed, "repeated vertex index(es) removed from faces");
  add(unreferenced_vertices, "unreferenced vertex(es) ignored");
  add(nonmanifold_edges, "non-manifold edge(s) (more than two faces): extra faces split off there");
  add(inconsistent_edges, "edge(s) between inconsistently oriented faces: normals re-oriented");
  add(boundary_edges, "boundary edge(s): the mesh is open");
  return out;
}

}  // namespace smoothrt
