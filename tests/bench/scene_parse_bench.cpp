// Scene parsing against the number of lights: the time per light should stay
// flat (issue 18 item 16: 3*10^4 lights took 0.43 s, 3*10^5 took 29 s).
#include <benchmark/benchmark.h>

#include <string>

#include "../generated_scenes.h"
#include "scene/scene_parser.h"

namespace {

// Argument: the number of point lights. Timed: JSON parse and schema.
void BM_ParseSceneWithPointLights(benchmark::State& state) {
  const auto lights = static_cast<std::size_t>(state.range(0));
  const std::string text = smoothrt::test::scene_with_point_lights(lights);
  for (auto _ : state) {
    smoothrt::SceneDesc scene = smoothrt::parse_scene(text, "bench.json");
    benchmark::DoNotOptimize(scene.lights.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseSceneWithPointLights)
    ->Arg(30000)
    ->Arg(100000)
    ->Arg(300000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
