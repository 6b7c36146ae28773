// Conversion of the wide tree into the GPU's node array.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh/bvh_collapse.h"
#include "gpu_layout/gpu_layout.h"
#include "util/default_init_allocator.h"

namespace smoothrt {

// The node array: resize() leaves new nodes unwritten.
using WideNodeArray = std::vector<gpu::WideNode, DefaultInitAllocator<gpu::WideNode>>;

struct FlatBvh {
  // Interior nodes depth first, a node before its children, children in
  // slot order; nodes[0] is the root. This is what walk_bvh in
  // shaders/kernel/traverse.glsl walks.
  WideNodeArray nodes;
  // Triangle order for the GPU arrays: reordered[k] = input[prim_order[k]].
  // A leaf's triangles are contiguous (one read), and leaves take them in
  // the order the depth-first walk meets them.
  std::vector<std::uint32_t> prim_order;
};

// Throws InputError when a leaf holds more than gpu::kMaxLeafSize primitives
// or the scene needs more nodes or triangles than the node's fields address
// (2^28 nodes, 2^29 triangles), and std::invalid_argument for a tree whose
// links are broken.
FlatBvh flatten_wide(const WideTree& tree);

// The slot order for each of the eight ray octants (gpu::WideNode::order_lo
// and order_hi, octant o's byte at bit 8 * o of the pair): slots sorted by
// how far along the octant's diagonal their box centres lie, nearest first,
// ties by slot in octants 0-3 and the other way in their opposites 4-7
// (each the reverse of the other); unused slots last. Exposed for tests.
std::uint64_t octant_orders(const gpu::WideNode& node);

// Slot `slot`'s box, in the node's structure-of-arrays planes.
void set_child_box(gpu::WideNode& n, std::uint32_t slot, const Aabb& box);
// An unused slot: child 0 and a box from +inf to -inf, which no ray meets (its
// entry distance is +inf, its exit -inf: 1/dir is finite and never zero), so
// the walk needs no mask of the used slots.
void clear_child(gpu::WideNode& n, std::uint32_t slot);

}  // namespace smoothrt
