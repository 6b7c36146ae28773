// Depth-first flattening with skip indices (Smits 1998, "Efficiency issues
// for ray tracing"): the stackless loop of traverse.glsl goes to i + 1 when
// node i's box is hit and to nodes[i].skip when it is missed.
#include "bvh/bvh_flatten.h"

#include <stdexcept>
#include <string>

#include "util/huge_pages.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// Largest `first` the node's 28 high bits can hold.
constexpr std::uint32_t kMaxLeafFirst = 0xFFFFFFFFu >> gpu::kLeafCountBits;

// Visits the tree depth first, left child first, calling visit(tree_index,
// left_sibling) where left_sibling is the position in visiting order of the
// node's left sibling, or kNone for a root or a left child. Iterative, so a
// degenerate tree of any depth cannot overflow the call stack; a node reached
// twice (a cycle, or shared children) is reported rather than looped on.
template <typename Visit>
void depth_first(const BvhTree& tree, Visit&& visit) {
  if (tree.nodes.empty()) {
    return;
  }
  struct Entry {
    std::uint32_t node;
    std::uint32_t left_sibling;
  };
  std::vector<bool> seen(tree.nodes.size(), false);
  std::vector<Entry> stack{{0, kNone}};
  std::uint32_t position = 0;
  while (!stack.empty()) {
    const Entry e = stack.back();
    stack.pop_back();
    if (e.node >= tree.nodes.size() || seen[e.node]) {
      throw std::invalid_argument("flatten_depth_first: tree node " +
                                  std::to_string(e.node) +
                                  " is out of range or reached twice");
    }
    seen[e.node] = true;
    visit(e.node, e.left_sibling);
    const BvhTreeNode& node = tree.nodes[e.node];
    if (node.count == 0) {
      stack.push_back({node.right, position + 1});
      stack.push_back({node.left, kNone});
    }
    ++position;
  }
}

}  // namespace

FlatBvh flatten_depth_first(const BvhTree& tree) {
  FlatBvh flat;
  flat.nodes.reserve(tree.nodes.size());
  advise_huge_pages(flat.nodes.data(), tree.nodes.size() * sizeof(gpu::BvhNode));
  flat.prim_order.reserve(tree.prim_order.size());

  // Emit the nodes in depth-first order. A left child's subtree ends where its
  // right sibling starts, so that sibling's position is the left child's skip;
  // leaves take their primitives in the order they are met, so the reordered
  // triangles are read front to back during traversal.
  depth_first(tree, [&](std::uint32_t index, std::uint32_t left_sibling) {
    const auto k = static_cast<std::uint32_t>(flat.nodes.size());
    if (left_sibling != kNone) {
      flat.nodes[left_sibling].skip = k;
    }
    const BvhTreeNode& node = tree.nodes[index];
    gpu::BvhNode& out = flat.nodes.emplace_back();
    out.bmin = node.bounds.lo;
    out.bmax = node.bounds.hi;
    out.skip = kNone;
    out.prim_first_and_count = 0;
    if (node.count == 0) {
      return;
    }
    if (node.count > gpu::kMaxLeafSize) {
      throw InputError("BVH leaf holds " + std::to_string(node.count) +
                       " primitives; a GPU node holds at most " +
                       std::to_string(gpu::kMaxLeafSize));
    }
    if (node.first > tree.prim_order.size() ||
        node.count > tree.prim_order.size() - node.first) {
      throw std::invalid_argument("flatten_depth_first: leaf range outside prim_order");
    }
    const auto first = static_cast<std::uint32_t>(flat.prim_order.size());
    if (first > kMaxLeafFirst) {
      throw InputError("scene has more than " + std::to_string(kMaxLeafFirst) +
                       " triangles, more than a BVH node can address");
    }
    out.prim_first_and_count = first << gpu::kLeafCountBits | node.count;
    flat.prim_order.insert(flat.prim_order.end(), tree.prim_order.begin() + node.first,
                           tree.prim_order.begin() + node.first + node.count);
  });

  // A right child's subtree ends where its parent's does. Parents come first
  // in the array, so one forward sweep hands every skip down; the root's
  // subtree is the whole array.
  const auto size = static_cast<std::uint32_t>(flat.nodes.size());
  if (size > 0) {
    flat.nodes[0].skip = size;
  }
  for (std::uint32_t i = 0; i < size; ++i) {
    if (flat.nodes[i].prim_first_and_count == 0) {
      flat.nodes[flat.nodes[i + 1].skip].skip = flat.nodes[i].skip;
    }
  }
  return flat;
}

double sah_cost(const BvhTree& tree, const BvhBuildOptions& options) {
  if (tree.nodes.empty()) {
    return 0.0;
  }
  const auto root_area = static_cast<double>(tree.nodes[0].bounds.surface_area());
  double interior = 0.0;
  double leaves = 0.0;
  depth_first(tree, [&](std::uint32_t index, std::uint32_t) {
    const BvhTreeNode& node = tree.nodes[index];
    const double area =
        root_area > 0.0 ? static_cast<double>(node.bounds.surface_area()) : 1.0;
    if (node.count == 0) {
      interior += area;
    } else {
      leaves += area * node.count;
    }
  });
  const double norm = root_area > 0.0 ? root_area : 1.0;
  return (static_cast<double>(options.traversal_cost) * interior +
          static_cast<double>(options.intersection_cost) * leaves) /
         norm;
}

}  // namespace smoothrt
