// Options that several subcommands share.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mesh/poly_mesh.h"
#include "scene/scene_builder.h"
#include "smoothrt/smoothrt.h"
#include "tessellate/surface_pipeline.h"

namespace smoothrt::cli {

// --- sharp edges and normals (SPEC section 8), on every command that smooths ---
struct SharpEdgeCliOptions {
  std::optional<double> crease_angle;
  bool no_smoothing_groups = false;
  std::optional<std::string> normals;
  void apply(SurfaceOptions& out) const;   // tessellate
  void apply(SceneOverrides& out) const;   // render, bench, conform
};
void add_sharp_edge_options(CLI::App& cmd, SharpEdgeCliOptions& options);

struct SurfaceCliOptions {
  std::optional<std::uint32_t> level;
  std::optional<std::string> smoothing;
  std::string normal_weighting = "uniform";
  bool no_weld = false;
  bool keep_duplicates = false;
  SharpEdgeCliOptions sharp;

  // The public API's settings (tessellate).
  SmoothSettings settings() const;
  // Command line first, then the scene's values, then the defaults.
  SurfaceOptions resolve(std::optional<SmoothingMode> scene_mode,
                         std::optional<std::uint32_t> scene_level) const;
};

void add_surface_options(CLI::App& cmd, SurfaceCliOptions& options);

// --gpu-math exact|native (render, bench, conform): whether the Vulkan kernel
// divides and takes square roots with its correctly rounded routines
// (default) or with the device's own operations.
struct GpuMathCliOption {
  std::string value = "exact";
  bool exact() const { return value == "exact"; }
};

void add_gpu_math_option(CLI::App& cmd, GpuMathCliOption& option);

// One line per tolerated problem of the input, on stderr.
void print_warnings(const std::string& input, const std::vector<std::string>& warnings);

}  // namespace smoothrt::cli
