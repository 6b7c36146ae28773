// Axis-aligned bounding box: what the BVH builder bins and the nodes store.
#pragma once

#include <glm/glm.hpp>
#include <limits>

namespace smoothrt {

struct Aabb {
  // A default box is empty (lo > hi), so growing it by anything gives that thing.
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};

  Aabb() = default;
  Aabb(const glm::vec3& lo_, const glm::vec3& hi_) : lo(lo_), hi(hi_) {}

  void grow(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Aabb& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }

  // A box with lo == hi on some axis is not empty: it is a point, a segment
  // or a flat rectangle, and still holds the primitive that made it.
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }

  glm::vec3 extent() const { return hi - lo; }
  glm::vec3 centroid() const { return 0.5f * (lo + hi); }

  // 2 (xy + yz + zx); 0 for an empty box so it weighs nothing in the SAH.
  float surface_area() const {
    if (empty()) {
      return 0.0f;
    }
    glm::vec3 d = hi - lo;
    return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
  }

  // Whether `b` lies inside this box, boundary included (an empty `b` always does).
  bool contains(const Aabb& b) const {
    return b.empty() || (lo.x <= b.lo.x && lo.y <= b.lo.y && lo.z <= b.lo.z &&
                         b.hi.x <= hi.x && b.hi.y <= hi.y && b.hi.z <= hi.z);
  }

  friend bool operator==(const Aabb& a, const Aabb& b) {
    return a.lo == b.lo && a.hi == b.hi;
  }
};

}  // namespace smoothrt
