// build_bvh on a million small random triangles, the scale of a finely
// tessellated scene. Reports primitives per second and the tree's SAH cost.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "bvh/bvh_builder.h"
#include "bvh/bvh_collapse.h"
#include "bvh/bvh_flatten.h"
#include "bvh/bvh_sah.h"

namespace {

using smoothrt::Aabb;

// Boxes of triangles with corners within 0.01 of a random point in the unit cube.
const std::vector<Aabb>& random_triangle_boxes() {
  static const std::vector<Aabb> boxes = [] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> pos(0.0f, 1.0f);
    std::uniform_real_distribution<float> off(-0.01f, 0.01f);
    std::vector<Aabb> out(1u << 20);
    for (Aabb& box : out) {
      const glm::vec3 p(pos(rng), pos(rng), pos(rng));
      for (int corner = 0; corner < 3; ++corner) {
        box.grow(p + glm::vec3(off(rng), off(rng), off(rng)));
      }
    }
    return out;
  }();
  return boxes;
}

// Argument: thread count (0 = one per hardware thread).
void BM_BuildBvh1MRandomTriangles(benchmark::State& state) {
  const std::vector<Aabb>& boxes = random_triangle_boxes();
  smoothrt::BvhBuildOptions options;
  options.threads = static_cast<std::uint32_t>(state.range(0));
  smoothrt::BvhTree tree;
  for (auto _ : state) {
    tree = smoothrt::build_bvh(boxes, options);
    benchmark::DoNotOptimize(tree.nodes.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(boxes.size()));
  state.counters["nodes"] = static_cast<double>(tree.nodes.size());
  state.counters["sah"] = smoothrt::sah_cost(tree, options);
}
// Real time: with threads, the main thread's CPU time would undercount the work.
BENCHMARK(BM_BuildBvh1MRandomTriangles)
    ->Arg(1)
    ->Arg(0)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Collapse to 4-wide and flatten: the rest of the BVH stage after build_bvh.
void BM_CollapseAndFlattenBvh1MRandomTriangles(benchmark::State& state) {
  const smoothrt::BvhTree tree = smoothrt::build_bvh(random_triangle_boxes());
  for (auto _ : state) {
    smoothrt::FlatBvh flat = smoothrt::flatten_wide(smoothrt::collapse_bvh(tree, 4));
    benchmark::DoNotOptimize(flat.nodes.data());
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(tree.nodes.size()));
}
BENCHMARK(BM_CollapseAndFlattenBvh1MRandomTriangles)->Unit(benchmark::kMillisecond);

}  // namespace
