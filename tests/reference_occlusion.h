// An occlusion test that shares no code with the tracer: a median-split
// bounding-volume tree over a triangle mesh, walked with a stack, and
// Moeller-Trumbore in double precision. Slow to build and plain to read; it is
// the outside opinion the self-shadowing check compares the renders with.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "tessellate/tri_mesh.h"

namespace smoothrt::test {

class ReferenceOcclusion {
 public:
  explicit ReferenceOcclusion(const TriMesh& mesh) {
    for (const glm::uvec3& t : mesh.triangles)
      tris_.push_back({glm::dvec3(mesh.positions[t[0]]), glm::dvec3(mesh.positions[t[1]]),
                       glm::dvec3(mesh.positions[t[2]])});
    order_.resize(tris_.size());
    std::iota(order_.begin(), order_.end(), 0u);
    if (tris_.empty()) return;
    nodes_.resize(1);
    build(0, 0, static_cast<std::uint32_t>(tris_.size()));
  }

  // Whether the ray origin + t dir meets a triangle at some t in (t_min, inf).
  bool occluded(const glm::dvec3& origin, const glm::dvec3& dir, double t_min) const {
    if (nodes_.empty()) return false;
    const glm::dvec3 inv(1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z);
    // A median split is balanced: depth <= log2(triangles) + 1, far below 64.
    std::array<std::uint32_t, 64> stack{0};
    std::size_t depth = 1;
    while (depth > 0) {
      const Node& n = nodes_[stack[--depth]];
      if (!hits_box(n, origin, inv, t_min)) continue;
      if (n.count > 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
          if (hits_triangle(tris_[order_[k]], origin, dir, t_min)) return true;
      } else {
        if (depth + 2 > stack.size()) throw std::logic_error("ReferenceOcclusion: tree too deep");
        stack[depth++] = n.first;
        stack[depth++] = n.first + 1;
      }
    }
    return false;
  }

 private:
  using Tri = std::array<glm::dvec3, 3>;
  struct Node {
    glm::dvec3 lo, hi;
    std::uint32_t first;  // leaf: first of order_; inner: the left child (right follows it)
    std::uint32_t count;  // 0 for an inner node
  };

  // Fills node `index` with [begin, end) of order_, splitting at the median
  // centroid on the widest axis; a node's two children sit side by side.
  void build(std::uint32_t index, std::uint32_t begin, std::uint32_t end) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    glm::dvec3 clo = lo, chi = hi;  // of the centroids
    for (std::uint32_t k = begin; k < end; ++k) {
      for (const glm::dvec3& p : tris_[order_[k]]) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      const glm::dvec3 c = centroid(tris_[order_[k]]);
      clo = glm::min(clo, c);
      chi = glm::max(chi, c);
    }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    const glm::dvec3 extent = chi - clo;
    if (end - begin <= 4 || std::max({extent.x, extent.y, extent.z}) <= 0.0) {
      nodes_[index].first = begin;
      nodes_[index].count = end - begin;
      return;
    }
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return centroid(tris_[a])[axis] < centroid(tris_[b])[axis];
                     });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[index].first = left;
    nodes_[index].count = 0;
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  static glm::dvec3 centroid(const Tri& t) { return (t[0] + t[1] + t[2]) / 3.0; }

  static bool hits_box(const Node& n, const glm::dvec3& o, const glm::dvec3& inv, double t_min) {
    double t0 = t_min, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      double near = (n.lo[a] - o[a]) * inv[a], far = (n.hi[a] - o[a]) * inv[a];
      if (near > far) std::swap(near, far);
      t0 = std::max(t0, near);
      t1 = std::min(t1, far);
    }
    return t0 <= t1 * (1.0 + 1e-12);
  }

  static bool hits_triangle(const Tri& t, const glm::dvec3& o, const glm::dvec3& d,
                            double t_min) {
    const glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return false;
    const glm::dvec3 s = o - t[0];
    const double u = glm::dot(s, p) / det;
    if (u < 0.0 || u > 1.0) return false;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det;
    if (v < 0.0 || u + v > 1.0) return false;
    return glm::dot(e2, q) / det > t_min;
  }

  std::vector<Tri> tris_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace smoothrt::test
