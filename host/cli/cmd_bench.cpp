// smoothrt bench INPUT... [--backend cpu|vulkan|all] [--json FILE]
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <iostream>

#include "cli/backend_factory.h"
#include "cli/commands.h"
#include "cli/scene_input.h"
#include "render/render_stats.h"
#include "util/atomic_file.h"
#include "util/errors.h"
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
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "time preprocessing and tracing");
  cmd->add_option("INPUT", args->inputs, "scene files (.json) or meshes (.obj)")->required();
  cmd->add_option("--backend", args->backend, "cpu | vulkan | all (default cpu)")
      ->check(CLI::IsMember({"cpu", "vulkan", "all", "auto"}));
  cmd->add_option("--device", args->device, "Vulkan device index");
  cmd->add_option("--threads", args->threads, "CPU threads (default: all cores)");
  cmd->add_option("--repeat", args->repeat, "traces per figure; the fastest counts (default 3)")
      ->check(CLI::Range(1u, 100u));
  cmd->add_option("--json", args->json, "write the figures (SPEC section 7 keys) as JSON");
  add_scene_options(*cmd, args->scene);
  cmd->callback([args] {
    if (!args->json.empty()) check_output_path(args->json);
    std::vector<std::string> backends;
    if (args->backend == "all")
      backends = vulkan_compiled_in() ? std::vector<std::string>{"cpu", "vulkan"}
                                      : std::vector<std::string>{"cpu"};
    else
      backends = {args->backend};

    nlohmann::json runs = nlohmann::json::array();
    std::printf("%-22s %-7s %-34s %10s %8s %7s %6s %8s %8s %8s %8s %8s %9s %9s %8s %8s\n",
                "input", "backend", "device", "triangles", "nodes", "SAH", "B/tri", "load_ms",
                "smooth", "tess_ms", "bvh_ms", "upload", "trace_ms", "prim_Mr/s", "Mrays/s",
                "peak_MB");
    for (const std::string& input : args->inputs) {
      const auto start = std::chrono::steady_clock::now();
      const SceneDesc desc = load_scene_input(input);
      SceneStats stats;
      const PackedScene scene = build_scene(desc, args->scene.overrides(false), stats);
      const double prep_ms = ms_since(start);
      PackedScene primary = scene;
      primary.frame.mode = gpu::kModePrimary;
      for (const std::string& name : backends) {
        std::unique_ptr<TraceBackend> backend = create_backend(name, args->device, true);
        TraceOptions options;
        options.threads = args->threads;
        backend->trace(primary, options);  // warm-up: first dispatch compiles on lavapipe
        const TraceResult prim = best_of(*backend, primary, options, args->repeat);
        const TraceResult full = best_of(*backend, scene, options, args->repeat);
        nlohmann::json j = make_stats_json(backend->name(), backend->device_name(), scene, stats,
                                           full, prep_ms + full.upload_ms + full.trace_ms);
        j["input"] = input;
        j["primary_trace_ms"] = prim.trace_ms;
        j["primary_mrays_per_s"] =
            prim.trace_ms > 0 ? double(prim.primary_rays) / prim.trace_ms / 1000.0 : 0.0;
        j["threads"] = args->threads;
        std::printf("%-22s %-7s %-34.34s %10zu %8zu %7.2f %6.1f %8.1f %8.1f %8.1f %8.1f %8.1f %9.1f %9.2f %8.2f %8.0f\n",
                    std::filesystem::path(input).filename().string().c_str(),
                    backend->name().c_str(), backend->device_name().c_str(), stats.triangles,
                    stats.bvh_nodes, stats.sah_cost,
                    j["device_bytes_per_triangle"].get<double>(), stats.load_ms, stats.smooth_ms,
                    stats.tessellate_ms, stats.bvh_build_ms, full.upload_ms, full.trace_ms,
                    j["primary_mrays_per_s"].get<double>(), j["mrays_per_s"].get<double>(),
                    j["peak_rss_mb"].get<double>());
        std::fflush(stdout);
#ifdef SMOOTHRT_HAVE_EMBREE
        if (backend->name() == "cpu") {
          const EmbreeFigures e = run_embree_comparison(primary, args->threads, args->repeat);
          report_embree_figures(e, stats.bvh_build_ms, j["primary_mrays_per_s"].get<double>(), j);
        }
#endif
        runs.push_back(j);
      }
    }
    if (!args->json.empty()) {
      nlohmann::json out = runs.empty() ? nlohmann::json::object() : runs[0];
      out["runs"] = runs;
      write_file_atomically(args->json, out.dump(2) + "\n");
    }
  });
}

}  // namespace smoothrt::cli
