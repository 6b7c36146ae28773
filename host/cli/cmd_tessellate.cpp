// smoothrt tessellate MESH.obj -o OUT.obj [--level L] [--smoothing MODE],
// through the public API (smoothrt::smooth_file, smoothrt::write_obj).
#include <cctype>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/progress.h"
#include "smoothrt/smoothrt.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/file_overlap.h"
#include "util/output_target.h"

namespace smoothrt::cli {

namespace {

// The sharp-edge and normal choices that differ from the defaults, for the
// output's comment line.
std::string sharp_edge_comment(const SmoothSettings& s) {
  std::string out;
  if (s.crease_angle) out += " --crease-angle " + std::to_string(*s.crease_angle);
  if (!s.smoothing_groups) out += " --no-smoothing-groups";
  if (s.normals == "geometric") out += " --normals geometric";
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
    auto extension = [](const std::string& path) {
      std::string ext = std::filesystem::path(path).extension().string();
      for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
      return ext;
    };
    // The mesh and, for a glTF, the buffers it reads (its default scene
    // names them; loading it reads nothing yet).
    std::vector<NamedPath> inputs{{"the input", args->input}};
    if (const std::string ext = extension(args->input); ext == ".gltf" || ext == ".glb") {
      inputs.clear();
      for (Scene::File& f : Scene::load(args->input).files())
        inputs.push_back({std::move(f.role), std::move(f.path)});
    }
    check_outputs_distinct(inputs, {{"-o", args->output}});
    // OBJ text under an image's name would be garbage to whatever opens it
    // next; a device or FIFO (/dev/stdout) has no name to go by.
    if (!resolve_output_target(args->output).special && extension(args->output) != ".obj")
      throw InputError(args->output, 0, "tessellate writes OBJ text: name the output .obj");
    SmoothSettings settings = args->surface.settings();
    settings.normal_indices = true;  // OBJ's f v//n: positions stay shared along sharp edges
    ProgressBar bar("tessellate", args->quiet);
    if (bar.enabled()) settings.stage = [&bar](const std::string& label) { bar.stage(label); };
    const SmoothMesh mesh = smooth_file(args->input, settings);
    bar.stage("writing " + args->output);
    const std::string comment = "smoothrt " + std::string(version()) + " tessellate " +
                                args->input + " --smoothing " + settings.smoothing +
                                " --level " + std::to_string(settings.level) +
                                sharp_edge_comment(settings);
    write_obj(mesh, args->output, comment);
    bar.clear();
    if (!args->quiet) {
      const SmoothReport& r = mesh.report;
      print_warnings(args->input, r.warnings);
      std::cerr << args->input << ": " << r.input_faces << " faces (" << r.triangles
                << " triangles, " << r.quads << " quads, " << r.ngons << " n-gons) -> "
                << mesh.triangles.size() / 3 << " triangles, " << mesh.positions.size() / 3
                << " vertices, level " << settings.level << ", " << settings.smoothing
                << "; wrote " << args->output << " (" << r.smooth_ms + r.tessellate_ms
                << " ms)\n";
    }
  });
}

}  // namespace smoothrt::cli
