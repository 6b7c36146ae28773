// Reordering an array in place by a permutation, for the large arrays the
// BVH puts into walk order: a copy would fault in as many fresh pages again.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace smoothrt {

// v becomes {v[order[0]], v[order[1]], ...}; `order` must hold every index
// of v exactly once. Follows each cycle of the permutation once (a bit a
// element to mark what is placed), so the only new memory is n bits.
template <class T>
void gather_in_place(std::vector<T>& v, std::span<const std::uint32_t> order) {
  std::vector<bool> placed(v.size(), false);
  for (std::size_t start = 0; start < v.size(); ++start) {
    if (placed[start]) continue;
    T first = std::move(v[start]);
    std::size_t at = start;
    for (;;) {
      placed[at] = true;
      const std::size_t from = order[at];
      if (from == start) break;
      v[at] = std::move(v[from]);
      at = from;
    }
    v[at] = std::move(first);
  }
}

}  // namespace smoothrt
