#include "bvh/bvh_ordered.h"

#include <cmath>

#include "bvh/huge_pages.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

constexpr std::uint32_t kMaxLeafFirst = 0xFFFFFFFFu >> gpu::kLeafCountBits;

// Leaf ranges in prim_order, assigned once in the +x walk so every copy
// shares them.
struct LeafRanges {
  std::vector<std::uint32_t> first;  // per tree node, for leaves
  std::vector<std::uint32_t> prim_order;
};

// The child a ray along `order` meets first: the one whose box centre lies
// lower on the axis for a positive direction, higher for a negative one.
bool right_first(const BvhTree& tree, const BvhTreeNode& node, std::uint32_t order) {
  const int axis = int(order / 2);
  const float l = tree.nodes[node.left].bounds.centroid()[axis];
  const float r = tree.nodes[node.right].bounds.centroid()[axis];
  return (order % 2 == 0) ? r < l : r > l;
}

// Node count of every subtree, by an explicit post-order walk.
std::vector<std::uint32_t> subtree_sizes(const BvhTree& tree) {
  std::vector<std::uint32_t> size(tree.nodes.size(), 1);
  std::vector<std::pair<std::uint32_t, bool>> stack{{0u, false}};
  while (!stack.empty()) {
    auto [n, children_done] = stack.back();
    stack.pop_back();
    const BvhTreeNode& node = tree.nodes[n];
    if (node.count > 0) continue;
    if (children_done) {
      size[n] = 1 + size[node.left] + size[node.right];
    } else {
      stack.push_back({n, true});
      stack.push_back({node.left, false});
      stack.push_back({node.right, false});
    }
  }
  return size;
}

// Appends one depth-first copy for `order`; the +x copy (order 0) also
// assigns the leaf ranges the others reuse.
void emit_order(const BvhTree& tree, std::uint32_t order,
                const std::vector<std::uint32_t>& subtree_size, LeafRanges& leaves,
                std::vector<gpu::BvhNode>& out) {
  const std::size_t base = out.size();
  std::vector<std::uint32_t> stack{0u};
  while (!stack.empty()) {
    const std::uint32_t n = stack.back();
    stack.pop_back();
    const BvhTreeNode& node = tree.nodes[n];
    const auto index = static_cast<std::uint32_t>(out.size() - base);
    gpu::BvhNode g{};
    g.bmin = node.bounds.lo;
    g.bmax = node.bounds.hi;
    g.skip = index + subtree_size[n];  // pre-order: the subtree is the next size[n] nodes
    if (node.count > 0) {
      if (node.count > gpu::kMaxLeafSize)
        throw InputError("BVH leaf of " + std::to_string(node.count) + " triangles (at most " +
                         std::to_string(gpu::kMaxLeafSize) + ")");
      if (order == 0) {
        leaves.first[n] = static_cast<std::uint32_t>(leaves.prim_order.size());
        for (std::uint32_t k = 0; k < node.count; ++k)
          leaves.prim_order.push_back(tree.prim_order[node.first + k]);
      }
      if (leaves.first[n] > kMaxLeafFirst)
        throw InputError("too many triangles for the BVH node format (2^28 at most)");
      g.prim_first_and_count = leaves.first[n] << gpu::kLeafCountBits | node.count;
    } else {
      const bool swap = right_first(tree, node, order);
      stack.push_back(swap ? node.left : node.right);  // popped second
      stack.push_back(swap ? node.right : node.left);  // popped first
    }
    out.push_back(g);
  }
}

}  // namespace

FlatBvh flatten_ordered(const BvhTree& tree) {
  FlatBvh flat;
  if (tree.nodes.empty()) return flat;
  LeafRanges leaves;
  leaves.first.assign(tree.nodes.size(), 0);
  leaves.prim_order.reserve(tree.prim_order.size());
  flat.nodes.reserve(tree.nodes.size() * kBvhOrders);
  bvh_detail::advise_huge_pages(flat.nodes.data(), flat.nodes.capacity() * sizeof(gpu::BvhNode));
  const std::vector<std::uint32_t> sizes = subtree_sizes(tree);
  for (std::uint32_t order = 0; order < kBvhOrders; ++order)
    emit_order(tree, order, sizes, leaves, flat.nodes);
  flat.prim_order = std::move(leaves.prim_order);
  return flat;
}

std::uint32_t bvh_order_of(const glm::vec3& d) {
  const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  const std::uint32_t axis = (ax >= ay && ax >= az) ? 0u : (ay >= az ? 1u : 2u);
  return 2u * axis + (d[int(axis)] < 0.0f ? 1u : 0u);
}

}  // namespace smoothrt
