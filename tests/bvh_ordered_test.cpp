// The six near-first copies of the ordered BVH.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "bvh/bvh_ordered.h"

namespace smoothrt {
namespace {

BvhTree random_tree(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f), s(0.01f, 0.5f);
  std::vector<Aabb> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 lo(u(rng), u(rng), u(rng));
    boxes.emplace_back(lo, lo + glm::vec3(s(rng), s(rng), s(rng)));
  }
  return build_bvh(boxes);
}

bool inside(const gpu::BvhNode& child, const gpu::BvhNode& parent) {
  return glm::all(glm::greaterThanEqual(child.bmin, parent.bmin)) &&
         glm::all(glm::lessThanEqual(child.bmax, parent.bmax));
}

TEST(BvhOrdered, SixCopiesOfTheSameTreeEachAValidSkipArray) {
  const BvhTree tree = random_tree(3000, 5);
  const FlatBvh flat = flatten_ordered(tree);
  ASSERT_EQ(flat.nodes.size(), kBvhOrders * tree.nodes.size());
  const std::size_t n = tree.nodes.size();
  std::multiset<std::uint32_t> leaves_of_first;
  for (std::uint32_t order = 0; order < kBvhOrders; ++order) {
    const gpu::BvhNode* copy = flat.nodes.data() + order * n;
    std::multiset<std::uint32_t> leaves;
    std::size_t prims = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      ASSERT_LE(copy[i].skip, n);
      ASSERT_GT(copy[i].skip, i);
      const std::uint32_t count = copy[i].prim_first_and_count & gpu::kLeafCountMask;
      if (count > 0) {
        EXPECT_EQ(copy[i].skip, i + 1) << "a leaf skips to the next node";
        leaves.insert(copy[i].prim_first_and_count);
        prims += count;
      } else {
        // Children i+1 and the first child's skip, both inside i, closing its subtree.
        const std::uint32_t a = i + 1, b = copy[a].skip;
        ASSERT_LT(b, n);
        EXPECT_TRUE(inside(copy[a], copy[i]) && inside(copy[b], copy[i]));
        EXPECT_EQ(copy[b].skip, copy[i].skip);
      }
    }
    EXPECT_EQ(prims, flat.prim_order.size());
    if (order == 0) leaves_of_first = leaves;
    EXPECT_EQ(leaves, leaves_of_first) << "every copy shares the same leaf ranges";
  }
}

TEST(BvhOrdered, EachCopyVisitsTheNearChildFirstForItsDirection) {
  const BvhTree tree = random_tree(500, 9);
  const FlatBvh flat = flatten_ordered(tree);
  const std::size_t n = tree.nodes.size();
  for (std::uint32_t order = 0; order < kBvhOrders; ++order) {
    const int axis = int(order / 2);
    const bool positive = order % 2 == 0;
    const gpu::BvhNode* copy = flat.nodes.data() + order * n;
    for (std::uint32_t i = 0; i < n; ++i) {
      if ((copy[i].prim_first_and_count & gpu::kLeafCountMask) != 0) continue;
      const gpu::BvhNode& first = copy[i + 1];
      const gpu::BvhNode& second = copy[first.skip];
      const float c1 = 0.5f * (first.bmin[axis] + first.bmax[axis]);
      const float c2 = 0.5f * (second.bmin[axis] + second.bmax[axis]);
      EXPECT_TRUE(positive ? c1 <= c2 : c1 >= c2) << "order " << order << " node " << i;
    }
  }
}

TEST(BvhOrdered, DirectionsPickTheirDominantAxisAndSign) {
  EXPECT_EQ(bvh_order_of({1, 0.5f, 0.2f}), 0u);
  EXPECT_EQ(bvh_order_of({-1, 0.5f, 0.2f}), 1u);
  EXPECT_EQ(bvh_order_of({0.1f, 0.9f, -0.2f}), 2u);
  EXPECT_EQ(bvh_order_of({0.1f, -0.9f, -0.2f}), 3u);
  EXPECT_EQ(bvh_order_of({0.1f, 0.2f, 0.3f}), 4u);
  EXPECT_EQ(bvh_order_of({0.1f, 0.2f, -0.3f}), 5u);
}

TEST(BvhOrdered, AnEmptyTreeGivesNoNodes) {
  EXPECT_TRUE(flatten_ordered(BvhTree{}).nodes.empty());
}

}  // namespace
}  // namespace smoothrt
