// smoothrt render INPUT [options]
#include <chrono>
#include <fstream>
#include <iostream>

#include "cli/backend_factory.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/progress.h"
#include "cli/scene_input.h"
#include "render/aov.h"
#include "render/output_format.h"
#include "render/overlay.h"
#include "render/render_stats.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_overlap.h"

namespace smoothrt::cli {

void add_render_command(CLI::App& app) {
  struct Args {
    std::string input, output, backend = "auto", aov = "color", stats;
    std::string overlay = "none";
    std::optional<std::uint32_t> device;
    unsigned threads = 0;
    SceneCliOptions scene;
    GpuMathCliOption gpu_math;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "render", "ray trace a scene (.json) or a bare mesh (.obj); no INPUT renders the demo");
  cmd->add_option("INPUT", args->input, "scene file (.json) or mesh (.obj)");
  cmd->add_option("-o,--output", args->output,
                  "output image: .png or .pfm for colour, .pfm for an AOV (default out.png, "
                  "out.pfm with an AOV)");
  cmd->add_option("--backend", args->backend, "auto | vulkan | cpu (default auto)")
      ->check(CLI::IsMember({"auto", "vulkan", "cpu"}));
  cmd->add_option("--device", args->device, "Vulkan device index (see `smoothrt devices`)");
  cmd->add_option("--aov", args->aov, "color | depth | normal | primid | objid (default color)")
      ->check(CLI::IsMember(aov_names()));
  cmd->add_option("--overlay", args->overlay,
                  "none | edges | control: draw the input polygon edges or the control nets "
                  "over the colour image, hidden lines hidden (default none)")
      ->check(CLI::IsMember({"none", "edges", "control"}));
  cmd->add_option("--threads", args->threads, "CPU threads (default: all cores)");
  cmd->add_option("--stats", args->stats, "write the render statistics as JSON");
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    const Aov aov = *parse_aov(args->aov);
    const OverlayKind overlay = *parse_overlay(args->overlay);
    if (overlay != OverlayKind::None && aov != Aov::Color)
      throw InputError("--overlay draws over the colour image; it cannot go with --aov " +
                       args->aov);
    const std::string output =
        !args->output.empty() ? args->output : aov == Aov::Color ? "out.png" : "out.pfm";
    check_output_path(output);
    if (!args->stats.empty()) check_output_path(args->stats);

    ProgressBar bar("render", args->quiet);
    if (!args->input.empty()) bar.stage("reading " + args->input);
    const SceneDesc desc = load_scene_input(args->input, args->quiet);
    check_outputs_distinct(scene_input_files(args->input, desc),
                           {{"-o", output}, {"--stats", args->stats}});
    output_format(output, aov);
    bar.clear();  // the backend's notice, if any, on a line of its own
    std::unique_ptr<TraceBackend> backend =
        create_backend(args->backend, args->device, args->quiet, args->gpu_math.exact());

    SceneStats stats;
    SceneOverrides overrides = args->scene.overrides(aov != Aov::Color);
    overrides.overlay = overlay;
    if (bar.enabled()) overrides.stage = [&bar](const std::string& label) { bar.stage(label); };
    overrides.check_size = scene_size_check(backend, args->backend == "auto", args->quiet);
    const PackedScene scene = build_scene(desc, overrides, stats);
    bar.clear();
    if (!args->quiet)
      for (const std::string& w : stats.warnings) std::cerr << "smoothrt: warning: " << w << "\n";

    TraceOptions options;
    options.threads = args->threads;
    if (bar.enabled()) options.progress = [&bar](double f) { bar.update(f); };
    TraceResult result = backend->trace(scene, options);
    bar.clear();
    if (overlay != OverlayKind::None) {
      const std::vector<glm::vec3> shown = draw_overlay(result, scene.frame, stats.overlay_lines,
                                                        default_overlay_style(overlay));
      for (std::size_t i = 0; i < shown.size(); ++i) result.pixels[i].color = shown[i];
    }
    write_file_atomically(output, encode_aov(result, aov, output));

    const double total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const nlohmann::json j = make_stats_json(backend->name(), backend->device_name(), scene,
                                             stats, result, total_ms);
    if (!args->stats.empty()) write_file_atomically(args->stats, j.dump(2) + "\n");
    if (!args->quiet)
      std::cerr << "smoothrt: " << output << ": " << result.width << "x" << result.height
                << " " << to_string(aov) << ", " << stats.triangles << " triangles, "
                << result.rays << " rays in " << result.trace_ms << " ms ("
                << j["mrays_per_s"].get<double>() << " Mrays/s) on " << backend->name() << " ("
                << backend->device_name() << ")\n";
  });
}

}  // namespace smoothrt::cli
