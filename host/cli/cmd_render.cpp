// smoothrt render INPUT [options]
#include <chrono>
#include <fstream>
#include <iostream>

#include "api/backend_factory.h"
#include "cli/camera_options.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/part_identity.h"
#include "cli/progress.h"
#include "cli/scene_input.h"
#include "image/part_record.h"
#include "render/aov.h"
#include "render/output_format.h"
#include "render/overlay.h"
#include "render/render_stats.h"
#include "render/tiling.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_overlap.h"
#include "util/frame_pattern.h"

namespace smoothrt::cli {

namespace {

// The overlay over a band (--tile): drawn on the band placed in an empty
// frame, so that every pixel of the band gets what it gets in the whole
// frame (a line sample writes only its own pixel, tested against that
// pixel's depth).
std::vector<glm::vec3> overlay_colors(const TraceResult& band, const gpu::FrameParams& frame,
                                      std::span<const Segment> lines, OverlayKind kind) {
  const OverlayStyle style = default_overlay_style(kind);
  if (band.y0 == 0 && band.height == frame.height)
    return draw_overlay(band, frame, lines, style);
  TraceResult whole = band;
  whole.y0 = 0;
  whole.height = frame.height;
  whole.pixels.assign(std::size_t(frame.width) * frame.height, gpu::PixelOut{});
  std::copy(band.pixels.begin(), band.pixels.end(),
            whole.pixels.begin() + std::ptrdiff_t(band.y0) * frame.width);
  const std::vector<glm::vec3> shown = draw_overlay(whole, frame, lines, style);
  const auto first = shown.begin() + std::ptrdiff_t(band.y0) * frame.width;
  return {first, first + std::ptrdiff_t(band.pixels.size())};
}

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
  cmd->add_option("--tile", args->tile,
                  "K/N: render only the K-th (from 0, the top) of N horizontal bands of rows, "
                  "with its placement in OUTPUT.json, for `smoothrt stitch`");
  cmd->add_option("--frame", args->frame, "with --frames: render only frame K (from 0)");
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args, cmd] {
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
    const std::optional<TileIndex> tile =
        args->tile ? std::optional(parse_tile(*args->tile)) : std::nullopt;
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
      if (tile) written.push_back({"the placement record of -o", part_record_path(name)});
    }
    written.push_back({"--stats", args->stats});
    for (const NamedPath& w : written)
      if (!w.path.empty()) check_output_path(w.path);

    ProgressBar bar("render", args->quiet);
    if (!args->input.empty()) bar.stage("reading " + args->input);
    const SceneDesc desc = load_scene_input(args->input, args->quiet);
    const FrameViews views(args->camera, desc);
    const std::vector<NamedPath> input_files = scene_input_files(args->input, desc);
    check_outputs_distinct(input_files, written);
    output_format(outputs.front(), aov);
    bar.clear();  // the backend's notice, if any, on a line of its own
    std::unique_ptr<TraceBackend> backend =
        create_backend(args->backend, args->device, args->quiet, args->gpu_math.exact());

    SceneStats stats;
    SceneOverrides overrides = args->scene.overrides(primary_rays_only(aov));
    overrides.primary_normals = aov == Aov::Normal;
    overrides.overlay = overlay;
    if (bar.enabled()) overrides.stage = [&bar](const std::string& label) { bar.stage(label); };
    overrides.check_size = scene_size_check(backend, args->backend == "auto", args->quiet);
    PackedScene scene = build_scene(desc, overrides, stats);
    bar.clear();
    const std::optional<RowBand> band =
        tile ? std::optional(tile_rows(*tile, scene.frame.height)) : std::nullopt;
    PartRecord part;
    if (tile) {
      part = part_record(*cmd, input_files, *backend, args->gpu_math);
      part.tile = *tile;
      part.rows = *band;
      part.width = scene.frame.width;
      part.height = scene.frame.height;
      part.aov = to_string(aov);
      part.format = to_string(output_format(outputs.front(), aov));
    }
    if (!args->quiet)
      for (const std::string& w : stats.warnings) std::cerr << "smoothrt: warning: " << w << "\n";

    // Each frame traced and written in turn, one progress bar across them;
    // the figures of all frames are summed for --stats and the summary.
    TraceResult totals;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      views.apply(frames[i], scene, stats);
      TraceOptions options;
      options.threads = args->threads;
      options.rows = band;
      const double count = double(frames.size());
      if (bar.enabled())
        options.progress = [&bar, i, count](double f) { bar.update((double(i) + f) / count); };
      TraceResult result = backend->trace(scene, options);
      if (overlay != OverlayKind::None) {
        const std::vector<glm::vec3> shown =
            overlay_colors(result, scene.frame, stats.overlay_lines, overlay);
        for (std::size_t p = 0; p < shown.size(); ++p) result.pixels[p].color = shown[p];
      }
      write_file_atomically(outputs[i], encode_aov(result, aov, outputs[i]));
      if (tile) {
        if (views.turntable()) part.frame = frames[i];
        write_file_atomically(part_record_path(outputs[i]), encode_part_record(part));
      }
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
    if (args->frame) j["frame"] = *args->frame;
    if (band) {
      j["tile"] = {tile->index, tile->count};
      j["rows"] = {band->y0, band->y1};
    }
    if (!args->stats.empty()) write_file_atomically(args->stats, j.dump(2) + "\n");
    if (!args->quiet)
      std::cerr << "smoothrt: " << (outputs.size() == 1 ? outputs.front() : output) << ": "
                << (outputs.size() > 1 ? std::to_string(outputs.size()) + " frames of " : "")
                << (band ? "rows " + std::to_string(band->y0) + "-" +
                               std::to_string(band->y1 - 1) + " (tile " + *args->tile + ") of "
                         : "")
                << scene.frame.width << "x" << scene.frame.height << " " << to_string(aov) << ", "
                << stats.triangles << " triangles, "
                << result.rays << " rays in " << result.trace_ms << " ms ("
                << j["mrays_per_s"].get<double>() << " Mrays/s) on " << backend->name() << " ("
                << backend->device_name() << ")\n";
  });
}

}  // namespace smoothrt::cli
