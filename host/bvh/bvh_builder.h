// Binned SAH construction of the canonical binary BVH. The tree knows
// nothing of the GPU layout; bvh_flatten.h turns it into the skip array.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bvh/aabb.h"

namespace smoothrt {

struct BvhBuildOptions {
  // Bins per axis for the SAH sweep (Wald 2007 uses 16-32); clamped to [2, 64].
  std::uint32_t bins = 16;
  // Leaves never hold more than this, nor more than gpu::kMaxLeafSize (4, the
  // 2-bit count of a GPU node's child word); 0 is treated as 1.
  std::uint32_t max_leaf_size = 4;
  float traversal_cost = 1.0f;     // Ct: one box test
  float intersection_cost = 1.0f;  // Ci: one primitive test
  // Worker threads: the top levels' halves are built on threads of their own,
  // and the subtrees below them (of at most 16K primitives) shared out; 0
  // means one per hardware thread, the default. The tree is bit-identical for
  // every value. On the two-core development machine two threads build 970k
  // triangles in 200-250 ms against 270-330 ms on one.
  std::uint32_t threads = 0;
};

// One node of the canonical tree. `count` tells which half of the fields
// mean something: count == 0 is an interior node (left, right), count > 0 a
// leaf (first, count).
struct BvhTreeNode {
  Aabb bounds;
  std::uint32_t left = 0, right = 0;   // interior: child indices into BvhTree::nodes
  std::uint32_t first = 0, count = 0;  // leaf: range in BvhTree::prim_order
};

struct BvhTree {
  std::vector<BvhTreeNode> nodes;  // nodes[0] is the root; empty for no primitives
  std::vector<std::uint32_t>
      prim_order;  // leaf ranges index this; values are input indices
};

// Builds a BVH over the primitives' boxes (Wald 2007, "On fast Construction of
// SAH-based Bounding Volume Hierarchies"): at each node, bin the centroids on
// all three axes, take the cheapest bin boundary by the SAH, and stop where a
// leaf is cheaper. A node that must split although the SAH prefers a leaf (more
// than max_leaf_size primitives), or whose centroids all coincide, is split at
// the object median instead, so every leaf respects the limit.
//
// Boxes should be finite and non-empty. One that is not (a triangle with a NaN
// vertex) is treated as a point at the origin: it still lands in exactly one
// leaf, and cannot poison its neighbours' bounds.
//
// Deterministic: the same input and options (threads aside) give the same bits.
BvhTree build_bvh(std::span<const Aabb> prim_bounds, const BvhBuildOptions& options = {});

}  // namespace smoothrt
