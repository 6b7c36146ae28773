#include "smooth/smoothing_options.h"

namespace smoothrt {

std::optional<SmoothingMode> parse_smoothing_mode(const std::string& name) {
  if (name == "flat") return SmoothingMode::Flat;
  if (name == "bezier") return SmoothingMode::Bezier;
  if (name == "pn") return SmoothingMode::Pn;
  if (name == "auto") return SmoothingMode::Auto;
  return std::nullopt;
}

std::optional<NormalWeighting> parse_normal_weighting(const std::string& name) {
  if (name == "uniform") return NormalWeighting::Uniform;
  if (name == "area") return NormalWeighting::Area;
  if (name == "angle") return NormalWeighting::Angle;
  return std::nullopt;
}

std::optional<NormalsMode> parse_normals_mode(const std::string& name) {
  if (name == "interpolated") return NormalsMode::Interpolated;
  if (name == "geometric") return NormalsMode::Geometric;
  return std::nullopt;
}

std::optional<GeometryKind> parse_geometry_kind(const std::string& name) {
  if (name == "triangles") return GeometryKind::Triangles;
  if (name == "patches") return GeometryKind::Patches;
  return std::nullopt;
}

const char* to_string(GeometryKind kind) {
  return kind == GeometryKind::Patches ? "patches" : "triangles";
}

const char* to_string(NormalsMode mode) {
  return mode == NormalsMode::Geometric ? "geometric" : "interpolated";
}

const char* to_string(SmoothingMode mode) {
  switch (mode) {
    case SmoothingMode::Flat: return "flat";
    case SmoothingMode::Bezier: return "bezier";
    case SmoothingMode::Pn: return "pn";
    case SmoothingMode::Auto: return "auto";
  }
  return "auto";
}

}  // namespace smoothrt
