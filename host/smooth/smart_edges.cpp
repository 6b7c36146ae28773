#include "smooth/smart_edges.h"

#include "smooth/vertex_normals.h"
#include "util/huge_pages.h"

namespace smoothrt {

SmartEdge make_smart_edge(const glm::dvec3& origin, const glm::dvec3& end,
                          const glm::dvec3& origin_normal) {
  const glm::dvec3 e = end - origin;
  const double length = glm::length(e);
  const glm::dvec3 in_plane = e - glm::dot(e, origin_normal) * origin_normal;
  const glm::dvec3 direction = length > 0.0 ? e / length : glm::dvec3(0.0);
  return {origin_normal, normalize_or(in_plane, direction), length};
}

SmartEdges build_smart_edges(const PatchMesh& pm, const HalfEdgeMesh& topo) {
  SmartEdges se;
  resize_on_huge_pages(se.along, topo.half_edges.size());
  resize_on_huge_pages(se.diagonal, topo.half_edges.size());
  for (std::uint32_t h = 0; h < topo.half_edges.size(); ++h) {
    const std::uint32_t a = topo.half_edges[h].origin, b = topo.dest(h);
    se.along[h] = make_smart_edge(pm.positions[a], pm.positions[b], pm.corner_normal(h));
    const std::uint32_t f = topo.half_edges[h].face;
    if (pm.patch_size(f) == 4) {
      const std::uint32_t opposite = topo.half_edges[topo.half_edges[h].next].next;
      const std::uint32_t o = topo.half_edges[opposite].origin;
      se.diagonal[h] = make_smart_edge(pm.positions[a], pm.positions[o], pm.corner_normal(h));
    }
  }
  return se;
}

}  // namespace smoothrt
