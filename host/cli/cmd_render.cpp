// smoothrt render INPUT [options]
#include <chrono>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/camera_options.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/part_identity.h"
#include "cli/progress.h"
#include "cli/scene_input.h"
#include "smoothrt/smoothrt.h"
#include "util/atomic_file.h"
#include "util/file_overlap.h"
#include "util/frame_pattern.h"

namespace smoothrt::cli {

namespace {

// The frames rendered (all of --frames, or --frame alone), each with its
// name: the -o pattern's, or -o itself without --frames.
std::pair<std::vector<std::uint32_t>, std::vector<std::string>> frame_outputs(
    const std::string& output, std::optional<std::uint32_t> count,
    std::optional<std::uint32_t> only) {
  if (!count) return {{0}, {output}};
  const FramePattern pattern(output);
  std::pair<std::vector<std::uint32_t>, std::vector<std::string>> out;
  for (std::uint32_t k = 0; k < *count; ++k)
    if (!only || k == *only) {
      out.first.push_back(k);
      out.second.push_back(pattern.name(k));
    }
  return out;
}

}  // namespace

void add_render_command(CLI::App& app) {
  struct Args {
    std::string input, output, backend = "auto", aov = "color", stats;
    std::string overlay = "none";
    std::optional<std::string> tile;
    std::optional<std::uint32_t> device, frame;
    unsigned threads = 0;
    SceneCliOptions scene;
    GpuMathCliOption gpu_math;
    CameraSettings camera;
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
      ->check(CLI::IsMember([] {
        std::vector<std::string> names = kAovNames;
        names.push_back("all");  // every one, as channels of one .exr
        return names;
      }()));
  cmd->add_option("--overlay", args->overlay,
                  "none | edges | control: draw the input polygon edges or the control nets "
                  "over the colour image, hidden lines hidden (default none)")
      ->check(CLI::IsMember({"none", "edges", "control"}));
  cmd->add_option("--threads", args->threads, "CPU threads (default: all cores)");
  cmd->add_option("--stats", args->stats, "write the render statistics as JSON");
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  add_camera_options(*cmd, args->camera);
  cmd->add_option("--tile", args->tile,
                  "K/N: render only the K-th (from 0, the top) of N horizontal bands of rows, "
                  "with its placement in OUTPUT.json, for `smoothrt stitch`");
  cmd->add_option("--frame", args->frame, "with --frames: render only frame K (from 0)");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args, cmd] {
    const std::string& aov = args->aov;
    RenderSettings settings = args->scene.settings();
    settings.backend = args->backend;
    settings.device = args->device;
    settings.gpu_math = args->gpu_math.value;
    settings.aov = aov;
    settings.camera = args->camera;
    settings.overlay = args->overlay;
    settings.tile = args->tile;
    settings.threads = args->threads;
    settings.quiet = args->quiet;
    check_render_settings(settings);  // before any file is read
    const std::string output = !args->output.empty() ? args->output
                               : aov == "color"      ? "out.png"
                               : aov == "all"        ? "out.exr"
                                                     : "out.pfm";
    if (args->frame && !args->camera.frames)
      throw InputError("--frame " + std::to_string(*args->frame) +
                       " picks one frame of a turntable; give --frames N too");
    if (args->frame && *args->frame >= *args->camera.frames)
      throw InputError("--frame " + std::to_string(*args->frame) + ": --frames " +
                       std::to_string(*args->camera.frames) + " has frames 0 to " +
                       std::to_string(*args->camera.frames - 1));
    const auto [frames, outputs] = frame_outputs(output, args->camera.frames, args->frame);
    std::vector<NamedPath> written;
    for (const std::string& name : outputs) {
      written.push_back({"-o", name});
      if (args->tile) written.push_back({"the placement record of -o", part_record_path(name)});
    }
    written.push_back({"--stats", args->stats});
    for (const NamedPath& w : written)
      if (!w.path.empty()) check_output_path(w.path);

    ProgressBar bar("render", args->quiet);
    if (!args->input.empty()) bar.stage("reading " + args->input);
    const Scene scene = load_scene(args->input, args->quiet);
    const std::vector<NamedPath> input_files = scene_input_files(scene);
    check_outputs_distinct(input_files, written);
    check_image_path(outputs.front(), aov);
    bar.clear();  // the backend's notice, if any, on a line of its own

    // One progress bar across the frames.
    std::size_t frames_done = 0;
    if (bar.enabled()) {
      settings.stage = [&bar](const std::string& label) { bar.stage(label); };
      const double count = double(frames.size());
      settings.progress = [&bar, &frames_done, count](double f) {
        bar.update((double(frames_done) + f) / count);
      };
    }
    Renderer renderer(scene, settings);
    bar.clear();
    if (!args->quiet)
      for (const std::string& w : renderer.warnings()) std::cerr << "smoothrt: warning: " << w << "\n";
    const std::string hash = args->tile ? render_hash(*cmd, input_files) : std::string();

    // Each frame traced and written in turn (one frame's image held at a
    // time); the figures of all frames are summed for --stats and the summary.
    for (; frames_done < frames.size(); ++frames_done) {
      const std::size_t i = frames_done;
      const Image image = renderer.render(frames[i]);
      if (args->tile)
        renderer.save_part(image, outputs[i], hash);
      else
        save_image(image, outputs[i], aov);
    }
    bar.clear();

    nlohmann::json j = nlohmann::json::parse(renderer.stats_json());
    if (args->frame) j["frame"] = *args->frame;
    if (!args->stats.empty()) write_file_atomically(args->stats, j.dump(2) + "\n");
    if (!args->quiet)
      std::cerr << "smoothrt: " << (outputs.size() == 1 ? outputs.front() : output) << ": "
                << (outputs.size() > 1 ? std::to_string(outputs.size()) + " frames of " : "")
                << (args->tile ? "rows " + std::to_string(j["rows"][0].get<std::uint32_t>()) +
                                     "-" + std::to_string(j["rows"][1].get<std::uint32_t>() - 1) +
                                     " (tile " + *args->tile + ") of "
                               : "")
                << j["width"].get<std::uint32_t>() << "x" << j["height"].get<std::uint32_t>()
                << " " << aov << ", "
                << j["triangles"].get<std::size_t>() << " triangles, "
                << j["rays"].get<std::uint64_t>() << " rays in " << j["trace_ms"].get<double>()
                << " ms (" << j["mrays_per_s"].get<double>() << " Mrays/s) on "
                << renderer.backend() << " (" << renderer.device() << ")\n";
  });
}

}  // namespace smoothrt::cli
