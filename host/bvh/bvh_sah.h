// Expected cost of a ray that hits the root box (MacDonald & Booth 1990):
// Ct * sum(interior area) / root area + Ci * sum(leaf area * count) / root area,
// for the binary tree and the wide one alike (a wide node's box tests are
// one traversal step). 0 for an empty tree; a root of zero area counts every
// node at the root's weight, as if every ray that reached the root reached
// every node.
#pragma once

#include "bvh/bvh_builder.h"
#include "bvh/bvh_collapse.h"

namespace smoothrt {

double sah_cost(const BvhTree& tree, const BvhBuildOptions& options = {});
double sah_cost(const WideTree& tree, const BvhBuildOptions& options = {});

}  // namespace smoothrt
