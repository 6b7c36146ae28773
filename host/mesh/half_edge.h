// Half-edge connectivity (the paper, section 2.2) over a polygon mesh, built so
// that real files never break it: non-manifold and inconsistently oriented
// edges are recorded, not asserted on.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace smoothrt {

inline constexpr std::uint32_t kNoHalfEdge = 0xFFFFFFFFu;

struct HalfEdge {
  std::uint32_t origin;  // vertex the half-edge leaves
  std::uint32_t next;    // next half-edge around the face
  std::uint32_t twin;    // the opposite half-edge, kNoHalfEdge on a boundary
  std::uint32_t face;
  std::uint32_t edge;    // undirected edge id, shared by every face on the edge
};

struct HalfEdgeMesh {
  // Face f's half-edges are [face_offsets[f], face_offsets[f+1]), in corner
  // order: half-edge face_offsets[f] + c leaves corner c.
  std::vector<HalfEdge> half_edges;
  std::vector<std::uint32_t> face_offsets;
  // Undirected edges: endpoints with the lower vertex index first (the
  // canonical direction every edge curve is evaluated in).
  std::vector<std::array<std::uint32_t, 2>> edge_vertices;
  std::vector<std::uint32_t> edge_face_count;  // faces on each edge (> 2: non-manifold)
  // +1 or -1 per face: the orientation that agrees with its neighbours, found
  // by a breadth-first walk over manifold edges.
  std::vector<std::int8_t> face_orientation;

  std::size_t boundary_edges = 0;
  std::size_t nonmanifold_edges = 0;
  std::size_t inconsistent_edges = 0;

  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::uint32_t dest(std::uint32_t h) const { return half_edges[half_edges[h].next].origin; }
};

// Builds the connectivity of faces given as offsets into a flat vertex list.
// On an edge with more than two faces, the first two of opposite direction
// become twins and the rest are split off along it (boundary half-edges that
// still share the edge id, so the surface stays closed there).
HalfEdgeMesh build_half_edge_mesh(std::span<const std::uint32_t> face_offsets,
                                  std::span<const std::uint32_t> face_vertices);

}  // namespace smoothrt
