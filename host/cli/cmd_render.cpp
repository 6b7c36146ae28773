// smoothrt render INPUT [options]
#include <chrono>
#include <fstream>
#include <iostream>

#include "cli/backend_factory.h"
#include "cli/camera_options.h"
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
#include "util/frame_pattern.h"

namespace smoothrt::cli {

void add_render_command(CLI::App& app) {
  struct Args {
    std::string input, output, backend = "auto", aov = "color", stats;
    std::string overlay = "none";
    std::optional<std::uint32_t> device;
    unsigned threads = 0;
    SceneCliOptions scene;
    GpuMathCliOption gpu_math;
    CameraCliOptions camera;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "render", "ray trace a scene (.json) or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb, "
                ".fbx, .dae); no INPUT renders the demo");
  cmd->add_option("INPUT", args->input, "scene file (.json) or mesh (.obj, .ply, .stl, ...)");
  cmd->add_option("-o,--output", args->output,
                  "output image: .png, .pfm or .exr for colour, .pfm or .exr for an AOV, .exr "
                  "for all (default out.png, out.pfm with an AOV, out.exr with all); with "
                  "--frames a name with %d");
  cmd->add_option("--backend", args->backend, "auto | vulkan | cpu (default auto)")
      ->check(CLI::IsMember({"auto", "vulkan", "cpu"}));
  cmd->add_option("--device", args->device, "Vulkan device index (see `smoothrt devices`)");
  cmd->add_option("--aov", args->aov,
                  "color | depth | normal | primid | objid | all (every one, as channels of "
                  "one .exr) (default color)")
      ->check(CLI::IsMember(aov_names(/*with_all=*/true)));
  cmd->add_option("--overlay", args->overlay,
                  "none | edges | control: draw the input polygon edges or the control nets "
                  "over the colour image, hidden lines hidden (default none)")
      ->check(CLI::IsMember({"none", "edges", "control"}));
  cmd->add_option("--threads", args->threads, "CPU threads (default: all cores)");
  cmd->add_option("--stats", args->stats, "write the render statistics as JSON");
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  add_camera_options(*cmd, args->camera);
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    const Aov aov = *parse_aov(args->aov);
    const OverlayKind overlay = *parse_overlay(args->overlay);
    if (overlay != OverlayKind::None && aov != Aov::Color)
      throw InputError("--overlay draws over the colour image; it cannot go with --aov " +
                       args->aov);
    const std::string output = !args->output.empty() ? args->output
                               : aov == Aov::Color   ? "out.png"
                               : aov == Aov::All     ? "out.exr"
                                                     : "out.pfm";
    // One name per frame: the -o pattern's, or -o itself without --frames.
    std::vector<std::string> outputs{output};
    if (args->camera.frames) {
      const FramePattern pattern(output);
      outputs.clear();
      for (std::uint32_t k = 0; k < *args->camera.frames; ++k) outputs.push_back(pattern.name(k));
    }
    for (const std::string& name : outputs) check_output_path(name);
    if (!args->stats.empty()) check_output_path(args->stats);

    ProgressBar bar("render", args->quiet);
    if (!args->input.empty()) bar.stage("reading " + args->input);
    const SceneDesc desc = load_scene_input(args->input, args->quiet);
    const FrameViews views(args->camera, desc);
    std::vector<NamedPath> written;
    for (const std::string& name : outputs) written.push_back({"-o", name});
    written.push_back({"--stats", args->stats});
    check_outputs_distinct(scene_input_files(args->input, desc), written);
    output_format(outputs.front(), aov);
    bar.clear();  // the backend's notice, if any, on a line of its own
    std::unique_ptr<TraceBackend> backend =
        create_backend(args->backend, args->device, args->quiet, args->gpu_math.exact());

    SceneStats stats;
    SceneOverrides overrides = args->scene.overrides(primary_rays_only(aov));
    overrides.overlay = overlay;
    if (bar.enabled()) overrides.stage = [&bar](const std::string& label) { bar.stage(label); };
    overrides.check_size = scene_size_check(backend, args->backend == "auto", args->quiet);
    PackedScene scene = build_scene(desc, overrides, stats);
    bar.clear();
    if (!args->quiet)
      for (const std::string& w : stats.warnings) std::cerr << "smoothrt: warning: " << w << "\n";

    // Each frame traced and written in turn, one progress bar across them;
    // the figures of all frames are summed for --stats and the summary.
    TraceResult totals;
    for (std::uint32_t k = 0; k < views.count(); ++k) {
      views.apply(k, scene, stats);
      TraceOptions options;
      options.threads = args->threads;
      const double frames = views.count();
      if (bar.enabled())
        options.progress = [&bar, k, frames](double f) { bar.update((k + f) / frames); };
      TraceResult result = backend->trace(scene, options);
      if (overlay != OverlayKind::None) {
        const std::vector<glm::vec3> shown = draw_overlay(
            result, scene.frame, stats.overlay_lines, default_overlay_style(overlay));
        for (std::size_t i = 0; i < shown.size(); ++i) result.pixels[i].color = shown[i];
      }
      write_file_atomically(outputs[k], encode_aov(result, aov, outputs[k]));
      totals.width = result.width;
      totals.height = result.height;
      totals.rays += result.rays;
      totals.primary_rays += result.primary_rays;
      totals.upload_ms += result.upload_ms;
      totals.trace_ms += result.trace_ms;
    }
    bar.clear();
    const TraceResult& result = totals;

    const double total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json j = make_stats_json(backend->name(), backend->device_name(), scene, stats,
                                       result, total_ms);
    if (views.turntable()) j["frames"] = views.count();
    if (!args->stats.empty()) write_file_atomically(args->stats, j.dump(2) + "\n");
    if (!args->quiet)
      std::cerr << "smoothrt: " << output << ": "
                << (views.turntable() ? std::to_string(views.count()) + " frames of " : "")
                << result.width << "x" << result.height << " " << to_string(aov) << ", "
                << stats.triangles << " triangles, "
                << result.rays << " rays in " << result.trace_ms << " ms ("
                << j["mrays_per_s"].get<double>() << " Mrays/s) on " << backend->name() << " ("
                << backend->device_name() << ")\n";
  });
}

}  // namespace smoothrt::cli
