// The wide tree: the canonical binary tree (bvh_builder.h) collapsed into
// nodes of up to four children, still free of any GPU layout; bvh_flatten.h
// turns it into the array the kernel walks.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bvh/bvh_builder.h"

namespace smoothrt {

// count == 0: an interior node with child_count children (indices into
// WideTree::nodes); count > 0: a leaf of prim_order[first, first + count).
struct WideTreeNode {
  Aabb bounds;
  std::uint32_t child_count = 0;
  std::array<std::uint32_t, 4> child{};
  std::uint32_t first = 0, count = 0;
};

struct WideTree {
  std::vector<WideTreeNode> nodes;  // nodes[0] is the root, always interior; empty for no primitives
  std::vector<std::uint32_t> prim_order;  // as BvhTree::prim_order
};

// Collapses the binary tree into one of at most `width` (2 to 4) children
// per node, the way Embree and tinybvh do: a node starts with its two
// children and, while it has room, replaces the interior child of largest
// surface area (the one a ray most likely enters) by that child's two
// children. Leaves are kept as they are; a tree that is a single leaf gets an
// interior root with that one child, so the kernel always starts at a node.
// Width 2 gives the binary tree itself in the same node format.
WideTree collapse_bvh(const BvhTree& tree, std::uint32_t width);

}  // namespace smoothrt
