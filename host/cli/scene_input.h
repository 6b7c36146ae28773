// What `render`, `conform` and `bench` accept as INPUT, and the options they share.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/common_options.h"
#include "scene/scene_builder.h"
#include "scene/scene_desc.h"
#include "smoothrt/smoothrt.h"
#include "util/file_overlap.h"

namespace smoothrt::cli {

// A .json scene file, a bare mesh (the default scene; any format of
// mesh/mesh_import.h), or nothing: the
// embedded demo scene. A scene file that takes long to parse shows a progress
// line on stderr when it is a terminal, unless `quiet`.
SceneDesc load_scene_input(const std::string& input, bool quiet = false);
// The same as the public API's Scene.
Scene load_scene(const std::string& input, bool quiet = false);

// The files a render of `desc` reads: INPUT itself and every mesh its
// objects name (the demo's embedded mesh is no file), for
// check_outputs_distinct.
std::vector<NamedPath> scene_input_files(const std::string& input, const SceneDesc& desc);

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
  SceneOverrides overrides(bool primary_only) const;
  RenderSettings settings() const;  // the same for the public API (conform)
};
void add_scene_options(CLI::App& cmd, SceneCliOptions& options);

}  // namespace smoothrt::cli
