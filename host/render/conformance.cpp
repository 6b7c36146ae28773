#include "render/conformance.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "image/image_io.h"

namespace smoothrt {
namespace {

int max_byte_difference(const gpu::PixelOut& a, const gpu::PixelOut& b) {
  int d = 0;
  for (int c = 0; c < 3; ++c)
    d = std::max(d, std::abs(int(linear_to_srgb8(a.color[c])) - int(linear_to_srgb8(b.color[c]))));
  return d;
}

}  // namespace

ConformanceReport compare_traces(const TraceResult& a, const TraceResult& b) {
  ConformanceReport r;
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) {
    r.pixels = std::max(a.pixels.size(), b.pixels.size());
    r.primid_mismatches = r.pixels;
    return r;
  }
  r.pixels = a.pixels.size();
  r.rays_a = a.rays;
  r.rays_b = b.rays;
  std::vector<int> diffs(a.pixels.size());
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const gpu::PixelOut& pa = a.pixels[i];
    const gpu::PixelOut& pb = b.pixels[i];
    if (std::memcmp(&pa, &pb, sizeof pa) != 0) ++r.bit_different;
    if (pa.primid != pb.primid) ++r.primid_mismatches;
    if (pa.objid != pb.objid) ++r.objid_mismatches;
    diffs[i] = max_byte_difference(pa, pb);
    r.max_color_diff = std::max(r.max_color_diff, diffs[i]);
    if (diffs[i] > kColorByteTolerance) ++r.over_tolerance;
    if (pa.primid != gpu::kNoPrim && pb.primid != gpu::kNoPrim) {
      const double scale = std::max(std::abs(double(pb.depth)), 1e-30);
      r.max_depth_rel_diff =
          std::max(r.max_depth_rel_diff, std::abs(double(pa.depth) - double(pb.depth)) / scale);
      for (int c = 0; c < 3; ++c)
        r.max_normal_diff =
            std::max(r.max_normal_diff, std::abs(double(pa.normal[c]) - double(pb.normal[c])));
    }
  }
  if (!diffs.empty()) {
    std::sort(diffs.begin(), diffs.end());
    const std::size_t at = std::min(diffs.size() - 1, std::size_t(std::ceil(0.999 * diffs.size())) - 1);
    r.p999_color_diff = diffs[at];
  }
  return r;
}

bool conforms(const ConformanceReport& r, const ConformanceCriteria& c) {
  return r.rays_a == r.rays_b && (!c.primid || r.primid_mismatches == 0) &&
         (!c.objid || r.objid_mismatches == 0) &&
         (!c.color || double(r.over_tolerance) <= kMaxOverToleranceFraction * double(r.pixels)) &&
         (!c.depth || r.max_depth_rel_diff == 0.0) && (!c.normal || r.max_normal_diff == 0.0);
}

std::vector<std::uint8_t> diff_image(const TraceResult& a, const TraceResult& b) {
  std::vector<std::uint8_t> rgb(a.pixels.size() * 3, 0);
  if (a.pixels.size() != b.pixels.size()) return rgb;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    rgb[3 * i] = std::uint8_t(std::min(255, max_byte_difference(a.pixels[i], b.pixels[i]) * 32));
    const bool ids = a.pixels[i].primid != b.pixels[i].primid ||
                     a.pixels[i].objid != b.pixels[i].objid;
    rgb[3 * i + 1] = ids ? 255 : 0;
    const bool bits = std::memcmp(&a.pixels[i], &b.pixels[i], sizeof a.pixels[i]) != 0;
    rgb[3 * i + 2] = bits ? 96 : 0;  // any difference at all, even below one colour level
  }
  return rgb;
}

}  // namespace smoothrt
