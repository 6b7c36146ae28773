// The user-facing choices of how a mesh is smoothed (SPEC section 2).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "smoothrt/limits.h"  // kMaxLevel

namespace smoothrt {

enum class SmoothingMode { Flat, Bezier, Pn, Auto };
enum class NormalWeighting { Uniform, Area, Angle };

// The paper's tangent_scale: it balances the inward and outward deviation of
// the smoothed cube from the sphere (+-1.113 %, METHOD.md).
inline constexpr double kTangentScale = 0.3505466;

// The finest uniform tessellation level accepted anywhere (SPEC section 3).

// Which edges are sharp (SPEC section 8): each side of a sharp edge takes its
// normals from its own faces, and the edge's one curve follows the crease.
struct SharpEdgeOptions {
  std::optional<double> crease_angle_degrees;  // faces meeting at more than this: sharp
  bool smoothing_groups = true;                // honour OBJ `s` statements
};

struct SmoothOptions {
  SmoothingMode mode = SmoothingMode::Auto;
  NormalWeighting weighting = NormalWeighting::Uniform;
  double tangent_scale = kTangentScale;
  SharpEdgeOptions sharp;
};

// Normals handed to the tracer at each tessellated vertex: the paper's
// interpolated shading normals, or the true normal of the patch there.
enum class NormalsMode { Interpolated, Geometric };
std::optional<NormalsMode> parse_normals_mode(const std::string& name);
const char* to_string(NormalsMode mode);

// What the tracer intersects (SPEC section 8): the tessellated triangles, or
// the smooth patches themselves (issue 13). Flat smoothing is triangles either way.
enum class GeometryKind { Triangles, Patches };
std::optional<GeometryKind> parse_geometry_kind(const std::string& name);
const char* to_string(GeometryKind kind);

std::optional<SmoothingMode> parse_smoothing_mode(const std::string& name);
std::optional<NormalWeighting> parse_normal_weighting(const std::string& name);
const char* to_string(SmoothingMode mode);

}  // namespace smoothrt
