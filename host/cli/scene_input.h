// What `render`, `conform` and `bench` accept as INPUT, and the options they share.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/common_options.h"
#include "smoothrt/smoothrt.h"
#include "util/file_overlap.h"

namespace smoothrt::cli {

// A .json scene file, a bare mesh (the default scene; any mesh format), or
// nothing: the embedded demo scene (Scene::load). A scene file that takes
// long to parse shows a progress line on stderr when it is a terminal,
// unless `quiet`.
Scene load_scene(const std::string& input, bool quiet = false);

// Scene::files(), for check_outputs_distinct.
std::vector<NamedPath> scene_input_files(const Scene& scene);

// --width --height --spp --level --smoothing --normal-weighting --no-weld
// --keep-duplicates --bvh --geometry
struct SceneCliOptions {
  std::optional<std::uint32_t> width, height, spp, level;
  std::optional<std::string> smoothing;
  std::optional<std::string> geometry;
  std::string normal_weighting = "uniform";
  std::optional<std::string> bvh;
  bool no_weld = false;
  bool keep_duplicates = false;
  SharpEdgeCliOptions sharp;  // --crease-angle --no-smoothing-groups --normals
  RenderSettings settings() const;  // the public API's settings of these flags
};
void add_scene_options(CLI::App& cmd, SceneCliOptions& options);

}  // namespace smoothrt::cli
