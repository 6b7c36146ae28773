#include "mesh/half_edge.h"

#include <algorithm>
#include <deque>

#include "util/huge_pages.h"

namespace smoothrt {

HalfEdgeMesh build_half_edge_mesh(std::span<const std::uint32_t> face_offsets,
                                  std::span<const std::uint32_t> face_vertices) {
  HalfEdgeMesh m;
  m.face_offsets.assign(face_offsets.begin(), face_offsets.end());
  const std::size_t faces = m.face_count();
  resize_on_huge_pages(m.half_edges, face_vertices.size());

  // Link half-edges around faces.
  for (std::uint32_t f = 0; f < faces; ++f) {
    const std::uint32_t begin = face_offsets[f], n = face_offsets[f + 1] - begin;
    for (std::uint32_t c = 0; c < n; ++c) {
      const std::uint32_t h = begin + c;
      m.half_edges[h] = {face_vertices[h], begin + (c + 1) % n, kNoHalfEdge, f, 0};
    }
  }
  const auto half_edge_count = static_cast<std::uint32_t>(m.half_edges.size());
  // Each half-edge's endpoints, lower vertex first.
  std::vector<std::uint32_t> lo, hi;
  resize_on_huge_pages(lo, half_edge_count);
  resize_on_huge_pages(hi, half_edge_count);
  std::size_t vertex_count = 0;  // one past the largest index (64-bit: no wrap)
  for (std::uint32_t h = 0; h < half_edge_count; ++h) {
    const std::uint32_t a = m.half_edges[h].origin, b = m.dest(h);
    lo[h] = std::min(a, b);
    hi[h] = std::max(a, b);
    vertex_count = std::max(vertex_count, std::size_t(hi[h]) + 1);
  }

  // Half-edges bucketed by their lower vertex, each bucket sorted by the
  // upper vertex and then by index: the half-edges of one undirected edge
  // are then a run, in increasing order. Vertex-local, so it stays in cache
  // where a hash table of millions of edges did not, and a vertex shared by
  // a million faces costs a sort, not a quadratic scan. (The buckets are
  // sized by the largest vertex index: indices must index a vertex array.)
  std::vector<std::uint32_t> bucket_begin(vertex_count + 1, 0);
  for (std::uint32_t h = 0; h < half_edge_count; ++h) ++bucket_begin[lo[h] + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) bucket_begin[v + 1] += bucket_begin[v];
  std::vector<std::uint32_t> by_edge;
  resize_on_huge_pages(by_edge, half_edge_count);
  {
    std::vector<std::uint32_t> fill(bucket_begin.begin(), bucket_begin.end() - 1);
    for (std::uint32_t h = 0; h < half_edge_count; ++h) by_edge[fill[lo[h]]++] = h;
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto first = by_edge.begin() + bucket_begin[v], last = by_edge.begin() + bucket_begin[v + 1];
    if (last - first > 1)
      std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) {
        return hi[a] < hi[b] || (hi[a] == hi[b] && a < b);
      });
  }

  // Each run's first half-edge stands for its edge; remember where its run
  // starts. Ids go in the order the edges are first met, walking the
  // half-edges in order, and each edge's half-edges are its run.
  std::vector<std::uint32_t> run_first, run_begin;  // per half-edge; run_begin for firsts only
  resize_on_huge_pages(run_first, half_edge_count);
  resize_on_huge_pages(run_begin, half_edge_count);
  for (std::uint32_t k = 0; k < half_edge_count;) {
    const std::uint32_t first = by_edge[k];
    std::uint32_t end = k + 1;
    while (end < half_edge_count && lo[by_edge[end]] == lo[first] && hi[by_edge[end]] == hi[first])
      ++end;
    for (std::uint32_t j = k; j < end; ++j) run_first[by_edge[j]] = first;
    run_begin[first] = k;
    k = end;
  }
  std::vector<std::uint32_t> edge_run;  // per edge: where its run starts in by_edge
  edge_run.reserve(half_edge_count / 2 + 1);
  m.edge_vertices.reserve(half_edge_count / 2 + 1);
  for (std::uint32_t h = 0; h < half_edge_count; ++h) {
    const std::uint32_t first = run_first[h];
    if (first == h) {
      m.half_edges[h].edge = static_cast<std::uint32_t>(m.edge_vertices.size());
      m.edge_vertices.push_back({lo[h], hi[h]});
      edge_run.push_back(run_begin[h]);
    } else {
      m.half_edges[h].edge = m.half_edges[first].edge;  // first < h: already set
    }
  }
  const std::size_t edges = m.edge_vertices.size();
  m.edge_face_count.assign(edges, 0);
  for (const HalfEdge& he : m.half_edges) ++m.edge_face_count[he.edge];

  // Pair twins; count boundary, non-manifold and inconsistent edges.
  for (std::size_t e = 0; e < edges; ++e) {
    const std::span<const std::uint32_t> hs(by_edge.data() + edge_run[e], m.edge_face_count[e]);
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
