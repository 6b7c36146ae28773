// smoothrt info MESH [--json] [--level L] [--smoothing MODE]
#include <iostream>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt::cli {

void add_info_command(CLI::App& app) {
  struct Args {
    std::string input;
    SurfaceCliOptions surface;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "describe a mesh: vertices, faces by kind, edges, sharpness tags, bounding box, "
      "and the triangles and memory each tessellation level would need");
  cmd->add_option("MESH", args->input,
                  "input mesh (.obj, .ply, .stl, .off, .gltf, .glb, .fbx, .dae)")
      ->required();
  add_surface_options(*cmd, args->surface);
  cmd->add_flag("--json", args->json, "print the figures as one JSON object");
  cmd->callback([args] {
    std::cout << describe_mesh(args->input, args->surface.settings(), args->json);
  });
}

}  // namespace smoothrt::cli
