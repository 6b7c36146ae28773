// The public API's `smoothrt bench`: every input built and traced on every
// backend asked for, the fastest of `repeat` traces counting.
#include <algorithm>
#include <chrono>
#include <filesystem>

#include "api/api_options.h"
#include "api/backend_factory.h"
#include "bench/bench_clock.h"
#include "bench/bench_geometry.h"
#include "bench/bench_text.h"
#include "cpu_ref/cpu_backend.h"
#include "render/render_stats.h"
#include "scene/scene_input.h"
#include "smoothrt/smoothrt.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_overlap.h"
#include "util/memory_policy.h"
#ifdef SMOOTHRT_HAVE_EMBREE
#include "bench/embree_compare.h"
#endif

namespace smoothrt {
namespace {

using benchmarks::Clock;
using benchmarks::ms_since;
using benchmarks::print_line;

// The fastest of `repeat` traces: the figure least disturbed by the machine.
TraceResult best_of(TraceBackend& backend, const PackedScene& scene, const TraceOptions& options,
                    unsigned repeat) {
  TraceResult best = backend.trace(scene, options);
  for (unsigned i = 1; i < repeat; ++i) {
    TraceResult r = backend.trace(scene, options);
    if (r.trace_ms < best.trace_ms) best = std::move(r);
  }
  return best;
}

}  // namespace

std::string bench(const std::vector<std::string>& inputs, const BenchSettings& settings) {
  RenderSettings r = settings.render;
  r.aov = "all";  // the full render; the primary figure is its own depth render
  RenderSettings engine = r;
  if (engine.backend == "all") engine.backend = "cpu";  // cpu and, where built, vulkan
  api::check_backend(engine);
  const SceneOverrides overrides = api::scene_overrides(r);  // bad values before any device
  if (settings.repeat < 1 || settings.repeat > 100)
    throw InputError("repeat: " + std::to_string(settings.repeat) + " is outside 1 to 100");
  const bool exact_math = r.gpu_math == "exact";
  const benchmarks::LineSink& print = settings.print;
  if (!settings.json_output.empty()) check_output_path(settings.json_output);
  std::vector<NamedPath> input_files;
  for (const std::string& input : inputs) input_files.push_back({"the input", input});
  check_outputs_distinct(input_files, {{"--json", settings.json_output}});
  std::vector<std::string> names;
  if (r.backend == "all")
    names = vulkan_compiled_in() ? std::vector<std::string>{"cpu", "vulkan"}
                                 : std::vector<std::string>{"cpu"};
  else
    names = {r.backend};
  // Every backend before the table: a bad --device fails before the header.
  std::vector<std::unique_ptr<TraceBackend>> backends;
  for (const std::string& name : names)
    backends.push_back(create_backend(name, r.device, true, exact_math));
  // What `auto` picked, for the JSON and for the later inputs' fresh backends.
  for (std::size_t b = 0; b < backends.size(); ++b) names[b] = backends[b]->name();
  // --threads 0 means all cores, as in render; the JSON records the count used.
  const unsigned threads = cpu_threads(r.threads);
  int device_width = 6;
  for (const auto& backend : backends)
    device_width = std::max(device_width, int(backend->device_name().size()));

  nlohmann::json runs = nlohmann::json::array();
  print_line(print, "%-22s %-7s %-*s %10s %8s %7s %6s %8s %8s %8s %8s %8s %9s %9s %8s %8s",
              "input", "backend", device_width, "device", "triangles", "nodes", "SAH", "B/tri",
              "load_ms", "smooth", "tess_ms", "bvh_ms", "upload", "trace_ms", "prim_Mr/s",
              "Mrays/s", "peak_MB");
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const std::string& input = inputs[k];
    // Each input's peak from where this one starts, not the previous one's:
    // fresh backends (a Vulkan backend keeps the last scene's buffers), the
    // freed heap handed back, then the peak reset to the resident size.
    if (k > 0)
      for (std::size_t b = 0; b < backends.size(); ++b) {
        backends[b].reset();
        backends[b] = create_backend(names[b], r.device, true, exact_math);
      }
    return_freed_memory();
    const bool peak_per_input = reset_peak_rss();
    const auto start = Clock::now();
    const SceneDesc desc = load_scene_input(input);
    check_outputs_distinct(scene_input_files(input, desc), {{"--json", settings.json_output}});
    SceneStats stats;
    PackedScene scene = build_scene(desc, overrides, stats);
    const double prep_ms = ms_since(start);
    // The primary figure is a depth render (camera rays, closest hit,
    // depth and ids written): the work Embree's comparison does. The same
    // arrays with the frame mode switched, not a copy of the scene: on this
    // project's VM the copy traced up to 1.15x slower than the arrays as built
    // in some runs (README, issue 12's tenth round), and it cost their memory
    // twice.
    const std::uint32_t full_mode = scene.frame.mode;
    // Every use below sets the mode it needs first.
    auto in_mode = [&](std::uint32_t mode) -> const PackedScene& {
      scene.frame.mode = mode;
      return scene;
    };
    for (const auto& backend : backends) {
      TraceOptions options;
      options.threads = threads;
      // Warm-ups, so that --repeat 1 times a warm trace too: a Vulkan
      // backend compiles each frame mode's pipeline at its first trace (into
      // upload_ms), and a first trace on either faults its buffers in.
      backend->trace(in_mode(gpu::kModeDepthIds), options);
      const TraceResult prim = best_of(*backend, in_mode(gpu::kModeDepthIds), options, settings.repeat);
      backend->trace(in_mode(full_mode), options);
      const TraceResult full = best_of(*backend, in_mode(full_mode), options, settings.repeat);
      nlohmann::json j = make_stats_json(backend->name(), backend->device_name(), scene, stats,
                                         full, prep_ms + full.upload_ms + full.trace_ms);
      j["input"] = input;
      j["primary_trace_ms"] = prim.trace_ms;
      j["primary_mrays_per_s"] =
          prim.trace_ms > 0 ? double(prim.primary_rays) / prim.trace_ms / 1000.0 : 0.0;
      if (backend->name() == "cpu") j["threads"] = threads;
      if (backend->name() == "vulkan") j["gpu_math"] = r.gpu_math;
      j["peak_rss_scope"] = peak_per_input ? "input" : "process";
      print_line(print, "%-22s %-7s %-*s %10zu %8zu %7.2f %6.1f %8.1f %8.1f %8.1f %8.1f %8.1f %9.1f %9.2f %8.2f %8.0f",
                  std::filesystem::path(input).filename().string().c_str(),
                  backend->name().c_str(), device_width, backend->device_name().c_str(),
                  stats.triangles, stats.bvh_nodes, stats.sah_cost,
                  j["device_bytes_per_triangle"].get<double>(), stats.load_ms, stats.smooth_ms,
                  stats.tessellate_ms, stats.bvh_build_ms, full.upload_ms, full.trace_ms,
                  j["primary_mrays_per_s"].get<double>(), j["mrays_per_s"].get<double>(),
                  j["peak_rss_mb"].get<double>());
      if (stats.geometry == GeometryKind::Patches) {
        print_line(print, "  patches %zu, sub-patches %zu, device bytes %zu (%.0f per patch)",
                    stats.patches, stats.sub_patches, scene_device_bytes(scene),
                    double(scene_device_bytes(scene)) / double(std::max<std::size_t>(stats.patches, 1)));
        j["versus_triangles"] = benchmarks::compare_with_tessellation(
            desc, overrides, scene.frame, prim, scene_device_bytes(scene),
            [&](const PackedScene& s) {
              backend->trace(s, options);  // warm-up, as above
              return best_of(*backend, s, options, settings.repeat);
            },
            print);
      }
#ifdef SMOOTHRT_HAVE_EMBREE
      // Embree traces triangles: with patches it would see the floor only.
      if (backend->name() == "cpu" && stats.geometry == GeometryKind::Triangles) {
        const benchmarks::EmbreeFigures e =
            benchmarks::run_embree_comparison(in_mode(gpu::kModeDepthIds), threads, settings.repeat);
        benchmarks::report_embree_figures(e, stats.bvh_build_ms,
                                          j["primary_mrays_per_s"].get<double>(), j, print);
      }
#endif
      runs.push_back(j);
    }
  }
  // The first run's figures (first input, first backend) at the top, so the
  // file is always a SPEC section 7 object; every run, each with the SPEC
  // keys, in `runs`.
  nlohmann::json out = runs.empty() ? nlohmann::json::object() : runs[0];
  out["smoothrt_version"] = SMOOTHRT_VERSION;
  out["inputs"] = inputs;
  out["backends"] = names;
  out["repeat"] = settings.repeat;
  out["runs"] = runs;
  const std::string text = out.dump(2) + "\n";
  if (!settings.json_output.empty()) write_file_atomically(settings.json_output, text);
  return text;
}

}  // namespace smoothrt
