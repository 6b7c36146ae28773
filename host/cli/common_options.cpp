#include "cli/common_options.h"

#include <iostream>

namespace smoothrt::cli {

void add_sharp_edge_options(CLI::App& cmd, SharpEdgeCliOptions& o) {
  cmd.add_option("--crease-angle", o.crease_angle,
                 "make edges sharp where their faces meet at more than DEG degrees "
                 "(default: none; OBJ smoothing groups and crease tags still apply)")
      ->check(CLI::Range(0.0, 180.0));
  cmd.add_flag("--no-smoothing-groups", o.no_smoothing_groups,
               "ignore the OBJ's smoothing groups ('s' statements)");
  cmd.add_option("--normals", o.normals,
                 "interpolated (the paper's shading normals, default) | geometric (the "
                 "patches' true normals)")
      ->check(CLI::IsMember({"interpolated", "geometric"}));
}

void add_surface_options(CLI::App& cmd, SurfaceCliOptions& o) {
  cmd.add_option("--level", o.level, "uniform tessellation level L (1-256; default 8)");
  cmd.add_option("--smoothing", o.smoothing, "flat | bezier | pn | auto (default auto)")
      ->check(CLI::IsMember({"flat", "bezier", "pn", "auto"}));
  cmd.add_option("--normal-weighting", o.normal_weighting,
                 "blended vertex normal weights: uniform (the paper's) | area | angle")
      ->check(CLI::IsMember({"uniform", "area", "angle"}));
  cmd.add_flag("--no-weld", o.no_weld, "keep vertices at equal positions apart");
  cmd.add_flag("--keep-duplicates", o.keep_duplicates,
               "keep faces with the same corners as an earlier face (dropped by default)");
  add_sharp_edge_options(cmd, o.sharp);
}

SmoothSettings SurfaceCliOptions::settings() const {
  SmoothSettings out;
  if (level) out.level = *level;
  if (smoothing) out.smoothing = *smoothing;
  out.normal_weighting = normal_weighting;
  out.crease_angle = sharp.crease_angle;
  out.smoothing_groups = !sharp.no_smoothing_groups;
  if (sharp.normals) out.normals = *sharp.normals;
  out.weld = !no_weld;
  out.keep_duplicates = keep_duplicates;
  return out;
}

void add_gpu_math_option(CLI::App& cmd, GpuMathCliOption& option) {
  cmd.add_option("--gpu-math", option.value,
                 "Vulkan division and square root: exact (correctly rounded, the CPU's bits on "
                 "every device; default) | native (the device's own, faster, Vulkan allows 2.5 ulp)")
      ->check(CLI::IsMember({"exact", "native"}));
}

void print_warnings(const std::string& input, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    std::cerr << "smoothrt: warning: " << input << ": " << w << "\n";
}

}  // namespace smoothrt::cli
