#include "bvh/bvh_sah.h"

#include <vector>

namespace smoothrt {
namespace {

// Nodes with `bounds` and `count` (0: interior).
template <class Node>
double sah_of(const std::vector<Node>& nodes, const BvhBuildOptions& options) {
  if (nodes.empty()) {
    return 0.0;
  }
  const auto root_area = static_cast<double>(nodes[0].bounds.surface_area());
  double interior = 0.0;
  double leaves = 0.0;
  for (const Node& node : nodes) {
    const double area = root_area > 0.0 ? static_cast<double>(node.bounds.surface_area()) : 1.0;
    if (node.count == 0) {
      interior += area;
    } else {
      leaves += area * node.count;
    }
  }
  const double norm = root_area > 0.0 ? root_area : 1.0;
  return (static_cast<double>(options.traversal_cost) * interior +
          static_cast<double>(options.intersection_cost) * leaves) /
         norm;
}

}  // namespace

double sah_cost(const BvhTree& tree, const BvhBuildOptions& options) {
  return sah_of(tree.nodes, options);
}

double sah_cost(const WideTree& tree, const BvhBuildOptions& options) {
  return sah_of(tree.nodes, options);
}

}  // namespace smoothrt
