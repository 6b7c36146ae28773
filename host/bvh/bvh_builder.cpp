// The driver of the binned SAH build: an explicit work stack, so depth is
// bounded by memory rather than by the call stack, and subtrees handed to
// threads. The per-node decision lives in bvh_split.cpp.
//
// The top of the tree, down to nodes of at most kTaskGrain primitives, is
// built by build_top, its halves on threads of their own; each such subtree
// is then built on its own, on any thread, into its own region of scratch
// memory, and the regions are stitched together in the order the top level
// met them. Which nodes become tasks depends only on the input, never on the
// thread count, so the output is the same bits for any number of threads.
#include "bvh/bvh_builder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "bvh/bvh_split.h"
#include "util/huge_pages.h"
#include "gpu_layout/gpu_layout.h"

namespace smoothrt {
namespace {

using bvh_detail::NodeRange;
using bvh_detail::PrimRef;
using bvh_detail::SplitSettings;

// Subtrees of at most this many primitives are independent tasks. Large
// enough that a task outweighs its scheduling, small enough that 1M
// primitives make dozens of tasks to balance over the threads.
constexpr std::uint32_t kTaskGrain = 1u << 14;

// A node whose subtree is still to be built; nodes[node].bounds is set.
struct WorkItem {
  std::uint32_t node;
  NodeRange range;
};

// Where build_subtree puts nodes: the tree's own array...
struct VectorNodes {
  std::vector<BvhTreeNode>& nodes;

  BvhTreeNode& operator[](std::uint32_t i) { return nodes[i]; }
  std::uint32_t add_pair() {
    const auto i = static_cast<std::uint32_t>(nodes.size());
    nodes.resize(nodes.size() + 2);
    return i;
  }
};

// ...or a task's region of shared scratch memory, sized for the most nodes
// its subtree can have (2n - 1). Local node 0 is the task's root.
struct RegionNodes {
  BvhTreeNode* base;
  std::uint32_t count = 1;

  BvhTreeNode& operator[](std::uint32_t i) { return base[i]; }
  std::uint32_t add_pair() {
    new (base + count) BvhTreeNode();
    new (base + count + 1) BvhTreeNode();
    count += 2;
    return count - 2;
  }
};

// Builds the subtree of `root` into `nodes`. With `deferred`, every node of
// at most kTaskGrain primitives is left unbuilt and appended there instead.
template <typename Nodes>
void build_subtree(PrimRef* refs, const SplitSettings& s, const WorkItem& root,
                   Nodes& nodes, std::vector<WorkItem>* deferred) {
  std::vector<WorkItem> stack{root};
  while (!stack.empty()) {
    const WorkItem item = stack.back();
    stack.pop_back();
    const std::uint32_t n = item.range.end - item.range.begin;
    if (deferred != nullptr && n <= kTaskGrain) {
      deferred->push_back(item);
      continue;
    }
    NodeRange left, right;
    if (!bvh_detail::split_node(refs, item.range, s, left, right)) {
      nodes[item.node].first = item.range.begin;
      nodes[item.node].count = n;
      continue;
    }
    // Children are allocated as a pair, and the left one is built first.
    const std::uint32_t l = nodes.add_pair();
    nodes[item.node].left = l;
    nodes[item.node].right = l + 1;
    nodes[l].bounds = left.bounds.aabb();
    nodes[l + 1].bounds = right.bounds.aabb();
    stack.push_back(WorkItem{l + 1, right});
    stack.push_back(WorkItem{l, left});
  }
}

// Runs `task(k)` for every k in `order` on up to `threads` threads, the
// caller's included, and rethrows the first failure in task order.
template <typename Task>
void run_tasks(const std::vector<std::size_t>& order, std::uint32_t threads,
               Task&& task) {
  const std::size_t count = order.size();
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) {
      try {
        task(order[k]);
      } catch (...) {
        errors[order[k]] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t extra = std::min<std::size_t>(threads, count) - 1;
  for (std::size_t t = 0; t < extra; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // Fewer threads is only slower: this thread finishes the work.
    }
  }
  worker();
  for (std::thread& t : pool) {
    t.join();
  }
  for (const std::exception_ptr& e : errors) {
    if (e) {
      std::rethrow_exception(e);
    }
  }
}

// A node as it goes from a local array to the tree, where local node j
// (j >= 1) lands at base + j - 1. Only a node that was split links to
// children: a leaf's links, and those of a node still waiting to be built
// (left == 0), stay as they are.
BvhTreeNode relocated(BvhTreeNode node, std::uint32_t base) {
  if (node.count == 0 && node.left != 0) {
    node.left = base + node.left - 1;
    node.right = base + node.right - 1;
  }
  return node;
}

// Builds each task's subtree into its own region of scratch memory, where the
// task's root is local node 0, then stitches them into `nodes` in task order:
// a root replaces its placeholder, and local node j (j >= 1) is appended as
// base + j - 1.
void build_tasks_in_parallel(PrimRef* refs, const SplitSettings& s,
                             const std::vector<WorkItem>& tasks, std::uint32_t threads,
                             std::vector<BvhTreeNode>& nodes) {
  auto size = [&](std::size_t k) { return tasks[k].range.end - tasks[k].range.begin; };
  std::vector<std::size_t> offset(tasks.size() + 1, 0);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    offset[k + 1] = offset[k] + 2 * std::size_t{size(k)} - 1;
  }
  // Raw bytes: nodes are constructed as they are made, so the regions' unused
  // tails are never written and cost no memory.
  const std::size_t bytes = offset.back() * sizeof(BvhTreeNode);
  std::unique_ptr<std::byte[]> scratch(new std::byte[bytes]);
  advise_huge_pages(scratch.get(), bytes);
  auto* region = reinterpret_cast<BvhTreeNode*>(scratch.get());
  std::vector<std::uint32_t> count(tasks.size(), 0);

  // Largest first, so no big task starts last and runs alone.
  std::vector<std::size_t> order(tasks.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return size(a) > size(b); });
  run_tasks(order, threads, [&](std::size_t k) {
    RegionNodes local{region + offset[k]};
    new (local.base) BvhTreeNode(nodes[tasks[k].node]);
    build_subtree(refs, s, WorkItem{0, tasks[k].range}, local, nullptr);
    count[k] = local.count;
  });

  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const BvhTreeNode* local = region + offset[k];
    const auto base = static_cast<std::uint32_t>(nodes.size());
    nodes[tasks[k].node] = relocated(local[0], base);
    for (std::uint32_t j = 1; j < count[k]; ++j) {
      nodes.push_back(relocated(local[j], base));
    }
  }
}

// The top of the tree, above the tasks, into `nodes` (whose node 0 is the
// root, bounds set) and `tasks`, as build_subtree with `deferred` makes it on
// one thread: the root is split here, and its two halves are built at once,
// each into an array of its own and with half the threads (so the halves of
// halves go on in parallel too). A half's nodes and tasks are appended in the
// order one thread makes them (the root's pair, then everything below the
// left child, then below the right), so the tree is the same bits. Built on
// one thread, the top was the build's serial part: five levels over all
// of half a million primitives, more than half the time on two threads.
void build_top(PrimRef* refs, const SplitSettings& s, const NodeRange& all,
               std::uint32_t threads, std::vector<BvhTreeNode>& nodes,
               std::vector<WorkItem>& tasks) {
  VectorNodes tree_nodes{nodes};
  NodeRange halves[2];
  if (threads < 2 || all.end - all.begin <= 2 * kTaskGrain ||
      !bvh_detail::split_node(refs, all, s, halves[0], halves[1])) {
    build_subtree(refs, s, WorkItem{0, all}, tree_nodes, &tasks);
    return;
  }
  nodes.resize(3);
  nodes[0].left = 1;
  nodes[0].right = 2;
  struct Half {
    std::vector<BvhTreeNode> nodes;  // local node 0 is the half's root
    std::vector<WorkItem> tasks;
    std::exception_ptr error;
  };
  Half part[2];
  auto build_half = [&](int h) {
    try {
      part[h].nodes.resize(1);
      part[h].nodes[0].bounds = halves[h].bounds.aabb();
      const std::uint32_t share = h == 0 ? threads / 2 : threads - threads / 2;
      build_top(refs, s, halves[h], share, part[h].nodes, part[h].tasks);
    } catch (...) {
      part[h].error = std::current_exception();
    }
  };
  {
    std::thread right;
    try {
      right = std::thread(build_half, 1);
    } catch (const std::system_error&) {
      build_half(1);  // no thread to be had: this one builds both
    }
    build_half(0);
    if (right.joinable()) right.join();
  }
  for (int h = 0; h < 2; ++h) {
    if (part[h].error) std::rethrow_exception(part[h].error);
    const auto base = static_cast<std::uint32_t>(nodes.size());
    const auto root = static_cast<std::uint32_t>(1 + h);
    auto global = [&](std::uint32_t j) { return j == 0 ? root : base + j - 1; };
    nodes[root] = relocated(part[h].nodes[0], base);
    for (std::size_t j = 1; j < part[h].nodes.size(); ++j)
      nodes.push_back(relocated(part[h].nodes[j], base));
    for (const WorkItem& task : part[h].tasks)
      tasks.push_back(WorkItem{global(task.node), task.range});
  }
}

bool finite_box(const Aabb& b) {
  return std::isfinite(b.lo.x) && std::isfinite(b.lo.y) && std::isfinite(b.lo.z) &&
         std::isfinite(b.hi.x) && std::isfinite(b.hi.y) && std::isfinite(b.hi.z) &&
         !b.empty();
}

}  // namespace

BvhTree build_bvh(std::span<const Aabb> prim_bounds, const BvhBuildOptions& options) {
  BvhTree tree;
  const std::size_t n = prim_bounds.size();
  if (n == 0) {
    return tree;
  }
  if (n > std::numeric_limits<std::uint32_t>::max() / 2) {
    throw std::length_error("build_bvh: too many primitives for 32-bit node indices");
  }
  const SplitSettings s{
      std::clamp(options.bins, bvh_detail::kMinBins, bvh_detail::kMaxBins),
      std::clamp(options.max_leaf_size, 1u, gpu::kMaxLeafSize), options.traversal_cost,
      options.intersection_cost};

  // Copy the boxes into PrimRefs, bounding them and their centroids on the way.
  std::vector<PrimRef> refs;
  refs.reserve(n);
  advise_huge_pages(refs.data(), n * sizeof(PrimRef));
  NodeRange all{0, static_cast<std::uint32_t>(n), {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    Aabb b = prim_bounds[i];
    if (!finite_box(b)) {
      b = Aabb(glm::vec3(0.0f), glm::vec3(0.0f));
    }
    const PrimRef& r = refs.emplace_back(PrimRef::make(b, static_cast<std::uint32_t>(i)));
    all.bounds.grow(r.lo, r.hi);
    all.centroids.grow(r.centroid());
  }

  // Build the top levels (build_top), setting aside the subtrees. A tree
  // has at most 2n - 1 nodes; reserving that much costs only address space,
  // since pages never written are never touched.
  tree.nodes.reserve(2 * n - 1);
  advise_huge_pages(tree.nodes.data(), tree.nodes.capacity() * sizeof(BvhTreeNode));
  tree.nodes.resize(1);
  tree.nodes[0].bounds = all.bounds.aabb();
  std::uint32_t threads = options.threads;
  if (threads == 0) {
    threads = std::max(1u, std::thread::hardware_concurrency());
  }
  std::vector<WorkItem> tasks;
  build_top(refs.data(), s, all, threads, tree.nodes, tasks);

  VectorNodes tree_nodes{tree.nodes};
  if (threads == 1 || tasks.size() == 1) {
    // One task after another, straight into the tree: local node j of a task
    // lands at base + j - 1, exactly where the stitching would put it.
    for (const WorkItem& task : tasks) {
      build_subtree(refs.data(), s, task, tree_nodes, nullptr);
    }
  } else {
    build_tasks_in_parallel(refs.data(), s, tasks, threads, tree.nodes);
  }

  tree.prim_order.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    tree.prim_order[i] = refs[i].index();
  }
  return tree;
}

}  // namespace smoothrt
