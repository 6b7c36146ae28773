// gather_in_place against the copy it replaces (scene_builder's walk order).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "util/permute.h"

namespace smoothrt {
namespace {

std::vector<std::uint64_t> gathered_by_copy(const std::vector<std::uint64_t>& v,
                                            const std::vector<std::uint32_t>& order) {
  std::vector<std::uint64_t> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[order[k]];
  return out;
}

TEST(GatherInPlace, MatchesTheCopyForEveryKindOfPermutation) {
  std::mt19937 rng(7);
  for (std::size_t n : {0u, 1u, 2u, 3u, 17u, 1000u, 65537u}) {
    std::vector<std::uint64_t> values(n);
    for (std::uint64_t& x : values) x = rng();
    std::vector<std::uint32_t> identity(n), shuffled(n), reversed(n), one_cycle(n);
    std::iota(identity.begin(), identity.end(), 0u);
    shuffled = identity;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    std::reverse_copy(identity.begin(), identity.end(), reversed.begin());  // cycles of 2
    for (std::size_t k = 0; k < n; ++k) one_cycle[k] = std::uint32_t((k + 1) % n);
    for (const auto* order : {&identity, &shuffled, &reversed, &one_cycle}) {
      std::vector<std::uint64_t> v = values;
      gather_in_place(v, *order);
      EXPECT_EQ(v, gathered_by_copy(values, *order)) << "n = " << n;
    }
  }
}

}  // namespace
}  // namespace smoothrt
