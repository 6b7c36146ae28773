#include "cli/scene_input.h"

#include <chrono>

#include "cli/progress.h"

namespace smoothrt::cli {

// Parsing is linear but a scene of a million lights still takes seconds: a
// progress line then, and none for the usual file that parses at once.
Scene load_scene(const std::string& input, bool quiet) {
  constexpr std::chrono::milliseconds kQuietFor(500);
  ProgressBar bar("loading " + input, quiet);
  if (!bar.enabled()) return Scene::load(input);
  const auto start = std::chrono::steady_clock::now();
  return Scene::load(input, [&](double fraction) {
    if (std::chrono::steady_clock::now() - start >= kQuietFor) bar.update(fraction);
  });
}

std::vector<NamedPath> scene_input_files(const Scene& scene) {
  std::vector<NamedPath> files;
  for (Scene::File& f : scene.files()) files.push_back({std::move(f.role), std::move(f.path)});
  return files;
}

void add_scene_options(CLI::App& cmd, SceneCliOptions& o) {
  cmd.add_option("--width", o.width, "image width in pixels")
      ->check(CLI::Range(1u, kMaxImageSide));
  cmd.add_option("--height", o.height, "image height in pixels")
      ->check(CLI::Range(1u, kMaxImageSide));
  cmd.add_option("--spp", o.spp, "samples per pixel")->check(CLI::Range(1u, kMaxSpp));
  cmd.add_option("--level", o.level, "tessellation level for every object (1-256)")
      ->check(CLI::Range(1u, kMaxLevel));
  cmd.add_option("--smoothing", o.smoothing, "flat | bezier | pn | auto, for every object")
      ->check(CLI::IsMember({"flat", "bezier", "pn", "auto"}));
  cmd.add_option("--normal-weighting", o.normal_weighting, "uniform | area | angle")
      ->check(CLI::IsMember({"uniform", "area", "angle"}));
  cmd.add_flag("--no-weld", o.no_weld, "keep vertices at equal positions apart");
  cmd.add_flag("--keep-duplicates", o.keep_duplicates,
               "keep faces with the same corners as an earlier face (dropped by default)");
  cmd.add_option("--bvh", o.bvh,
                 "wide (4 children per node, the default) | binary (2, the reference)")
      ->check(CLI::IsMember({"wide", "binary"}));
  cmd.add_option("--geometry", o.geometry,
                 "triangles (tessellate at --level, the default) | patches (intersect the "
                 "smooth patches themselves; --level has no effect), for every object")
      ->check(CLI::IsMember({"triangles", "patches"}));
  add_sharp_edge_options(cmd, o.sharp);
}

RenderSettings SceneCliOptions::settings() const {
  RenderSettings out;
  out.width = width;
  out.height = height;
  out.spp = spp;
  out.level = level;
  out.smoothing = smoothing;
  out.geometry = geometry;
  out.bvh = bvh;
  out.normal_weighting = normal_weighting;
  out.crease_angle = sharp.crease_angle;
  out.normals = sharp.normals;
  out.smoothing_groups = !sharp.no_smoothing_groups;
  out.weld = !no_weld;
  out.keep_duplicates = keep_duplicates;
  return out;
}

}  // namespace smoothrt::cli
