// The CPU traversal kernel on a fixed ray set: the 256x256 primary rays of
// the bunny's default camera, closest hit, one thread. Rays per second.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "cpu_ref/kernel_prelude.h"
#include "scene/scene_builder.h"

namespace {

using namespace smoothrt;

struct RaySet {
  PackedScene scene;
  std::vector<kernel::Ray> rays;
};

// Arguments: level, BVH width (4: wide, 2: binary).
const RaySet& ray_set(std::uint32_t level, std::uint32_t width) {
  static std::map<std::pair<std::uint32_t, std::uint32_t>, RaySet> cache;
  auto [it, fresh] = cache.try_emplace({level, width});
  if (fresh) {
    SceneDesc desc =
        default_scene_for_mesh(std::string(SMOOTHRT_SOURCE_DIR) + "/scenes/meshes/bunny_1k_quad.obj");
    desc.image = {256, 256, 1};
    SceneOverrides overrides;
    overrides.level = level;
    overrides.bvh_width = width;
    SceneStats stats;
    it->second.scene = build_scene(desc, overrides, stats);
    const gpu::FrameParams& f = it->second.scene.frame;
    for (std::uint32_t y = 0; y < f.height; ++y)
      for (std::uint32_t x = 0; x < f.width; ++x)
        it->second.rays.push_back(kernel::camera_ray(f, float(x) + 0.5f, float(y) + 0.5f));
  }
  return it->second;
}

void BM_TraceClosestPrimaryRays(benchmark::State& state) {
  const RaySet& set = ray_set(std::uint32_t(state.range(0)), std::uint32_t(state.range(1)));
  const PackedScene& s = set.scene;
  const kernel::KernelContext ctx = kernel::kernel_context(s);
  std::uint64_t hits = 0;
  for (auto _ : state) {
    for (const kernel::Ray& r : set.rays) hits += kernel::trace_closest(ctx, r, kernel::kFar).prim != gpu::kNoPrim;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(set.rays.size()));
  state.counters["triangles"] = double(s.tri_geom.size());
  // Work per ray, outside the timing: the walk's budget units (one per node
  // visit and one per triangle test) on the same rays.
  std::uint64_t steps = 0;
  for (const kernel::Ray& r : set.rays) {
    gpu::WalkState w = kernel::begin_walk(r.origin, r.dir, kernel::kFar);
    const int budget = 1 << 30;
    int left = budget;
    kernel::walk_bvh(ctx, w, false, left);
    steps += std::uint64_t(budget - left);
  }
  state.counters["steps_per_ray"] = double(steps) / double(set.rays.size());
}
BENCHMARK(BM_TraceClosestPrimaryRays)
    ->Args({8, 2})
    ->Args({8, 4})
    ->Args({22, 2})
    ->Args({22, 4})
    ->Unit(benchmark::kMillisecond);

}  // namespace
