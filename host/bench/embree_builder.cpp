// Embree's own SAH builder (rtcBuildBVH) over exactly the triangle boxes our
// builder gets, turned into a BvhTree so that one function, sah_cost(),
// judges both trees: the "SAH <= 1.03x Embree's builder" target of the
// performance issue, on equal terms (binary nodes, leaves of at most
// BvhBuildOptions::max_leaf_size, Ct = Ci = 1, the same thread count).
//
// Embree 3.13's rtcBuildBVH runs its binned SAH builder for
// RTC_BUILD_QUALITY_MEDIUM, and for HIGH too unless it is given a
// splitPrimitive callback and spare primitive capacity, when it runs its
// spatial-split (SBVH) builder instead. HIGH without splits would measure the
// MEDIUM code twice, so HIGH here is the spatial-split build: triangles may
// then sit in several leaves, which our builder never does, so it is a figure
// to read beside ours, not the target's comparison.
#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <new>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "bvh/aabb.h"
#include "bvh/bvh_builder.h"
#include "bvh/bvh_collapse.h"
#include "bvh/bvh_sah.h"
#include "bench/bench_clock.h"
#include "bench/embree_compare.h"
#include "bench/embree_handles.h"
#include "util/errors.h"

namespace smoothrt::benchmarks {
namespace {

// The builder's nodes, allocated by the callbacks on Embree's threads with
// rtcThreadLocalAlloc (so no locking), and copied into a BvhTree once the
// build is over. Both kinds start with a TmpNode, which says which one it is.
struct TmpNode {
  std::uint32_t leaf_count = 0;  // 0: a TmpInner; otherwise a TmpLeaf with this many ids
};

struct TmpInner {
  TmpNode head;
  std::uint32_t child_count = 0;  // as Embree reported it; at most the branching factor asked
  Aabb bounds[4];
  const TmpNode* child[4] = {nullptr, nullptr, nullptr, nullptr};
};

// The leaf's primitive ids follow it in the same allocation.
struct TmpLeaf {
  TmpNode head;
  std::uint32_t* ids() { return reinterpret_cast<std::uint32_t*>(this + 1); }
  const std::uint32_t* ids() const { return reinterpret_cast<const std::uint32_t*>(this + 1); }
};
static_assert(alignof(TmpLeaf) >= alignof(std::uint32_t));

struct BuildContext {
  const gpu::TriGeom* tris = nullptr;  // for the spatial splits
  std::atomic<bool> out_of_memory{false};
};

void* create_node(RTCThreadLocalAllocator alloc, unsigned /*child_count*/, void* user) {
  void* mem = rtcThreadLocalAlloc(alloc, sizeof(TmpInner), alignof(TmpInner));
  if (!mem) {
    static_cast<BuildContext*>(user)->out_of_memory = true;
    return nullptr;
  }
  return &(new (mem) TmpInner{})->head;
}

void set_children(void* node, void** children, unsigned count, void* /*user*/) {
  if (!node) return;
  auto* inner = reinterpret_cast<TmpInner*>(node);
  inner->child_count = count;
  for (unsigned i = 0; i < std::min(count, 4u); ++i)
    inner->child[i] = static_cast<const TmpNode*>(children[i]);
}

void set_bounds(void* node, const RTCBounds** bounds, unsigned count, void* /*user*/) {
  if (!node) return;
  auto* inner = reinterpret_cast<TmpInner*>(node);
  for (unsigned i = 0; i < std::min(count, 4u); ++i) {
    const RTCBounds& b = *bounds[i];
    inner->bounds[i] = Aabb({b.lower_x, b.lower_y, b.lower_z}, {b.upper_x, b.upper_y, b.upper_z});
  }
}

void* create_leaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count,
                  void* user) {
  void* mem = rtcThreadLocalAlloc(alloc, sizeof(TmpLeaf) + count * sizeof(std::uint32_t),
                                  alignof(TmpLeaf));
  if (!mem) {
    static_cast<BuildContext*>(user)->out_of_memory = true;
    return nullptr;
  }
  auto* leaf = new (mem) TmpLeaf{};
  // A leaf of 0 primitives would read as an interior node; conversion rejects
  // the huge count instead.
  leaf->head.leaf_count = count > 0 ? std::uint32_t(count) : 0xFFFFFFFFu;
  for (std::size_t i = 0; i < count; ++i) leaf->ids()[i] = prims[i].primID;
  return &leaf->head;
}

// The two halves of a (possibly already clipped) triangle reference cut by
// the plane x[dim] = pos: the triangle's part on each side, within the
// reference's own box.
void split_primitive(const RTCBuildPrimitive* prim, unsigned dim, float pos, RTCBounds* left_out,
                     RTCBounds* right_out, void* user) {
  const gpu::TriGeom& g = static_cast<const BuildContext*>(user)->tris[prim->primID];
  const glm::vec3 v[3] = {g.v0, g.v1, g.v2};
  Aabb left, right;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3& a = v[i];
    const glm::vec3& b = v[(i + 1) % 3];
    if (a[dim] <= pos) left.grow(a);
    if (a[dim] >= pos) right.grow(a);
    if ((a[dim] < pos && b[dim] > pos) || (a[dim] > pos && b[dim] < pos)) {
      glm::vec3 p = a + (pos - a[dim]) / (b[dim] - a[dim]) * (b - a);
      p[dim] = pos;
      left.grow(p);
      right.grow(p);
    }
  }
  const glm::vec3 lo(prim->lower_x, prim->lower_y, prim->lower_z);
  const glm::vec3 hi(prim->upper_x, prim->upper_y, prim->upper_z);
  auto write = [&](Aabb box, RTCBounds* out) {
    box.lo = glm::max(box.lo, lo);
    box.hi = glm::min(box.hi, hi);
    *out = RTCBounds{box.lo.x, box.lo.y, box.lo.z, 0.0f, box.hi.x, box.hi.y, box.hi.z, 0.0f};
  };
  left.hi[dim] = std::min(left.hi[dim], pos);
  right.lo[dim] = std::max(right.lo[dim], pos);
  write(left, left_out);
  write(right, right_out);
}

// Copies Embree's tree into our layout-free wide tree, depth first, checking
// that no node has more than `max_children` children and that leaves respect
// `max_leaf` and name existing primitives. A binary build gives the binary
// tree node for node, so one sah_cost() judges both kinds.
WideTree to_wide_tree(const TmpNode* root, std::span<const Aabb> prim_bounds,
                      std::uint32_t max_leaf, std::uint32_t max_children) {
  WideTree tree;
  const auto bad = [](const std::string& what) {
    return RuntimeError("Embree's rtcBuildBVH tree is not usable: " + what);
  };
  Aabb root_bounds;
  if (root->leaf_count == 0) {
    const auto* inner = reinterpret_cast<const TmpInner*>(root);
    for (std::uint32_t k = 0; k < std::min(inner->child_count, 4u); ++k)
      root_bounds.grow(inner->bounds[k]);
  } else if (root->leaf_count <= max_leaf) {
    const auto* leaf = reinterpret_cast<const TmpLeaf*>(root);
    for (std::uint32_t i = 0; i < root->leaf_count; ++i)
      if (leaf->ids()[i] < prim_bounds.size()) root_bounds.grow(prim_bounds[leaf->ids()[i]]);
  }
  struct Item {
    const TmpNode* node;
    std::uint32_t slot;
  };
  std::vector<Item> stack{{root, 0}};
  tree.nodes.push_back(WideTreeNode{root_bounds});
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    if (!item.node) throw bad("a null child (out of memory?)");
    const std::uint32_t count = item.node->leaf_count;
    if (count > 0) {
      if (count > max_leaf)
        throw bad("a leaf of " + std::to_string(count) + " primitives (limit " +
                  std::to_string(max_leaf) + ")");
      const auto* leaf = reinterpret_cast<const TmpLeaf*>(item.node);
      tree.nodes[item.slot].first = std::uint32_t(tree.prim_order.size());
      tree.nodes[item.slot].count = count;
      for (std::uint32_t i = 0; i < count; ++i) {
        if (leaf->ids()[i] >= prim_bounds.size())
          throw bad("a leaf names primitive " + std::to_string(leaf->ids()[i]) + " of " +
                    std::to_string(prim_bounds.size()));
        tree.prim_order.push_back(leaf->ids()[i]);
      }
      continue;
    }
    const auto* inner = reinterpret_cast<const TmpInner*>(item.node);
    if (inner->child_count < 2 || inner->child_count > max_children)
      throw bad("a node of " + std::to_string(inner->child_count) + " children (want 2 to " +
                std::to_string(max_children) + ")");
    const auto first = std::uint32_t(tree.nodes.size());
    tree.nodes[item.slot].child_count = inner->child_count;
    for (std::uint32_t k = 0; k < inner->child_count; ++k) {
      tree.nodes[item.slot].child[k] = first + k;
      tree.nodes.push_back(WideTreeNode{inner->bounds[k]});
    }
    for (std::uint32_t k = inner->child_count; k-- > 0;)
      stack.push_back({inner->child[k], first + k});
  }
  return tree;
}

// Every primitive in the tree exactly once (at least once where spatial
// splits may copy references): a tree that loses or repeats triangles would
// make its SAH meaningless.
void check_references(const WideTree& tree, std::size_t prims, bool splits, const char* what) {
  std::vector<std::uint32_t> seen(prims, 0);
  for (const std::uint32_t id : tree.prim_order) ++seen[id];
  for (std::size_t i = 0; i < prims; ++i)
    if (seen[i] == 0 || (!splits && seen[i] > 1))
      throw RuntimeError(std::string("Embree's ") + what + " BVH holds primitive " +
                         std::to_string(i) + " " + std::to_string(seen[i]) +
                         (splits ? " times, expected at least once"
                                 : " times, expected exactly once"));
}

struct EmbreeBuild {
  WideTree tree;
  double best_ms = 0.0;
};

// rtcBuildBVH `repeat` times on fresh copies of `prims` (it reorders them);
// the fastest counts. The tree is converted from the last build, whose nodes
// are alive until the next rtcBuildBVH on the same RTCBVH.
EmbreeBuild embree_build(RTCDevice device, const std::vector<RTCBuildPrimitive>& prims,
                         std::span<const Aabb> prim_bounds, const gpu::TriGeom* tris,
                         RTCBuildQuality quality, bool spatial_splits, std::uint32_t branching,
                         const BvhBuildOptions& options, unsigned repeat) {
  const EmbreeBvh bvh_handle(rtcNewBVH(device));
  if (!bvh_handle) throw RuntimeError("Embree: rtcNewBVH failed");
  RTCBVH bvh = bvh_handle.get();
  BuildContext context;
  context.tris = tris;
  // Room for one reference per triangle more: the spatial-split builder
  // spends at most this much on copies.
  std::vector<RTCBuildPrimitive> work;
  const std::size_t capacity = spatial_splits ? 2 * prims.size() : prims.size();
  EmbreeBuild result;
  result.best_ms = 1e300;
  const TmpNode* root = nullptr;
  for (unsigned rep = 0; rep < std::max(repeat, 1u); ++rep) {
    work.assign(prims.begin(), prims.end());
    work.resize(capacity);
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.buildQuality = quality;
    args.maxBranchingFactor = branching;
    args.minLeafSize = 1;
    args.maxLeafSize = options.max_leaf_size;
    args.traversalCost = options.traversal_cost;
    args.intersectionCost = options.intersection_cost;
    args.bvh = bvh;
    args.primitives = work.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = capacity;
    args.createNode = create_node;
    args.setNodeChildren = set_children;
    args.setNodeBounds = set_bounds;
    args.createLeaf = create_leaf;
    args.splitPrimitive = spatial_splits ? split_primitive : nullptr;
    args.userPtr = &context;
    const auto start = Clock::now();
    root = static_cast<const TmpNode*>(rtcBuildBVH(&args));
    result.best_ms = std::min(result.best_ms, ms_since(start));
    const RTCError error = rtcGetDeviceError(device);
    if (!root || error != RTC_ERROR_NONE || context.out_of_memory)
      throw RuntimeError("Embree: rtcBuildBVH failed (error " + std::to_string(int(error)) +
                         ")");
  }
  // The nodes live as long as bvh: converted before it is released.
  result.tree = to_wide_tree(root, prim_bounds, options.max_leaf_size, branching);
  return result;
}

}  // namespace

void add_embree_builder_figures(const PackedScene& scene, unsigned threads, unsigned repeat,
                                EmbreeFigures& figures) {
  // Exactly the boxes pack_geometry hands build_bvh (scene_builder.cpp), in
  // the scene's (already BVH-ordered) triangle order.
  const std::size_t n = scene.tri_geom.size();
  if (n == 0) return;
  std::vector<Aabb> bounds(n);
  std::vector<RTCBuildPrimitive> prims(n);
  for (std::size_t t = 0; t < n; ++t) {
    const gpu::TriGeom& g = scene.tri_geom[t];
    bounds[t].grow(g.v0);
    bounds[t].grow(g.v1);
    bounds[t].grow(g.v2);
    // Our builder reads a non-finite box as a point at the origin; so does this.
    Aabb b = bounds[t];
    if (!(std::isfinite(b.lo.x) && std::isfinite(b.lo.y) && std::isfinite(b.lo.z) &&
          std::isfinite(b.hi.x) && std::isfinite(b.hi.y) && std::isfinite(b.hi.z)))
      b = Aabb(glm::vec3(0.0f), glm::vec3(0.0f));
    prims[t] = RTCBuildPrimitive{b.lo.x, b.lo.y, b.lo.z, 0u, b.hi.x, b.hi.y, b.hi.z,
                                 std::uint32_t(t)};
  }

  const unsigned hw = std::thread::hardware_concurrency();
  const unsigned n_threads = threads > 0 ? threads : (hw > 0 ? hw : 1);
  const BvhBuildOptions defaults;  // Ct, Ci and the leaf limit both builders get
  figures.builder_threads = n_threads;

  // Ours: build_bvh alone (no flattening, no ordered copies), on one thread
  // and on the same threads as Embree; the tree is the same bits either way.
  auto time_ours = [&](const BvhBuildOptions& options, BvhTree* keep) {
    double best = 1e300;
    for (unsigned rep = 0; rep < std::max(repeat, 1u); ++rep) {
      const auto start = Clock::now();
      BvhTree tree = build_bvh(bounds, options);
      best = std::min(best, ms_since(start));
      if (keep) *keep = std::move(tree);
    }
    return best;
  };
  BvhTree ours;
  BvhBuildOptions one_thread = defaults;
  one_thread.threads = 1;
  figures.our_build_ms_1thread = time_ours(one_thread, &ours);
  figures.our_sah = sah_cost(ours, defaults);
  BvhBuildOptions threaded = defaults;
  threaded.threads = n_threads;
  figures.our_build_ms = n_threads == 1 ? figures.our_build_ms_1thread : time_ours(threaded, nullptr);

  const std::string config = "threads=" + std::to_string(n_threads);
  const EmbreeDevice device_handle(rtcNewDevice(config.c_str()));
  if (!device_handle) throw RuntimeError("Embree: rtcNewDevice failed");
  RTCDevice device = device_handle.get();
  const EmbreeBuild medium = embree_build(device, prims, bounds, scene.tri_geom.data(),
                                          RTC_BUILD_QUALITY_MEDIUM, false, 2, defaults, repeat);
  check_references(medium.tree, n, false, "MEDIUM");
  figures.embree_builder_sah = sah_cost(medium.tree, defaults);
  figures.embree_builder_ms = medium.best_ms;
  figures.embree_builder_nodes = medium.tree.nodes.size();

  // Embree's 4-wide build against our collapsed tree, one cost model.
  const EmbreeBuild wide = embree_build(device, prims, bounds, scene.tri_geom.data(),
                                        RTC_BUILD_QUALITY_MEDIUM, false, 4, defaults, repeat);
  check_references(wide.tree, n, false, "MEDIUM 4-wide");
  figures.embree_bvh4_sah = sah_cost(wide.tree, defaults);
  figures.our_wide_sah = sah_cost(collapse_bvh(ours, 4), defaults);

  const EmbreeBuild high = embree_build(device, prims, bounds, scene.tri_geom.data(),
                                        RTC_BUILD_QUALITY_HIGH, true, 2, defaults, repeat);
  check_references(high.tree, n, true, "HIGH");
  figures.embree_builder_high_sah = sah_cost(high.tree, defaults);
  figures.embree_builder_high_ms = high.best_ms;
  figures.embree_builder_high_refs_per_prim = double(high.tree.prim_order.size()) / double(n);
}

}  // namespace smoothrt::benchmarks
