#include "smooth/crease_curves.h"

#include <algorithm>

#include "smooth/smart_edges.h"
#include "smooth/vertex_normals.h"

namespace smoothrt {

CreaseFrames::CreaseFrames(const PatchMesh& pm, const HalfEdgeMesh& topo,
                           const std::vector<std::uint8_t>& sharp)
    : pm_(pm),
      sharp_count_(pm.positions.size(), 0),
      neighbour_(pm.positions.size(), {kNoHalfEdge, kNoHalfEdge}),
      normal_id_(pm.positions.size(), kNoHalfEdge),
      one_normal_(pm.positions.size(), 1) {
  for (std::size_t e = 0; e < sharp.size(); ++e) {
    if (!sharp[e]) continue;
    const auto ends = topo.edge_vertices[e];
    for (int k = 0; k < 2; ++k) {
      std::uint8_t& count = sharp_count_[ends[k]];
      if (count < 2) neighbour_[ends[k]][count] = ends[1 - k];
      count = std::uint8_t(std::min(count + 1, 3));
    }
  }
  for (std::size_t slot = 0; slot < pm.face_vertices.size(); ++slot) {
    const std::uint32_t v = pm.face_vertices[slot], id = pm.corner_normals[slot];
    if (normal_id_[v] == kNoHalfEdge) normal_id_[v] = id;
    if (normal_id_[v] != id) one_normal_[v] = 0;
  }
}

glm::dvec3 CreaseFrames::crease_handle(std::uint32_t v, std::uint32_t b) const {
  const glm::dvec3 pv = pm_.positions[v];
  const glm::dvec3 chord = pm_.positions[b] - pv;
  const double length = glm::length(chord);
  if (!(length > 0.0)) return pv;
  const glm::dvec3 straight = chord / length;
  glm::dvec3 tangent = straight;
  if (one_normal_[v]) {
    tangent = make_smart_edge(pv, pm_.positions[b], pm_.normals[normal_id_[v]]).tangent;
  } else if (sharp_count_[v] == 2) {
    // The circle through the previous crease vertex p, v and b touches
    // b/|b|^2 - a/|a|^2 at v (a = p - v, b = chord): the tangent of the
    // circumcircle, or of the line where the three are collinear.
    const std::uint32_t p = neighbour_[v][0] == b ? neighbour_[v][1] : neighbour_[v][0];
    const glm::dvec3 back = pm_.positions[p] - pv;
    const double bb = glm::dot(back, back);
    if (bb > 0.0) tangent = normalize_or(chord / (length * length) - back / bb, straight);
  }
  const double cos_a = std::clamp(glm::dot(tangent, straight), 0.0, 1.0);
  return pv + tangent * (length * 2.0 / (3.0 * (1.0 + cos_a)));
}

}  // namespace smoothrt
