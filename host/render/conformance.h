// Comparing two traces of the same scene pixel by pixel (SPEC section 6).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/trace_backend.h"

namespace smoothrt {

// The README's tolerance: the goal is bit-identical output. A pixel is "over
// tolerance" when any of its colour bytes differs by more than
// kColorByteTolerance. The verdict is conforms() below.
inline constexpr int kColorByteTolerance = 0;
inline constexpr double kMaxOverToleranceFraction = 1e-4;

struct ConformanceReport {
  std::uint64_t pixels = 0;
  std::uint64_t primid_mismatches = 0;
  std::uint64_t objid_mismatches = 0;
  std::uint64_t rays_a = 0, rays_b = 0;  // every ray each backend traced
  int max_color_diff = 0;             // 0-255
  double p999_color_diff = 0.0;       // 99.9th percentile of the per-pixel max byte difference
  std::uint64_t over_tolerance = 0;   // pixels whose colour differs by more than the tolerance
  double max_depth_rel_diff = 0.0;    // over pixels both hit
  double max_normal_diff = 0.0;       // largest component difference
  std::uint64_t bit_different = 0;    // pixels whose PixelOut bytes differ at all
};

// Which AOVs decide the verdict (`conform --aov`); all of them by default.
struct ConformanceCriteria {
  bool color = true, depth = true, normal = true, primid = true, objid = true;
};

// Passes when both traced the same number of rays and, for each AOV asked
// for: no primid or objid differs; at most kMaxOverToleranceFraction of the
// pixels are over the colour tolerance; depth and normal do not differ at
// all. (A backend that silently stops work early traces fewer rays.)
bool conforms(const ConformanceReport& report, const ConformanceCriteria& criteria = {});

// `a` is the device under test, `b` the CPU reference.
ConformanceReport compare_traces(const TraceResult& a, const TraceResult& b);

// 8-bit RGB: each pixel's largest byte difference times 32, in red (colour),
// plus full green where the primid differs. One level of difference shows.
std::vector<std::uint8_t> diff_image(const TraceResult& a, const TraceResult& b);

}  // namespace smoothrt
