// The user-facing choices of how a mesh is smoothed (SPEC section 2).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace smoothrt {

enum class SmoothingMode { Flat, Bezier, Pn, Auto };
enum class NormalWeighting { Uniform, Area, Angle };

// The paper's tangent_scale: it balances the inward and outward deviation of
// the smoothed cube from the sphere (+-1.113 %, METHOD.md).
inline constexpr double kTangentScale = 0.3505466;

// The finest uniform tessellation level accepted anywhere (SPEC section 3).
inline constexpr std::uint32_t kMaxLevel = 256;

struct SmoothOptions {
  SmoothingMode mode = SmoothingMode::Auto;
  NormalWeighting weighting = NormalWeighting::Uniform;
  double tangent_scale = kTangentScale;
};

std::optional<SmoothingMode> parse_smoothing_mode(const std::string& name);
std::optional<NormalWeighting> parse_normal_weighting(const std::string& name);
const char* to_string(SmoothingMode mode);

}  // namespace smoothrt
