// smoothrt tessellate MESH.obj -o OUT.obj [--level L] [--smoothing MODE]
#include <iostream>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/progress.h"
#include "tessellate/obj_writer.h"
#include "tessellate/surface_pipeline.h"
#include "util/atomic_file.h"
#include "util/file_overlap.h"

namespace smoothrt::cli {

namespace {

// The sharp-edge and normal choices that differ from the defaults, for the
// output's comment line.
std::string sharp_edge_comment(const SurfaceOptions& o) {
  std::string out;
  if (o.smooth.sharp.crease_angle_degrees)
    out += " --crease-angle " + std::to_string(*o.smooth.sharp.crease_angle_degrees);
  if (!o.smooth.sharp.smoothing_groups) out += " --no-smoothing-groups";
  if (o.normals == NormalsMode::Geometric) out += " --normals geometric";
  return out;
}

}  // namespace

void add_tessellate_command(CLI::App& app) {
  struct Args {
    std::string input, output;
    SurfaceCliOptions surface;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "tessellate", "write the smoothed, uniformly tessellated triangle mesh as OBJ with normals");
  cmd->add_option("MESH", args->input, "input mesh (.obj, .ply, .stl, .off, .gltf, .glb, .fbx, .dae)")
      ->required();
  cmd->add_option("-o,--output", args->output, "output OBJ file")->required();
  add_surface_options(*cmd, args->surface);
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args] {
    check_output_path(args->output);
    check_outputs_distinct({{"the input", args->input}}, {{"-o", args->output}});
    SurfaceOptions options = args->surface.resolve(std::nullopt, std::nullopt);
    ProgressBar bar("tessellate", args->quiet);
    if (bar.enabled()) options.stage = [&bar](const std::string& label) { bar.stage(label); };
    SurfaceResult result = build_surface_from_file(args->input, options);
    bar.stage("writing " + args->output);
    const std::string comment = "smoothrt " SMOOTHRT_VERSION " tessellate " + args->input +
                                " --smoothing " + to_string(options.smooth.mode) +
                                " --level " + std::to_string(options.level) +
                                sharp_edge_comment(options);
    write_file_atomically(args->output, format_obj(result.mesh, comment));
    bar.clear();
    if (!args->quiet) {
      print_warnings(args->input, result.diagnostics);
      const auto& d = result.diagnostics;
      std::cerr << args->input << ": " << result.input_faces << " faces (" << d.triangles
                << " triangles, " << d.quads << " quads, " << d.ngons << " n-gons) -> "
                << result.mesh.triangles.size() << " triangles, "
                << result.mesh.positions.size() << " vertices, level " << options.level << ", "
                << to_string(options.smooth.mode) << "; wrote " << args->output << " ("
                << result.timings.smooth_ms + result.timings.tessellate_ms << " ms)\n";
    }
  });
}

}  // namespace smoothrt::cli
