// Triangles inside an n-gon's outline: what the smooth and the flat modes
// make of a face with more than four corners.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/poly_mesh.h"

namespace smoothrt {

// Past this many corners a polygon that needs ear clipping (or the test for
// self-intersection before it, both quadratic) is fanned around its centroid.
inline constexpr std::size_t kMaxEarClippedCorners = 4096;

struct PolygonTriangulation {
  enum class Method : std::uint8_t {
    CentroidFan,  // the fan around the vertex centroid lies inside (every convex polygon)
    KernelFan,    // the fan around the centroid of the polygon's kernel
    Ears,         // ear clipping: no point sees every corner
    FallbackFan,  // self-intersecting, or too many corners: the centroid fan as before
  };
  Method method = Method::CentroidFan;
  // Fans: the hub, the n triangles (hub, c[i], c[i+1]) in corner order.
  glm::dvec3 hub{0.0};
  // Ears: n - 2 triangles of the face's own corners (positions 0..n-1 in the
  // face, not vertex indices), each wound like the face, in clipping order.
  std::vector<std::array<std::uint32_t, 3>> ears;

  bool is_fan() const { return method != Method::Ears; }
  std::size_t triangle_count(std::size_t corners) const {
    return is_fan() ? corners : ears.size();
  }
  // Calls emit(a, b, c) with the vertex indices of each triangle, in order;
  // `hub` is the index the caller gave the fan's hub (unused for ears).
  template <typename Emit>
  void for_each_triangle(std::span<const std::uint32_t> corners, std::uint32_t hub,
                         Emit&& emit) const {
    if (is_fan()) {
      for (std::size_t i = 0; i < corners.size(); ++i)
        emit(hub, corners[i], corners[(i + 1) % corners.size()]);
    } else {
      for (const auto& ear : ears) emit(corners[ear[0]], corners[ear[1]], corners[ear[2]]);
    }
  }
};

// Triangulates face `face` of `mesh` (n > 4 corners, non-zero Newell normal)
// in its best-fit plane, the plane through the vertex centroid normal to the
// Newell normal: a fan from the centroid where that fan's triangles all wind
// like the face and go round once, else a fan from the centroid of the
// kernel (the region that sees every corner: the intersection of the edges'
// inner half-planes) where that is not empty, else ear clipping. A fan's hub
// lies in that plane, so a non-planar face gets a hub among its corners.
// Faces whose outline crosses itself in that plane (or concave ones past
// kMaxEarClippedCorners) fall back to the centroid fan.
PolygonTriangulation triangulate_polygon(const PolyMesh& mesh, std::size_t face);

}  // namespace smoothrt
