#include "cli/scene_input.h"

#include <chrono>

#include "cli/progress.h"
#include "scene/scene_input.h"
#include "scene/scene_parser.h"

namespace smoothrt::cli {

namespace {

// Parsing is linear but a scene of a million lights still takes seconds: a
// progress line then, and none for the usual file that parses at once.
template <typename Load>
auto load_showing_progress(const std::string& input, bool quiet, Load&& load) {
  constexpr std::chrono::milliseconds kQuietFor(500);
  ProgressBar bar("loading " + input, quiet);
  if (!bar.enabled()) return load(input, std::function<void(double)>{});
  const auto start = std::chrono::steady_clock::now();
  return load(input, std::function<void(double)>([&](double fraction) {
    if (std::chrono::steady_clock::now() - start >= kQuietFor) bar.update(fraction);
  }));
}

}  // namespace

SceneDesc load_scene_input(const std::string& input, bool quiet) {
  return load_showing_progress(input, quiet, [](const std::string& path, const auto& progress) {
    return smoothrt::load_scene_input(path, progress);
  });
}

Scene load_scene(const std::string& input, bool quiet) {
  return load_showing_progress(input, quiet, [](const std::string& path, const auto& progress) {
    return Scene::load(path, progress);
  });
}

std::vector<NamedPath> scene_input_files(const std::string& input, const SceneDesc& desc) {
  std::vector<NamedPath> files;
  if (!input.empty()) files.push_back({"the input", input});
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (!object.mesh_text.empty() || object.mesh_path == input) continue;
    files.push_back({"the mesh of /objects/" + std::to_string(i), object.mesh_path});
  }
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

SceneOverrides SceneCliOptions::overrides(bool primary_only) const {
  SceneOverrides out;
  out.width = width;
  out.height = height;
  out.spp = spp;
  out.level = level;
  if (smoothing) out.smoothing = parse_smoothing_mode(*smoothing);
  out.weighting = parse_normal_weighting(normal_weighting).value_or(NormalWeighting::Uniform);
  out.no_weld = no_weld;
  out.keep_duplicates = keep_duplicates;
  out.primary_only = primary_only;
  if (bvh) out.bvh_width = *bvh == "binary" ? 2u : gpu::kBvhWidth;
  if (geometry) out.geometry = parse_geometry_kind(*geometry);
  sharp.apply(out);
  return out;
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
