#include "cli/scene_input.h"

#include <chrono>

#include "cli/progress.h"
#include "mesh/mesh_import.h"
#include "scene/scene_parser.h"
#include "util/errors.h"

namespace smoothrt::cli {
namespace {

bool has_extension(const std::string& path, const std::string& ext) {
  if (path.size() < ext.size()) return false;
  std::string tail = path.substr(path.size() - ext.size());
  for (char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
  return tail == ext;
}

// Parsing is linear but a scene of a million lights still takes seconds: a
// progress line then, and none for the usual file that parses at once.
SceneDesc load_scene_file_showing_progress(const std::string& path, bool quiet) {
  constexpr std::chrono::milliseconds kQuietFor(500);
  ProgressBar bar("loading " + path, quiet);
  if (!bar.enabled()) return load_scene_file(path);
  const auto start = std::chrono::steady_clock::now();
  return load_scene_file(path, [&](double fraction) {
    if (std::chrono::steady_clock::now() - start >= kQuietFor) bar.update(fraction);
  });
}

}  // namespace

SceneDesc load_scene_input(const std::string& input, bool quiet) {
  if (input.empty()) return embedded_demo_scene();
  if (has_extension(input, ".json")) return load_scene_file_showing_progress(input, quiet);
  if (is_mesh_path(input)) return default_scene_for_mesh(input);
  throw InputError(input, 0,
                   std::string("unknown input type: expected a scene (.json) or a mesh (") +
                       mesh_formats_list() + ")");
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

}  // namespace smoothrt::cli
