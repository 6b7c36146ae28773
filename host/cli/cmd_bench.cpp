// smoothrt bench INPUT... [--backend cpu|vulkan|all] [--json FILE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "api/backend_factory.h"
#include "cli/bench_geometry.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/scene_input.h"
#include "cpu_ref/cpu_backend.h"
#include "render/render_stats.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_overlap.h"
#include "util/memory_policy.h"
#ifdef SMOOTHRT_HAVE_EMBREE
#include "cli/embree_compare.h"
#endif

namespace smoothrt::cli {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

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

void add_bench_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> inputs;
    std::string backend = "cpu", json;
    std::optional<std::uint32_t> device;
    unsigned threads = 0, repeat = 3;
    SceneCliOptions scene;
    GpuMathCliOption gpu_math;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "time preprocessing and tracing");
  cmd->add_option("INPUT", args->inputs, "scene files (.json) or meshes (.obj)")->required();
  cmd->add_option("--backend", args->backend, "cpu | vulkan | all (default cpu)")
      ->check(CLI::IsMember({"cpu", "vulkan", "all", "auto"}));
  cmd->add_option("--device", args->device, "Vulkan device index");
  cmd->add_option("--threads", args->threads, "CPU threads (default or 0: all cores)");
  cmd->add_option("--repeat", args->repeat, "traces per figure; the fastest counts (default 3)")
      ->check(CLI::Range(1u, 100u));
  cmd->add_option("--json", args->json, "write the figures (SPEC section 7 keys) as JSON");
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  cmd->callback([args] {
    if (!args->json.empty()) check_output_path(args->json);
    std::vector<NamedPath> inputs;
    for (const std::string& input : args->inputs) inputs.push_back({"the input", input});
    check_outputs_distinct(inputs, {{"--json", args->json}});
    std::vector<std::string> names;
    if (args->backend == "all")
      names = vulkan_compiled_in() ? std::vector<std::string>{"cpu", "vulkan"}
                                   : std::vector<std::string>{"cpu"};
    else
      names = {args->backend};
    // Every backend before the table: a bad --device fails before the header.
    std::vector<std::unique_ptr<TraceBackend>> backends;
    for (const std::string& name : names)
      backends.push_back(create_backend(name, args->device, true, args->gpu_math.exact()));
    // --threads 0 means all cores, as in render; the JSON records the count used.
    const unsigned threads = cpu_threads(args->threads);
    int device_width = 6;
    for (const auto& backend : backends)
      device_width = std::max(device_width, int(backend->device_name().size()));

    nlohmann::json runs = nlohmann::json::array();
    std::printf("%-22s %-7s %-*s %10s %8s %7s %6s %8s %8s %8s %8s %8s %9s %9s %8s %8s\n",
                "input", "backend", device_width, "device", "triangles", "nodes", "SAH", "B/tri",
                "load_ms", "smooth", "tess_ms", "bvh_ms", "upload", "trace_ms", "prim_Mr/s",
                "Mrays/s", "peak_MB");
    for (std::size_t k = 0; k < args->inputs.size(); ++k) {
      const std::string& input = args->inputs[k];
      // Each input's peak from where this one starts, not the previous one's:
      // fresh backends (a Vulkan backend keeps the last scene's buffers), the
      // freed heap handed back, then the peak reset to the resident size.
      if (k > 0)
        for (std::size_t b = 0; b < backends.size(); ++b) {
          backends[b].reset();
          backends[b] = create_backend(names[b], args->device, true, args->gpu_math.exact());
        }
      return_freed_memory();
      const bool peak_per_input = reset_peak_rss();
      const auto start = std::chrono::steady_clock::now();
      const SceneDesc desc = load_scene_input(input);
      check_outputs_distinct(scene_input_files(input, desc), {{"--json", args->json}});
      SceneStats stats;
      const SceneOverrides overrides = args->scene.overrides(false);
      const PackedScene scene = build_scene(desc, overrides, stats);
      const double prep_ms = ms_since(start);
      PackedScene primary = scene;
      // The primary figure is a depth render (camera rays, closest hit,
      // depth and ids written): the work Embree's comparison does.
      primary.frame.mode = gpu::kModeDepthIds;
      for (const auto& backend : backends) {
        TraceOptions options;
        options.threads = threads;
        backend->trace(primary, options);  // warm-up: first dispatch compiles on lavapipe
        const TraceResult prim = best_of(*backend, primary, options, args->repeat);
        const TraceResult full = best_of(*backend, scene, options, args->repeat);
        nlohmann::json j = make_stats_json(backend->name(), backend->device_name(), scene, stats,
                                           full, prep_ms + full.upload_ms + full.trace_ms);
        j["input"] = input;
        j["primary_trace_ms"] = prim.trace_ms;
        j["primary_mrays_per_s"] =
            prim.trace_ms > 0 ? double(prim.primary_rays) / prim.trace_ms / 1000.0 : 0.0;
        if (backend->name() == "cpu") j["threads"] = threads;
        if (backend->name() == "vulkan") j["gpu_math"] = args->gpu_math.value;
        j["peak_rss_scope"] = peak_per_input ? "input" : "process";
        std::printf("%-22s %-7s %-*s %10zu %8zu %7.2f %6.1f %8.1f %8.1f %8.1f %8.1f %8.1f %9.1f %9.2f %8.2f %8.0f\n",
                    std::filesystem::path(input).filename().string().c_str(),
                    backend->name().c_str(), device_width, backend->device_name().c_str(),
                    stats.triangles, stats.bvh_nodes, stats.sah_cost,
                    j["device_bytes_per_triangle"].get<double>(), stats.load_ms, stats.smooth_ms,
                    stats.tessellate_ms, stats.bvh_build_ms, full.upload_ms, full.trace_ms,
                    j["primary_mrays_per_s"].get<double>(), j["mrays_per_s"].get<double>(),
                    j["peak_rss_mb"].get<double>());
        std::fflush(stdout);
        if (stats.geometry == GeometryKind::Patches) {
          std::printf("  patches %zu, sub-patches %zu, device bytes %zu (%.0f per patch)\n",
                      stats.patches, stats.sub_patches, scene_device_bytes(scene),
                      double(scene_device_bytes(scene)) / double(std::max<std::size_t>(stats.patches, 1)));
          j["versus_triangles"] = compare_with_tessellation(
              desc, overrides, scene.frame, prim, scene_device_bytes(scene),
              [&](const PackedScene& s) {
                backend->trace(s, options);  // warm-up, as above
                return best_of(*backend, s, options, args->repeat);
              });
        }
#ifdef SMOOTHRT_HAVE_EMBREE
        // Embree traces triangles: with patches it would see the floor only.
        if (backend->name() == "cpu" && stats.geometry == GeometryKind::Triangles) {
          const EmbreeFigures e = run_embree_comparison(primary, threads, args->repeat);
          report_embree_figures(e, stats.bvh_build_ms, j["primary_mrays_per_s"].get<double>(), j);
        }
#endif
        runs.push_back(j);
      }
    }
    if (!args->json.empty()) {
      // One run: its figures at the top (SPEC section 7) as well as in `runs`;
      // several: only the run metadata beside `runs`, one object per input
      // and backend, each with the SPEC keys.
      nlohmann::json out = runs.size() == 1 ? runs[0] : nlohmann::json::object();
      out["smoothrt_version"] = SMOOTHRT_VERSION;
      out["inputs"] = args->inputs;
      out["backends"] = names;
      out["repeat"] = args->repeat;
      out["runs"] = runs;
      write_file_atomically(args->json, out.dump(2) + "\n");
    }
  });
}

}  // namespace smoothrt::cli
