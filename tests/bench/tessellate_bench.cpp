// Smoothing + tessellation throughput on the meshes of the paper's figure:
// output triangles per second on one core (issue target: 10 M/s/core).
#include <benchmark/benchmark.h>

#include <string>

#include "mesh/obj_loader.h"
#include "tessellate/surface_pipeline.h"

namespace {

const smoothrt::PolyMesh& mesh_named(const std::string& name) {
  static const smoothrt::PolyMesh quads =
      smoothrt::load_obj(std::string(SMOOTHRT_SOURCE_DIR) + "/scenes/meshes/bunny_1k_quad.obj").mesh;
  static const smoothrt::PolyMesh mixed =
      smoothrt::load_obj(std::string(SMOOTHRT_SOURCE_DIR) + "/scenes/meshes/bunny_hybrid.obj").mesh;
  return name == "quad" ? quads : mixed;
}

// Argument: the level. Timed: blended normals, smart edges, control nets
// and the uniform tessellation, everything between loading and the BVH.
void run(benchmark::State& state, const std::string& name) {
  const smoothrt::PolyMesh& mesh = mesh_named(name);
  smoothrt::SurfaceOptions options;
  options.level = static_cast<std::uint32_t>(state.range(0));
  std::size_t triangles = 0;
  for (auto _ : state) {
    smoothrt::MeshDiagnostics diagnostics;
    smoothrt::TriMesh out = smoothrt::build_surface(mesh, options, diagnostics);
    triangles = out.triangles.size();
    benchmark::DoNotOptimize(out.positions.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(triangles));
  state.counters["triangles"] = double(triangles);
}

void BM_SmoothAndTessellateQuadBunny(benchmark::State& state) { run(state, "quad"); }
void BM_SmoothAndTessellateHybridBunny(benchmark::State& state) { run(state, "mixed"); }
BENCHMARK(BM_SmoothAndTessellateQuadBunny)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothAndTessellateHybridBunny)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace
