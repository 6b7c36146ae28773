#include "bvh/bvh_collapse.h"

#include <stdexcept>
#include <string>

#include "gpu_layout/gpu_layout.h"
#include "util/huge_pages.h"

namespace smoothrt {

WideTree collapse_bvh(const BvhTree& tree, std::uint32_t width) {
  if (width < 2 || width > gpu::kBvhWidth) {
    throw std::invalid_argument("collapse_bvh: width " + std::to_string(width) +
                                " is not between 2 and " + std::to_string(gpu::kBvhWidth));
  }
  WideTree wide;
  wide.prim_order = tree.prim_order;
  if (tree.nodes.empty()) {
    return wide;
  }
  auto binary = [&](std::uint32_t i) -> const BvhTreeNode& {
    if (i >= tree.nodes.size()) {
      throw std::invalid_argument("collapse_bvh: tree node " + std::to_string(i) +
                                  " is out of range");
    }
    return tree.nodes[i];
  };

  // Work list of (binary node, the wide node it becomes). Each binary node is
  // reached once from its parent, so the list ends; a cycle in a broken tree
  // would grow it without end, which the size check turns into an error.
  struct Work {
    std::uint32_t binary, wide;
  };
  std::vector<Work> work{{0, 0}};
  const std::size_t most = tree.nodes.size() + 1;  // never more than the binary tree's, plus a root
  wide.nodes.reserve(most);
  advise_huge_pages(wide.nodes.data(), most * sizeof(WideTreeNode));
  wide.nodes.emplace_back();
  while (!work.empty()) {
    const Work w = work.back();
    work.pop_back();
    if (wide.nodes.size() > 2 * tree.nodes.size()) {
      throw std::invalid_argument("collapse_bvh: the binary tree's links form a cycle");
    }
    const BvhTreeNode& b = binary(w.binary);
    // The children so far, and for each the area that ranks it for opening:
    // its surface area if interior, -1 (never chosen) if a leaf.
    std::array<std::uint32_t, 4> kids{};
    std::array<float, 4> rank{};
    auto opening_rank = [&](std::uint32_t i) {
      const BvhTreeNode& c = binary(i);
      return c.count == 0 ? c.bounds.surface_area() : -1.0f;
    };
    std::uint32_t n = 0;
    if (b.count > 0) {
      kids[n] = w.binary;  // the root is a leaf: one child
      rank[n++] = -1.0f;
    } else {
      kids[n] = b.left;
      rank[n++] = opening_rank(b.left);
      kids[n] = b.right;
      rank[n++] = opening_rank(b.right);
    }
    while (n < width) {
      // The interior child of largest area, the first of equals.
      std::uint32_t open = n;
      float open_rank = -1.0f;
      for (std::uint32_t k = 0; k < n; ++k) {
        if (rank[k] > open_rank) {
          open = k;
          open_rank = rank[k];
        }
      }
      if (open == n) {
        break;
      }
      // Left child in place, right child just after it: the binary tree's
      // left-to-right order survives.
      const BvhTreeNode& c = binary(kids[open]);
      for (std::uint32_t k = n; k > open + 1; --k) {
        kids[k] = kids[k - 1];
        rank[k] = rank[k - 1];
      }
      kids[open] = c.left;
      rank[open] = opening_rank(c.left);
      kids[open + 1] = c.right;
      rank[open + 1] = opening_rank(c.right);
      ++n;
    }
    WideTreeNode& node = wide.nodes[w.wide];
    node.bounds = b.bounds;
    node.child_count = n;
    const auto first_child = static_cast<std::uint32_t>(wide.nodes.size());
    for (std::uint32_t k = 0; k < n; ++k) {
      const BvhTreeNode& c = binary(kids[k]);
      wide.nodes[w.wide].child[k] = first_child + k;
      WideTreeNode& child = wide.nodes.emplace_back();  // invalidates `node`
      child.bounds = c.bounds;
      if (c.count > 0) {
        child.first = c.first;
        child.count = c.count;
      }
    }
    // Interior children onto the work list last first, so that the first is
    // collapsed next: the order the builder laid the binary nodes out in and
    // flatten_wide reads the wide ones in, which then stream from memory
    // instead of missing the cache at every node.
    for (std::uint32_t k = n; k-- > 0;) {
      if (tree.nodes[kids[k]].count == 0) work.push_back({kids[k], first_child + k});
    }
  }
  return wide;
}

}  // namespace smoothrt
