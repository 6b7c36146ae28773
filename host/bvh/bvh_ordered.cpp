#include "bvh/bvh_ordered.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "util/huge_pages.h"

namespace smoothrt {
namespace {

bool is_leaf(const gpu::BvhNode& node) {
  return (node.prim_first_and_count & gpu::kLeafCountMask) != 0;
}

// Whether a ray along `order` meets child b before child a: b's box centre
// lies lower on the axis for a positive direction, higher for a negative one.
// Ties keep the plain (left-first) order.
bool second_is_nearer(const gpu::BvhNode& a, const gpu::BvhNode& b, std::uint32_t order) {
  const int axis = int(order / 2);
  const float ca = a.bmin[axis] + a.bmax[axis], cb = b.bmin[axis] + b.bmax[axis];
  return (order % 2 == 0) ? cb < ca : cb > ca;
}

// Writes the copy for `order` from the plain array. Read in the plain
// array's pre-order, every parent comes before its children, so each node's
// new position is known when it is reached: the nearer child goes right after
// its parent, the other after the nearer one's subtree. Reads are sequential;
// only the writes scatter.
void reorder_copy(const BvhNodeArray& plain, std::uint32_t order,
                  gpu::BvhNode* out) {
  const auto n = static_cast<std::uint32_t>(plain.size());
  std::vector<std::uint32_t> position(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t p = position[i];
    const std::uint32_t size = plain[i].skip - i;
    gpu::BvhNode node = plain[i];
    node.skip = p + size;
    out[p] = node;
    if (is_leaf(plain[i])) continue;
    std::uint32_t first = i + 1, second = plain[i + 1].skip;
    if (second_is_nearer(plain[first], plain[second], order)) std::swap(first, second);
    position[first] = p + 1;
    position[second] = p + 1 + (plain[first].skip - first);
  }
}

}  // namespace

FlatBvh flatten_ordered(const BvhTree& tree) {
  FlatBvh plain = flatten_depth_first(tree);
  FlatBvh flat;
  const std::size_t n = plain.nodes.size();
  if (n == 0) return flat;
  flat.prim_order = std::move(plain.prim_order);  // every copy keeps the plain leaf ranges
  flat.nodes.reserve(n * kBvhOrders);
  advise_huge_pages(flat.nodes.data(), flat.nodes.capacity() * sizeof(gpu::BvhNode));
  flat.nodes.resize(n * kBvhOrders);
  // Each copy is written by one thread into its own slice: the same bytes
  // for any thread count.
  std::atomic<std::uint32_t> next{0};
  auto worker = [&] {
    for (std::uint32_t order = next++; order < kBvhOrders; order = next++)
      reorder_copy(plain.nodes, order, flat.nodes.data() + order * n);
  };
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, kBvhOrders);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return flat;
}

std::uint32_t bvh_order_of(const glm::vec3& d) {
  const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  const std::uint32_t axis = (ax >= ay && ax >= az) ? 0u : (ay >= az ? 1u : 2u);
  return 2u * axis + (d[int(axis)] < 0.0f ? 1u : 0u);
}

}  // namespace smoothrt
