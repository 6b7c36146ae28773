#include "mesh/half_edge.h"

#include <deque>
#include <unordered_map>

namespace smoothrt {
namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

}  // namespace

HalfEdgeMesh build_half_edge_mesh(std::span<const std::uint32_t> face_offsets,
                                  std::span<const std::uint32_t> face_vertices) {
  HalfEdgeMesh m;
  m.face_offsets.assign(face_offsets.begin(), face_offsets.end());
  const std::size_t faces = m.face_count();
  m.half_edges.resize(face_vertices.size());

  // Link half-edges around faces and give each undirected edge an id in the
  // order it is first met.
  std::unordered_map<std::uint64_t, std::uint32_t> edge_ids;
  edge_ids.reserve(face_vertices.size());
  std::vector<std::vector<std::uint32_t>> edge_half_edges;
  for (std::uint32_t f = 0; f < faces; ++f) {
    const std::uint32_t begin = face_offsets[f], n = face_offsets[f + 1] - begin;
    for (std::uint32_t c = 0; c < n; ++c) {
      const std::uint32_t h = begin + c;
      const std::uint32_t a = face_vertices[h], b = face_vertices[begin + (c + 1) % n];
      auto [it, inserted] =
          edge_ids.try_emplace(edge_key(a, b), static_cast<std::uint32_t>(m.edge_vertices.size()));
      if (inserted) {
        m.edge_vertices.push_back({std::min(a, b), std::max(a, b)});
        edge_half_edges.emplace_back();
      }
      edge_half_edges[it->second].push_back(h);
      m.half_edges[h] = {a, begin + (c + 1) % n, kNoHalfEdge, f, it->second};
    }
  }

  // Pair twins; count boundary, non-manifold and inconsistent edges.
  m.edge_face_count.resize(m.edge_vertices.size());
  for (std::size_t e = 0; e < edge_half_edges.size(); ++e) {
    const auto& hs = edge_half_edges[e];
    m.edge_face_count[e] = static_cast<std::uint32_t>(hs.size());
    if (hs.size() == 1) {
      ++m.boundary_edges;
      continue;
    }
    if (hs.size() > 2) ++m.nonmanifold_edges;
    // Prefer a pair of opposite directions; fall back to the first two.
    std::uint32_t first = hs[0], second = hs[1];
    for (std::size_t i = 1; i < hs.size(); ++i)
      if (m.half_edges[hs[i]].origin != m.half_edges[first].origin) {
        second = hs[i];
        break;
      }
    m.half_edges[first].twin = second;
    m.half_edges[second].twin = first;
    if (m.half_edges[first].origin == m.half_edges[second].origin) ++m.inconsistent_edges;
  }

  // Orient faces consistently: a twin that runs the same way as its
  // half-edge means the neighbour is flipped relative to this face.
  m.face_orientation.assign(faces, 0);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t seed = 0; seed < faces; ++seed) {
    if (m.face_orientation[seed] != 0) continue;
    m.face_orientation[seed] = 1;
    queue.push_back(seed);
    while (!queue.empty()) {
      const std::uint32_t f = queue.front();
      queue.pop_front();
      for (std::uint32_t h = m.face_offsets[f]; h < m.face_offsets[f + 1]; ++h) {
        const std::uint32_t t = m.half_edges[h].twin;
        if (t == kNoHalfEdge) continue;
        const std::uint32_t g = m.half_edges[t].face;
        const bool same_direction = m.half_edges[t].origin == m.half_edges[h].origin;
        const std::int8_t want = same_direction ? -m.face_orientation[f] : m.face_orientation[f];
        if (m.face_orientation[g] == 0) {
          m.face_orientation[g] = want;
          queue.push_back(g);
        }
      }
    }
  }
  return m;
}

}  // namespace smoothrt
