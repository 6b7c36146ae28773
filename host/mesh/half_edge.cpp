#include "mesh/half_edge.h"

#include "util/huge_pages.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <utility>

namespace smoothrt {
namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// Undirected edge -> id, open addressing with linear probing: a million-face
// mesh has two million edges, and std::unordered_map's one allocation per
// entry made this pass most of the smoothing time.
class EdgeIds {
 public:
  explicit EdgeIds(std::size_t max_edges)
      : mask_(std::bit_ceil(std::max<std::size_t>(2 * max_edges, 16)) - 1) {
    resize_on_huge_pages(keys_, mask_ + 1);
    std::fill(keys_.begin(), keys_.end(), kEmpty);
    resize_on_huge_pages(ids_, mask_ + 1);
  }

  // The id of `key`, or `next_id` (stored) when it is new; `inserted` says which.
  std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t next_id, bool& inserted) {
    for (std::size_t slot = hash(key) & mask_;; slot = (slot + 1) & mask_) {
      if (keys_[slot] == key) {
        inserted = false;
        return ids_[slot];
      }
      if (keys_[slot] == kEmpty) {
        keys_[slot] = key;
        ids_[slot] = next_id;
        inserted = true;
        return next_id;
      }
    }
  }

 private:
  // No edge has this key: it would join vertex 2^32 - 1 to itself.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static std::uint64_t hash(std::uint64_t x) {  // splitmix64's finaliser
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }

  std::size_t mask_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> ids_;
};

}  // namespace

HalfEdgeMesh build_half_edge_mesh(std::span<const std::uint32_t> face_offsets,
                                  std::span<const std::uint32_t> face_vertices) {
  HalfEdgeMesh m;
  m.face_offsets.assign(face_offsets.begin(), face_offsets.end());
  const std::size_t faces = m.face_count();
  resize_on_huge_pages(m.half_edges, face_vertices.size());
  m.edge_vertices.reserve(face_vertices.size());
  advise_huge_pages(m.edge_vertices.data(), face_vertices.size() * sizeof(m.edge_vertices[0]));

  // Link half-edges around faces and give each undirected edge an id in the
  // order it is first met.
  EdgeIds edge_ids(face_vertices.size());
  for (std::uint32_t f = 0; f < faces; ++f) {
    const std::uint32_t begin = face_offsets[f], n = face_offsets[f + 1] - begin;
    for (std::uint32_t c = 0; c < n; ++c) {
      const std::uint32_t h = begin + c;
      const std::uint32_t a = face_vertices[h], b = face_vertices[begin + (c + 1) % n];
      bool inserted = false;
      const std::uint32_t edge = edge_ids.find_or_insert(
          edge_key(a, b), static_cast<std::uint32_t>(m.edge_vertices.size()), inserted);
      if (inserted) m.edge_vertices.push_back({std::min(a, b), std::max(a, b)});
      m.half_edges[h] = {a, begin + (c + 1) % n, kNoHalfEdge, f, edge};
    }
  }

  // Every edge's half-edges in increasing order, as one array with offsets.
  const std::size_t edges = m.edge_vertices.size();
  m.edge_face_count.assign(edges, 0);
  for (const HalfEdge& he : m.half_edges) ++m.edge_face_count[he.edge];
  std::vector<std::uint32_t> edge_begin(edges + 1, 0);
  for (std::size_t e = 0; e < edges; ++e) edge_begin[e + 1] = edge_begin[e] + m.edge_face_count[e];
  std::vector<std::uint32_t> edge_half_edges;
  resize_on_huge_pages(edge_half_edges, m.half_edges.size());
  {
    std::vector<std::uint32_t> fill(edge_begin.begin(), edge_begin.end() - 1);
    for (std::uint32_t h = 0; h < m.half_edges.size(); ++h)
      edge_half_edges[fill[m.half_edges[h].edge]++] = h;
  }

  // Pair twins; count boundary, non-manifold and inconsistent edges.
  for (std::size_t e = 0; e < edges; ++e) {
    const std::span<const std::uint32_t> hs(edge_half_edges.data() + edge_begin[e],
                                            m.edge_face_count[e]);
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
