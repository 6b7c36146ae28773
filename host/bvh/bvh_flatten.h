// Conversion of the canonical tree into the GPU's depth-first skip array,
// and the SAH cost used to judge a tree.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh/bvh_builder.h"
#include "gpu_layout/gpu_layout.h"
#include "util/default_init_allocator.h"

namespace smoothrt {

// The node array: resize() leaves new nodes unwritten (the six ordered
// copies are 200 MB at a million triangles, written by several threads).
using BvhNodeArray = std::vector<gpu::BvhNode, DefaultInitAllocator<gpu::BvhNode>>;

struct FlatBvh {
  // Depth first, left child before right: an interior node i's children are
  // i + 1 and nodes[i + 1].skip; every node's `skip` is the index just past
  // its subtree (nodes.size() for the last one). This is what trace_closest
  // in shaders/kernel/traverse.glsl walks.
  BvhNodeArray nodes;
  // Triangle order for the GPU arrays: reordered[k] = input[prim_order[k]].
  // Leaves index the reordered array, in the order the traversal meets them.
  std::vector<std::uint32_t> prim_order;
};

// Throws InputError when a leaf holds more than gpu::kMaxLeafSize primitives or
// a leaf's first primitive does not fit the node's 28 bits (more than 2^28
// triangles), and std::invalid_argument for a tree whose links are broken.
FlatBvh flatten_depth_first(const BvhTree& tree);

// Expected cost of a ray that hits the root (MacDonald & Booth 1990):
// Ct * sum(interior area) / root area + Ci * sum(leaf area * count) / root area.
// 0 for an empty tree; a root of zero area counts every node at the root's
// weight, as if every ray that reached the root reached every node.
double sah_cost(const BvhTree& tree, const BvhBuildOptions& options = {});

}  // namespace smoothrt
