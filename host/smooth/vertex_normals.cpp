#include "smooth/vertex_normals.h"

#include <algorithm>
#include <cmath>

#include "mesh/mesh_cleanup.h"

namespace smoothrt {

glm::dvec3 normalize_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = std::sqrt(glm::dot(v, v));
  return len > 0.0 && std::isfinite(len) ? v / len : fallback;
}

namespace {

// normalize(sum of w_f n_f) into slot id_of(corner) for every face corner,
// in face order; a sum that cancels takes the first face's normal.
template <typename IdOf>
std::vector<glm::dvec3> accumulate_normals(const PolyMesh& mesh,
                                           const std::vector<std::int8_t>& face_orientation,
                                           NormalWeighting weighting, std::size_t count,
                                           IdOf&& id_of) {
  std::vector<glm::dvec3> sum(count, glm::dvec3(0.0));
  std::vector<glm::dvec3> first(count, glm::dvec3(0.0));
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    glm::dvec3 raw;
    glm::dvec3 n = polygon_normal(mesh, f, &raw) * double(face_orientation[f]);
    const double area = 0.5 * glm::length(raw);
    auto corners = mesh.face(f);
    const std::size_t k = corners.size();
    for (std::size_t c = 0; c < k; ++c) {
      const std::uint32_t v = corners[c];
      const std::uint32_t id = id_of(mesh.face_offsets[f] + c);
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
      if (first[id] == glm::dvec3(0.0)) first[id] = n;
      sum[id] += w * n;
    }
  }
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = normalize_or(sum[i], first[i]);
  return sum;
}

// Union-find over face corners, with path halving.
class CornerSets {
 public:
  explicit CornerSets(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the first corner stays the root
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

std::vector<glm::dvec3> blended_vertex_normals(const PolyMesh& mesh,
                                               const std::vector<std::int8_t>& face_orientation,
                                               NormalWeighting weighting) {
  return accumulate_normals(mesh, face_orientation, weighting, mesh.positions.size(),
                            [&](std::uint32_t slot) { return mesh.face_vertices[slot]; });
}

CornerNormals corner_normals(const PolyMesh& mesh, const HalfEdgeMesh& topo,
                             const std::vector<std::uint8_t>& sharp, NormalWeighting weighting) {
  const std::size_t corners = mesh.face_vertices.size();
  CornerNormals out;
  if (std::find(sharp.begin(), sharp.end(), 1) == sharp.end()) {  // one wedge per vertex
    out.normals = blended_vertex_normals(mesh, topo.face_orientation, weighting);
    out.corner = mesh.face_vertices;
    return out;
  }
  std::vector<std::uint8_t> on_sharp_edge(mesh.positions.size(), 0);
  for (std::size_t e = 0; e < sharp.size(); ++e)
    if (sharp[e])
      for (std::uint32_t v : topo.edge_vertices[e]) on_sharp_edge[v] = 1;

  // Join the corners of a vertex without sharp edges; elsewhere join the
  // corners at each end of every smooth edge (corner h sits at the origin of
  // half-edge h, corner next(h) at its end).
  CornerSets sets(corners);
  std::vector<std::uint32_t> first_corner(mesh.positions.size(), kNoHalfEdge);
  for (std::uint32_t h = 0; h < corners; ++h) {
    const std::uint32_t v = mesh.face_vertices[h];
    if (first_corner[v] == kNoHalfEdge) first_corner[v] = h;
    if (!on_sharp_edge[v]) sets.join(first_corner[v], h);
  }
  auto corner_at = [&](std::uint32_t h, std::uint32_t v) {
    return topo.half_edges[h].origin == v ? h : topo.half_edges[h].next;
  };
  std::vector<std::uint32_t> first_half_edge(topo.edge_vertices.size(), kNoHalfEdge);
  for (std::uint32_t h = 0; h < corners; ++h) {
    const std::uint32_t e = topo.half_edges[h].edge;
    if (sharp[e]) continue;
    if (first_half_edge[e] == kNoHalfEdge) {
      first_half_edge[e] = h;
      continue;
    }
    for (std::uint32_t v : topo.edge_vertices[e])
      sets.join(corner_at(first_half_edge[e], v), corner_at(h, v));
  }

  // A vertex's first wedge takes the vertex's own id; further wedges follow
  // the vertices, in corner order.
  out.corner.resize(corners);
  std::vector<std::uint32_t> root_id(corners, kNoHalfEdge);
  std::uint32_t next_id = static_cast<std::uint32_t>(mesh.positions.size());
  for (std::uint32_t h = 0; h < corners; ++h) {
    const std::uint32_t root = sets.find(h);
    if (root_id[root] == kNoHalfEdge)
      root_id[root] = root == first_corner[mesh.face_vertices[h]] ? mesh.face_vertices[h]
                                                                  : next_id++;
    out.corner[h] = root_id[root];
  }
  out.normals = accumulate_normals(mesh, topo.face_orientation, weighting, next_id,
                                   [&](std::uint32_t slot) { return out.corner[slot]; });
  return out;
}

}  // namespace smoothrt
