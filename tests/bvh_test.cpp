// BVH invariants: the builder's tree, the depth-first skip array, and the
// SAH cost, each checked against brute force or hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bvh/aabb.h"
#include "bvh/bvh_builder.h"
#include "bvh/bvh_flatten.h"
#include "gpu_layout/gpu_layout.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Tri {
  glm::vec3 a, b, c;
};

Aabb bounds_of(const Tri& t) {
  Aabb box;
  box.grow(t.a);
  box.grow(t.b);
  box.grow(t.c);
  return box;
}

std::vector<Aabb> bounds_of(const std::vector<Tri>& tris) {
  std::vector<Aabb> boxes;
  boxes.reserve(tris.size());
  for (const Tri& t : tris) {
    boxes.push_back(bounds_of(t));
  }
  return boxes;
}

// Triangles with corners within `size` of a random point in [0, 10]^3.
std::vector<Tri> random_soup(std::size_t n, float size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(0.0f, 10.0f);
  std::uniform_real_distribution<float> off(-size, size);
  std::vector<Tri> tris(n);
  for (Tri& t : tris) {
    const glm::vec3 p(pos(rng), pos(rng), pos(rng));
    t.a = p + glm::vec3(off(rng), off(rng), off(rng));
    t.b = p + glm::vec3(off(rng), off(rng), off(rng));
    t.c = p + glm::vec3(off(rng), off(rng), off(rng));
  }
  return tris;
}

// --- invariant checks -------------------------------------------------------

// Every node is reached once from the root, every primitive index appears in
// exactly one leaf, children lie inside parents and leaves enclose their
// primitives. Reports the first few failures with the node they concern.
void expect_valid_tree(const BvhTree& tree, const std::vector<Aabb>& boxes,
                       std::uint32_t max_leaf) {
  ASSERT_FALSE(tree.nodes.empty());
  ASSERT_EQ(tree.prim_order.size(), boxes.size());
  std::vector<int> node_visits(tree.nodes.size(), 0);
  std::vector<int> prim_leaves(boxes.size(), 0);
  std::vector<std::uint32_t> stack{0};
  int failures = 0;
  while (!stack.empty() && failures < 10) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    ASSERT_LT(i, tree.nodes.size());
    ASSERT_EQ(node_visits[i]++, 0) << "node " << i << " reached twice";
    const BvhTreeNode& node = tree.nodes[i];
    if (node.count == 0) {
      for (const std::uint32_t child : {node.left, node.right}) {
        ASSERT_LT(child, tree.nodes.size());
        if (!node.bounds.contains(tree.nodes[child].bounds)) {
          ADD_FAILURE() << "child " << child << " pokes out of node " << i;
          ++failures;
        }
        stack.push_back(child);
      }
      continue;
    }
    EXPECT_LE(node.count, max_leaf) << "leaf " << i;
    ASSERT_LE(node.first + node.count, tree.prim_order.size()) << "leaf " << i;
    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
      const std::uint32_t prim = tree.prim_order[k];
      ASSERT_LT(prim, boxes.size());
      ++prim_leaves[prim];
      if (!node.bounds.contains(boxes[prim])) {
        ADD_FAILURE() << "primitive " << prim << " pokes out of leaf " << i;
        ++failures;
      }
    }
  }
  for (std::size_t p = 0; p < prim_leaves.size(); ++p) {
    ASSERT_EQ(prim_leaves[p], 1) << "primitive " << p;
  }
  for (std::size_t i = 0; i < node_visits.size(); ++i) {
    ASSERT_EQ(node_visits[i], 1) << "node " << i << " unreachable";
  }
}

Aabb box_of(const gpu::BvhNode& node) { return Aabb(node.bmin, node.bmax); }

// The skip array's structure: children of interior node i are i + 1 and
// nodes[i + 1].skip, both inside i's box; the right child's subtree ends where
// i's does; a leaf skips to the next node; leaf ranges tile prim_order.
void expect_valid_flat(const FlatBvh& flat) {
  const auto size = static_cast<std::uint32_t>(flat.nodes.size());
  ASSERT_GT(size, 0u);
  EXPECT_EQ(flat.nodes[0].skip, size);
  std::uint32_t next_prim = 0;
  for (std::uint32_t i = 0; i < size; ++i) {
    const gpu::BvhNode& node = flat.nodes[i];
    ASSERT_GT(node.skip, i) << "node " << i;
    ASSERT_LE(node.skip, size) << "node " << i;
    const std::uint32_t count = node.prim_first_and_count & gpu::kLeafCountMask;
    if (count > 0) {
      EXPECT_EQ(node.skip, i + 1) << "leaf " << i;
      EXPECT_EQ(node.prim_first_and_count >> gpu::kLeafCountBits, next_prim)
          << "leaf " << i;
      next_prim += count;
      continue;
    }
    ASSERT_EQ(node.prim_first_and_count, 0u) << "interior " << i;
    const std::uint32_t left = i + 1;
    ASSERT_LT(left, size) << "interior " << i;
    const std::uint32_t right = flat.nodes[left].skip;
    ASSERT_LT(right, size) << "interior " << i;
    EXPECT_EQ(flat.nodes[right].skip, node.skip) << "interior " << i;
    EXPECT_TRUE(box_of(node).contains(box_of(flat.nodes[left]))) << "interior " << i;
    EXPECT_TRUE(box_of(node).contains(box_of(flat.nodes[right]))) << "interior " << i;
  }
  EXPECT_EQ(next_prim, flat.prim_order.size());
}

// --- a tiny CPU tracer, independent of the kernel ---------------------------

struct Ray {
  glm::vec3 origin, dir, inv_dir;
};

Ray make_ray(const glm::vec3& origin, const glm::vec3& dir) {
  // Zero components become tiny ones, as in the kernel, so no slab is 0 * inf.
  auto safe_inv = [](float d) {
    return 1.0f / (d >= 0.0f ? std::max(d, 1e-20f) : std::min(d, -1e-20f));
  };
  return Ray{origin, dir, glm::vec3(safe_inv(dir.x), safe_inv(dir.y), safe_inv(dir.z))};
}

struct Hit {
  float t = kInf;
  std::uint32_t prim = gpu::kNoPrim;
};

bool slab_hit(const Ray& r, const Aabb& box, float t_max) {
  const glm::vec3 t0 = (box.lo - r.origin) * r.inv_dir;
  const glm::vec3 t1 = (box.hi - r.origin) * r.inv_dir;
  const glm::vec3 near = glm::min(t0, t1);
  const glm::vec3 far = glm::max(t0, t1);
  const float t_near = std::max(std::max(near.x, near.y), std::max(near.z, 0.0f));
  const float t_far = std::min(std::min(far.x, far.y), std::min(far.z, t_max));
  return t_near <= t_far;
}

// Möller & Trumbore 1997; keeps the nearer hit in `hit`.
void intersect(const Ray& r, const Tri& tri, std::uint32_t prim, Hit& hit) {
  const glm::vec3 e1 = tri.b - tri.a;
  const glm::vec3 e2 = tri.c - tri.a;
  const glm::vec3 p = glm::cross(r.dir, e2);
  const float det = glm::dot(e1, p);
  if (det == 0.0f) {
    return;
  }
  const float inv_det = 1.0f / det;
  const glm::vec3 s = r.origin - tri.a;
  const float u = glm::dot(s, p) * inv_det;
  if (u < 0.0f || u > 1.0f) {
    return;
  }
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(r.dir, q) * inv_det;
  if (v < 0.0f || u + v > 1.0f) {
    return;
  }
  const float t = glm::dot(e2, q) * inv_det;
  if (t > 0.0f && t < hit.t) {
    hit.t = t;
    hit.prim = prim;
  }
}

void trace_tree(const BvhTree& tree, std::uint32_t i, const std::vector<Tri>& tris,
                const Ray& r, Hit& hit) {
  const BvhTreeNode& node = tree.nodes[i];
  if (!slab_hit(r, node.bounds, hit.t)) {
    return;
  }
  if (node.count > 0) {
    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
      intersect(r, tris[tree.prim_order[k]], tree.prim_order[k], hit);
    }
    return;
  }
  trace_tree(tree, node.left, tris, r, hit);
  trace_tree(tree, node.right, tris, r, hit);
}

// The loop of trace_closest in shaders/kernel/traverse.glsl, over triangles
// in flat.prim_order; the hit is mapped back to the input index. A correct
// array only ever moves forward, so a skip that does not is reported rather
// than looped on forever.
Hit trace_flat(const FlatBvh& flat, const std::vector<Tri>& reordered, const Ray& r) {
  Hit hit;
  std::uint32_t i = 0;
  const auto node_count = static_cast<std::uint32_t>(flat.nodes.size());
  while (i < node_count) {
    const gpu::BvhNode& node = flat.nodes[i];
    if (slab_hit(r, box_of(node), hit.t)) {
      const std::uint32_t count = node.prim_first_and_count & gpu::kLeafCountMask;
      const std::uint32_t first = node.prim_first_and_count >> gpu::kLeafCountBits;
      for (std::uint32_t k = first; k < first + count; ++k) {
        intersect(r, reordered[k], k, hit);
      }
      i = i + 1;
    } else if (node.skip > i) {
      i = node.skip;
    } else {
      ADD_FAILURE() << "node " << i << " skips back to " << node.skip;
      break;
    }
  }
  if (hit.prim != gpu::kNoPrim) {
    hit.prim = flat.prim_order[hit.prim];
  }
  return hit;
}

std::vector<Tri> reorder(const std::vector<Tri>& tris,
                         const std::vector<std::uint32_t>& order) {
  std::vector<Tri> out;
  out.reserve(order.size());
  for (const std::uint32_t p : order) {
    out.push_back(tris[p]);
  }
  return out;
}

// Half the rays start anywhere around the soup in any direction; the other
// half aim at a random triangle's centroid, so most of those hit something.
std::vector<Ray> random_rays(std::size_t n, const std::vector<Tri>& tris,
                             std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-5.0f, 15.0f);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  std::uniform_int_distribution<std::size_t> pick(0, tris.size() - 1);
  std::vector<Ray> rays;
  rays.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const glm::vec3 o(pos(rng), pos(rng), pos(rng));
    glm::vec3 d;
    if (k % 2 == 0) {
      d = glm::vec3(gauss(rng), gauss(rng), gauss(rng));
    } else {
      const Tri& t = tris[pick(rng)];
      d = (t.a + t.b + t.c) / 3.0f - o;
    }
    rays.push_back(make_ray(o, d / std::sqrt(glm::dot(d, d))));
  }
  return rays;
}

// --- Aabb -------------------------------------------------------------------

TEST(BvhAabb, DefaultBoxIsEmptyAndHasNoArea) {
  Aabb box;
  EXPECT_TRUE(box.empty());
  EXPECT_EQ(box.surface_area(), 0.0f);
}

TEST(BvhAabb, GrowingAnEmptyBoxGivesTheOtherBox) {
  Aabb box;
  const Aabb other(glm::vec3(-1.0f, 2.0f, 3.0f), glm::vec3(4.0f, 5.0f, 6.0f));
  box.grow(other);
  EXPECT_EQ(box, other);
}

TEST(BvhAabb, PointBoxIsNotEmpty) {
  Aabb box;
  box.grow(glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_FALSE(box.empty());
  EXPECT_EQ(box.surface_area(), 0.0f);
  EXPECT_EQ(box.centroid(), glm::vec3(1.0f, 2.0f, 3.0f));
}

TEST(BvhAabb, SurfaceAreaOfABrickIsTwiceTheSumOfItsFaces) {
  const Aabb box(glm::vec3(0.0f), glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(box.surface_area(), 2.0f * (2.0f + 6.0f + 3.0f));
  EXPECT_EQ(box.centroid(), glm::vec3(0.5f, 1.0f, 1.5f));
}

// --- build_bvh --------------------------------------------------------------

TEST(BvhBuild, EmptyInputGivesNoNodes) {
  const BvhTree tree = build_bvh({});
  EXPECT_TRUE(tree.nodes.empty());
  EXPECT_TRUE(tree.prim_order.empty());
  const FlatBvh flat = flatten_depth_first(tree);
  EXPECT_TRUE(flat.nodes.empty());
  EXPECT_TRUE(flat.prim_order.empty());
  EXPECT_EQ(sah_cost(tree), 0.0);
}

TEST(BvhBuild, SingleTriangleGivesOneLeafThatSkipsToTheEnd) {
  const std::vector<Tri> tris{
      {glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)}};
  const BvhTree tree = build_bvh(bounds_of(tris));
  ASSERT_EQ(tree.nodes.size(), 1u);
  EXPECT_EQ(tree.nodes[0].count, 1u);
  EXPECT_EQ(tree.nodes[0].bounds, bounds_of(tris[0]));
  const FlatBvh flat = flatten_depth_first(tree);
  ASSERT_EQ(flat.nodes.size(), 1u);
  EXPECT_EQ(flat.nodes[0].skip, 1u);
  EXPECT_EQ(flat.nodes[0].prim_first_and_count, 0u << gpu::kLeafCountBits | 1u);
  EXPECT_EQ(flat.prim_order, std::vector<std::uint32_t>{0});
}

TEST(BvhBuild, EveryPrimitiveIsInExactlyOneLeafAndInsideIt) {
  for (const std::size_t n : {2u, 3u, 17u, 1000u, 50000u}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const std::vector<Aabb> boxes = bounds_of(random_soup(n, 0.2f, 7));
    expect_valid_tree(build_bvh(boxes), boxes, 4);
  }
}

TEST(BvhBuild, RootBoxIsTheUnionOfAllPrimitives) {
  const std::vector<Aabb> boxes = bounds_of(random_soup(3000, 0.5f, 11));
  Aabb all;
  for (const Aabb& b : boxes) {
    all.grow(b);
  }
  EXPECT_EQ(build_bvh(boxes).nodes[0].bounds, all);
}

TEST(BvhBuild, LeavesRespectTheRequestedMaximumSize) {
  const std::vector<Aabb> boxes = bounds_of(random_soup(5000, 2.0f, 3));
  for (const std::uint32_t max_leaf : {1u, 2u, 4u, 8u, 15u}) {
    SCOPED_TRACE("max_leaf_size = " + std::to_string(max_leaf));
    BvhBuildOptions options;
    options.max_leaf_size = max_leaf;
    options.intersection_cost = 0.01f;  // make leaves attractive, so the limit binds
    expect_valid_tree(build_bvh(boxes, options), boxes, max_leaf);
  }
}

TEST(BvhBuild, ThousandIdenticalTrianglesGiveLeavesOfAtMostFifteen) {
  const Tri t{glm::vec3(1.0f), glm::vec3(2.0f, 1.0f, 1.0f), glm::vec3(1.0f, 2.0f, 1.0f)};
  const std::vector<Aabb> boxes = bounds_of(std::vector<Tri>(1000, t));
  for (const std::uint32_t max_leaf : {4u, 15u, 64u, 1000u}) {
    SCOPED_TRACE("max_leaf_size = " + std::to_string(max_leaf));
    BvhBuildOptions options;
    options.max_leaf_size = max_leaf;
    const BvhTree tree = build_bvh(boxes, options);
    expect_valid_tree(tree, boxes, std::min(max_leaf, gpu::kMaxLeafSize));
    expect_valid_flat(flatten_depth_first(tree));
  }
}

TEST(BvhBuild, ZeroSizeBoxesAreBuiltLikeAnyOther) {
  std::vector<Aabb> boxes;
  for (const Tri& t : random_soup(2000, 0.0f, 5)) {
    boxes.push_back(bounds_of(t));
  }
  ASSERT_EQ(boxes[0].surface_area(), 0.0f);
  const BvhTree tree = build_bvh(boxes);
  expect_valid_tree(tree, boxes, 4);
  expect_valid_flat(flatten_depth_first(tree));
}

TEST(BvhBuild, PrimitivesOnALineGiveAZeroAreaTree) {
  std::vector<Aabb> boxes;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 p(static_cast<float>(i % 37), 0.0f, 0.0f);
    boxes.emplace_back(p, p + glm::vec3(0.5f, 0.0f, 0.0f));
  }
  const BvhTree tree = build_bvh(boxes);
  expect_valid_tree(tree, boxes, 4);
  EXPECT_EQ(tree.nodes[0].bounds.surface_area(), 0.0f);
  EXPECT_TRUE(std::isfinite(sah_cost(tree)));
}

TEST(BvhBuild, NonFiniteBoxesStillLandInExactlyOneLeaf) {
  std::vector<Aabb> boxes = bounds_of(random_soup(200, 0.5f, 13));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  boxes[3] = Aabb(glm::vec3(nan), glm::vec3(nan));
  boxes[50] = Aabb();  // empty
  boxes[51] = Aabb(glm::vec3(-kInf), glm::vec3(kInf));
  const BvhTree tree = build_bvh(boxes);
  // They count as points at the origin, which the root then encloses.
  std::vector<Aabb> as_built = boxes;
  for (const std::size_t i : {3u, 50u, 51u}) {
    as_built[i] = Aabb(glm::vec3(0.0f), glm::vec3(0.0f));
  }
  expect_valid_tree(tree, as_built, 4);
  EXPECT_TRUE(std::isfinite(tree.nodes[0].bounds.surface_area()));
}

TEST(BvhBuild, OutputIsIdenticalForAnyThreadCount) {
  // Enough primitives for the top levels to hand out many subtrees.
  const std::vector<Aabb> boxes = bounds_of(random_soup(150000, 0.05f, 17));
  BvhBuildOptions options;
  options.threads = 1;
  const BvhTree one = build_bvh(boxes, options);
  for (const std::uint32_t threads : {2u, 3u, 8u}) {
    SCOPED_TRACE("threads = " + std::to_string(threads));
    options.threads = threads;
    const BvhTree many = build_bvh(boxes, options);
    ASSERT_EQ(many.nodes.size(), one.nodes.size());
    EXPECT_EQ(many.prim_order, one.prim_order);
    for (std::size_t i = 0; i < one.nodes.size(); ++i) {
      const BvhTreeNode& a = one.nodes[i];
      const BvhTreeNode& b = many.nodes[i];
      ASSERT_TRUE(a.bounds == b.bounds && a.left == b.left && a.right == b.right &&
                  a.first == b.first && a.count == b.count)
          << "node " << i;
    }
  }
  expect_valid_tree(one, boxes, 4);
}

TEST(BvhBuild, SeparatedBoxesAreSplitAndOverlappingOnesShareALeaf) {
  const Aabb a(glm::vec3(0.0f), glm::vec3(1.0f));
  const Aabb b(glm::vec3(2.0f, 0.0f, 0.0f), glm::vec3(3.0f, 1.0f, 1.0f));
  const std::vector<Aabb> apart{b, a};
  const BvhTree split = build_bvh(apart);
  ASSERT_EQ(split.nodes.size(), 3u);
  EXPECT_EQ(split.nodes[0].count, 0u);
  // The left child is the one with the lower centroids.
  EXPECT_EQ(split.nodes[split.nodes[0].left].bounds, a);
  EXPECT_EQ(split.nodes[split.nodes[0].right].bounds, b);

  const std::vector<Aabb> together{a, a};
  const BvhTree leaf = build_bvh(together);
  ASSERT_EQ(leaf.nodes.size(), 1u);
  EXPECT_EQ(leaf.nodes[0].count, 2u);
}

// --- flatten_depth_first ----------------------------------------------------

TEST(BvhFlatten, ChildBoxesLieInsideTheirParentsAndSkipsCloseEverySubtree) {
  for (const std::size_t n : {2u, 5u, 100u, 20000u}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const BvhTree tree = build_bvh(bounds_of(random_soup(n, 0.3f, 19)));
    const FlatBvh flat = flatten_depth_first(tree);
    EXPECT_EQ(flat.nodes.size(), tree.nodes.size());
    expect_valid_flat(flat);
  }
}

TEST(BvhFlatten, HandBuiltTreeGetsKnownSkipsAndLeafCodes) {
  // Root 0 with leaves 2 (left, primitives 1..2 of prim_order) and 1 (right, 0).
  BvhTree tree;
  tree.nodes.resize(3);
  tree.nodes[0].bounds = Aabb(glm::vec3(0.0f), glm::vec3(3.0f));
  tree.nodes[0].left = 2;
  tree.nodes[0].right = 1;
  tree.nodes[1].bounds = Aabb(glm::vec3(2.0f), glm::vec3(3.0f));
  tree.nodes[1].first = 0;
  tree.nodes[1].count = 1;
  tree.nodes[2].bounds = Aabb(glm::vec3(0.0f), glm::vec3(1.0f));
  tree.nodes[2].first = 1;
  tree.nodes[2].count = 2;
  tree.prim_order = {7, 8, 9};
  const FlatBvh flat = flatten_depth_first(tree);
  ASSERT_EQ(flat.nodes.size(), 3u);
  EXPECT_EQ(flat.nodes[0].skip, 3u);
  EXPECT_EQ(flat.nodes[0].prim_first_and_count, 0u);
  EXPECT_EQ(flat.nodes[1].skip, 2u);
  EXPECT_EQ(flat.nodes[1].bmax, glm::vec3(1.0f));
  EXPECT_EQ(flat.nodes[1].prim_first_and_count, 0u << gpu::kLeafCountBits | 2u);
  EXPECT_EQ(flat.nodes[2].skip, 3u);
  EXPECT_EQ(flat.nodes[2].prim_first_and_count, 2u << gpu::kLeafCountBits | 1u);
  // Primitives follow the leaves in traversal order.
  EXPECT_EQ(flat.prim_order, (std::vector<std::uint32_t>{8, 9, 7}));
}

TEST(BvhFlatten, SkipLoopFindsTheSameClosestHitAsRecursiveTraversal) {
  const std::vector<Tri> tris = random_soup(3000, 0.4f, 23);
  const BvhTree tree = build_bvh(bounds_of(tris));
  const FlatBvh flat = flatten_depth_first(tree);
  const std::vector<Tri> reordered = reorder(tris, flat.prim_order);
  int hits = 0;
  int mismatches = 0;
  const std::vector<Ray> rays = random_rays(10000, tris, 29);
  for (std::size_t k = 0; k < rays.size() && mismatches < 10; ++k) {
    Hit expected;
    trace_tree(tree, 0, tris, rays[k], expected);
    const Hit got = trace_flat(flat, reordered, rays[k]);
    if (got.prim != expected.prim || got.t != expected.t) {
      ADD_FAILURE() << "ray " << k << ": skip loop hit " << got.prim << " at " << got.t
                    << ", recursion hit " << expected.prim << " at " << expected.t;
      ++mismatches;
    }
    hits += expected.prim != gpu::kNoPrim;
  }
  // Make sure the comparison was not between two misses everywhere.
  EXPECT_GT(hits, 4000);
}

TEST(BvhFlatten, SkipLoopFindsTheSameClosestHitAsBruteForce) {
  const std::vector<Tri> tris = random_soup(1500, 0.6f, 31);
  const FlatBvh flat = flatten_depth_first(build_bvh(bounds_of(tris)));
  const std::vector<Tri> reordered = reorder(tris, flat.prim_order);
  int mismatches = 0;
  const std::vector<Ray> rays = random_rays(3000, tris, 37);
  for (std::size_t k = 0; k < rays.size() && mismatches < 10; ++k) {
    Hit expected;
    for (std::uint32_t p = 0; p < tris.size(); ++p) {
      intersect(rays[k], tris[p], p, expected);
    }
    const Hit got = trace_flat(flat, reordered, rays[k]);
    // Only t: of two triangles at the very same distance either may win.
    if (got.t != expected.t) {
      ADD_FAILURE() << "ray " << k << ": skip loop hit " << got.prim << " at " << got.t
                    << ", brute force hit " << expected.prim << " at " << expected.t;
      ++mismatches;
    }
  }
}

TEST(BvhFlatten, RejectsALeafLargerThanTheGpuNodeHolds) {
  BvhTree tree;
  tree.nodes.resize(1);
  tree.nodes[0].bounds = Aabb(glm::vec3(0.0f), glm::vec3(1.0f));
  tree.nodes[0].count = gpu::kMaxLeafSize + 1;
  tree.prim_order.resize(gpu::kMaxLeafSize + 1);
  EXPECT_THROW(flatten_depth_first(tree), InputError);
}

TEST(BvhFlatten, RejectsATreeWhoseChildLinksFormACycle) {
  BvhTree tree;
  tree.nodes.resize(3);
  tree.nodes[0].left = 1;
  tree.nodes[0].right = 2;
  tree.nodes[1].left = 0;  // back to the root
  tree.nodes[1].right = 2;
  tree.nodes[2].count = 1;
  tree.prim_order = {0};
  EXPECT_THROW(flatten_depth_first(tree), std::invalid_argument);
}

// --- sah_cost ---------------------------------------------------------------

TEST(BvhSah, CostOfTwoSeparatedUnitCubesIsThirteenSevenths) {
  // Root [0,3]x[0,1]x[0,1] has area 2 (3 + 1 + 3) = 14, each leaf cube 6:
  // Ct 14/14 + Ci (6 + 6)/14 = 1 + 6/7.
  const std::vector<Aabb> boxes{
      Aabb(glm::vec3(0.0f), glm::vec3(1.0f)),
      Aabb(glm::vec3(2.0f, 0.0f, 0.0f), glm::vec3(3.0f, 1.0f, 1.0f))};
  const BvhTree tree = build_bvh(boxes);
  ASSERT_EQ(tree.nodes.size(), 3u);
  EXPECT_DOUBLE_EQ(sah_cost(tree), 13.0 / 7.0);
  // With Ct = 2, Ci = 0.5: 2 + 0.5 * 12/14.
  BvhBuildOptions options;
  options.traversal_cost = 2.0f;
  options.intersection_cost = 0.5f;
  EXPECT_DOUBLE_EQ(sah_cost(tree, options), 2.0 + 3.0 / 7.0);
}

TEST(BvhSah, CostOfASingleLeafIsItsPrimitiveCount) {
  const Aabb cube(glm::vec3(0.0f), glm::vec3(1.0f));
  const BvhTree tree = build_bvh(std::vector<Aabb>{cube, cube, cube});
  ASSERT_EQ(tree.nodes.size(), 1u);
  EXPECT_DOUBLE_EQ(sah_cost(tree), 3.0);
}

TEST(BvhSah, SahBuildBeatsAnObjectMedianTreeOnClusteredInput) {
  // Two tight clusters far apart plus a sprinkle: the SAH separates the
  // clusters first, which a median split by count does not.
  std::vector<Tri> tris = random_soup(4000, 0.05f, 41);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const float shift = i % 10 == 0 ? 0.0f : (i % 2 == 0 ? -100.0f : 100.0f);
    for (glm::vec3* v : {&tris[i].a, &tris[i].b, &tris[i].c}) {
      v->x = (i % 10 == 0) ? v->x * 20.0f - 100.0f : v->x * 0.1f + shift;
    }
  }
  const std::vector<Aabb> boxes = bounds_of(tris);
  const BvhTree sah = build_bvh(boxes);
  // Costs that make the SAH always prefer a leaf force median splits everywhere.
  BvhBuildOptions median;
  median.traversal_cost = 1.0e9f;
  const BvhTree med = build_bvh(boxes, median);
  expect_valid_tree(med, boxes, 4);
  EXPECT_LT(sah_cost(sah), sah_cost(med));
}

}  // namespace
}  // namespace smoothrt
