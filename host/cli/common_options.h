// Options that several subcommands share.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "smoothrt/smoothrt.h"

namespace smoothrt::cli {

// The AOVs by --aov's names (conform's choices; render's add "all").
inline const std::vector<std::string> kAovNames = {"color", "depth", "normal", "primid",
                                                    "objid"};

// --- sharp edges and normals (SPEC section 8), on every command that smooths ---
struct SharpEdgeCliOptions {
  std::optional<double> crease_angle;
  bool no_smoothing_groups = false;
  std::optional<std::string> normals;
};
void add_sharp_edge_options(CLI::App& cmd, SharpEdgeCliOptions& options);

struct SurfaceCliOptions {
  std::optional<std::uint32_t> level;
  std::optional<std::string> smoothing;
  std::string normal_weighting = "uniform";
  bool no_weld = false;
  bool keep_duplicates = false;
  SharpEdgeCliOptions sharp;

  // The public API's settings (tessellate, info).
  SmoothSettings settings() const;
};

void add_surface_options(CLI::App& cmd, SurfaceCliOptions& options);

// --gpu-math exact|native (render, bench, conform): whether the Vulkan kernel
// divides and takes square roots with its correctly rounded routines
// (default) or with the device's own operations.
struct GpuMathCliOption {
  std::string value = "exact";
};

void add_gpu_math_option(CLI::App& cmd, GpuMathCliOption& option);

// One line per tolerated problem of the input, on stderr.
void print_warnings(const std::string& input, const std::vector<std::string>& warnings);

}  // namespace smoothrt::cli
