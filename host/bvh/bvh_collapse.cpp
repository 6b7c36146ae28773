#include "bvh/bvh_collapse.h"

#include <stdexcept>
#include <string>

#include "gpu_layout/gpu_layout.h"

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
  wide.nodes.reserve(tree.nodes.size() + 1);  // never more than the binary tree's, plus a root
  wide.nodes.emplace_back();
  while (!work.empty()) {
    const Work w = work.back();
    work.pop_back();
    if (wide.nodes.size() > 2 * tree.nodes.size()) {
      throw std::invalid_argument("collapse_bvh: the binary tree's links form a cycle");
    }
    const BvhTreeNode& b = binary(w.binary);
    std::array<std::uint32_t, 4> kids{};
    std::uint32_t n = 0;
    if (b.count > 0) {
      kids[n++] = w.binary;  // the root is a leaf: one child
    } else {
      kids[n++] = b.left;
      kids[n++] = b.right;
    }
    while (n < width) {
      std::uint32_t open = n;
      float open_area = -1.0f;
      for (std::uint32_t k = 0; k < n; ++k) {
        const BvhTreeNode& c = binary(kids[k]);
        if (c.count == 0 && c.bounds.surface_area() > open_area) {
          open = k;
          open_area = c.bounds.surface_area();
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
      }
      kids[open] = c.left;
      kids[open + 1] = c.right;
      ++n;
    }
    WideTreeNode& node = wide.nodes[w.wide];
    node.bounds = b.bounds;
    node.child_count = n;
    for (std::uint32_t k = 0; k < n; ++k) {
      const BvhTreeNode& c = binary(kids[k]);
      const auto index = static_cast<std::uint32_t>(wide.nodes.size());
      wide.nodes[w.wide].child[k] = index;
      WideTreeNode& child = wide.nodes.emplace_back();  // invalidates `node`
      child.bounds = c.bounds;
      if (c.count > 0) {
        child.first = c.first;
        child.count = c.count;
      } else {
        work.push_back({kids[k], index});
      }
    }
  }
  return wide;
}

}  // namespace smoothrt
