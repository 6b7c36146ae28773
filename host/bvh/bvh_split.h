// The per-node step of the binned SAH builder: whether one node's primitives
// become a leaf, and if not, where they are cut in two. Internal to
// bvh_builder.cpp; the types here are the builder's working representation.
#pragma once

#include <cstdint>
#include <limits>

#include "bvh/aabb.h"

namespace smoothrt::bvh_detail {

// Four floats in one register. GCC and Clang lower the arithmetic and the ?:
// below to packed instructions (minps/maxps on x86) without intrinsics; lane 3
// rides along and is never read back as a coordinate.
typedef float Float4 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));

// a < b ? a : b, lane by lane: minps exactly, including which operand a NaN
// yields, so the result does not depend on how the compiler lowers it.
inline Float4 min4(Float4 a, Float4 b) { return a < b ? a : b; }
inline Float4 max4(Float4 a, Float4 b) { return a > b ? a : b; }
inline Float4 splat4(float x) { return Float4{x, x, x, x}; }

inline constexpr float kInf = std::numeric_limits<float>::infinity();

struct Box4 {
  Float4 lo = splat4(kInf);
  Float4 hi = splat4(-kInf);

  void grow(Float4 l, Float4 h) {
    lo = min4(lo, l);
    hi = max4(hi, h);
  }
  void grow(const Box4& b) { grow(b.lo, b.hi); }
  void grow(Float4 p) { grow(p, p); }

  // Same formula as Aabb::surface_area, so the SAH sees the same numbers.
  float surface_area() const {
    if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) {
      return 0.0f;
    }
    const Float4 d = hi - lo;
    return 2.0f * (d[0] * d[1] + d[1] * d[2] + d[2] * d[0]);
  }
  Aabb aabb() const {
    return Aabb(glm::vec3(lo[0], lo[1], lo[2]), glm::vec3(hi[0], hi[1], hi[2]));
  }
};

// A primitive as the builder moves it: 32 bytes, so partitioning streams
// through one array instead of chasing indices into the caller's boxes. The
// input index travels in the two spare lanes as two 16-bit halves stored as
// small whole floats: exact, and never a NaN or a denormal that could slow
// down the arithmetic those lanes take part in.
struct PrimRef {
  Float4 lo;  // x, y, z, index >> 16
  Float4 hi;  // x, y, z, index & 0xffff

  static PrimRef make(const Aabb& b, std::uint32_t index) {
    return PrimRef{Float4{b.lo.x, b.lo.y, b.lo.z, static_cast<float>(index >> 16)},
                   Float4{b.hi.x, b.hi.y, b.hi.z, static_cast<float>(index & 0xffffu)}};
  }
  std::uint32_t index() const {
    return static_cast<std::uint32_t>(lo[3]) << 16 | static_cast<std::uint32_t>(hi[3]);
  }
  Float4 centroid() const { return (lo + hi) * splat4(0.5f); }
};
static_assert(sizeof(PrimRef) == 32);

struct SplitSettings {
  std::uint32_t bins;      // 2..kMaxBins
  std::uint32_t max_leaf;  // 1..gpu::kMaxLeafSize
  float traversal_cost;
  float intersection_cost;
};

inline constexpr std::uint32_t kMinBins = 2;
inline constexpr std::uint32_t kMaxBins = 64;

// A node's primitives refs[begin, end), their bounds and their centroids' bounds.
struct NodeRange {
  std::uint32_t begin = 0, end = 0;
  Box4 bounds;
  Box4 centroids;
};

// Decides a node: false for a leaf; true when refs[range.begin, range.end) has
// been reordered so that [begin, left.end) and [right.begin, end) are the
// children, `left` and `right` describing each.
bool split_node(PrimRef* refs, const NodeRange& range, const SplitSettings& settings,
                NodeRange& left, NodeRange& right);

}  // namespace smoothrt::bvh_detail
