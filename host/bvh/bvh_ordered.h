// The ordered depth-first array (Hachisuka's multiple-threaded BVH): six
// skip-linked copies of the tree, one per dominant ray direction (+x, -x,
// +y, -y, +z, -z), each visiting at every node first the child a ray going
// that way meets first. The traversal loop stays stackless and the same; it
// only picks its copy by the ray's direction, so near hits come early and
// shrink t for the rest of the walk.
#pragma once

#include "bvh/bvh_builder.h"
#include "bvh/bvh_flatten.h"

namespace smoothrt {

inline constexpr std::uint32_t kBvhOrders = 6;

// nodes holds kBvhOrders arrays of equal length back to back; within each,
// `skip` indexes that copy. Every copy's leaves index the same prim_order,
// the one flatten_depth_first gives. Copy k visits first the child whose box
// centre is lower on axis k/2 (k even) or higher (k odd); ties keep left first.
FlatBvh flatten_ordered(const BvhTree& tree);

// Index of the copy a direction uses: 2 * dominant axis + (component < 0).
// The kernel's bvh_order() computes the same.
std::uint32_t bvh_order_of(const glm::vec3& direction);

}  // namespace smoothrt
