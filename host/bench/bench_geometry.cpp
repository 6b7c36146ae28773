#include "bench/bench_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace smoothrt::benchmarks {

DepthAgreement compare_depth(std::span<const gpu::PixelOut> a, std::span<const gpu::PixelOut> b) {
  DepthAgreement out;
  out.pixels = std::min(a.size(), b.size());
  std::vector<double> rel;
  for (std::size_t i = 0; i < out.pixels; ++i) {
    const bool hit_a = a[i].primid != gpu::kNoPrim, hit_b = b[i].primid != gpu::kNoPrim;
    if (hit_a == hit_b) ++out.hit_agree;
    if (!hit_a || !hit_b) continue;
    ++out.both_hit;
    const double da = a[i].depth, db = b[i].depth;
    rel.push_back(std::abs(da - db) / std::max(std::abs(db), 1e-30));
  }
  if (!rel.empty()) {
    std::sort(rel.begin(), rel.end());
    out.depth_rel_p99 = rel[std::min(rel.size() - 1, std::size_t(0.99 * double(rel.size())))];
    out.depth_rel_max = rel.back();
  }
  return out;
}

namespace {

void copy_camera(const gpu::FrameParams& from, gpu::FrameParams& to) {
  to.cam_eye = from.cam_eye;
  to.cam_forward = from.cam_forward;
  to.cam_right = from.cam_right;
  to.cam_up = from.cam_up;
  to.tan_half_vfov = from.tan_half_vfov;
  to.aspect = from.aspect;
}

}  // namespace

nlohmann::json compare_with_tessellation(
    const SceneDesc& desc, SceneOverrides overrides, const gpu::FrameParams& patch_frame,
    const TraceResult& patch_primary, std::size_t patch_device_bytes,
    const std::function<TraceResult(const PackedScene&)>& trace_primary, const LineSink& print) {
  nlohmann::json out = nlohmann::json::array();
  const double patch_mrays =
      patch_primary.trace_ms > 0 ? double(patch_primary.primary_rays) / patch_primary.trace_ms / 1e3
                                 : 0.0;
  overrides.geometry = GeometryKind::Triangles;
  overrides.primary_only = true;
  overrides.primary_normals = false;  // as the patches' primary figure (cmd_bench.cpp)
  for (const std::uint32_t level : {16u, 32u, 64u}) {
    overrides.level = level;
    SceneStats stats;
    PackedScene scene = build_scene(desc, overrides, stats);
    // The patches' camera exactly: auto-framing frames each kind's own
    // samples of the surface, which differ in the last digits.
    copy_camera(patch_frame, scene.frame);
    const TraceResult tri = trace_primary(scene);
    const double tri_mrays = tri.trace_ms > 0 ? double(tri.primary_rays) / tri.trace_ms / 1e3 : 0.0;
    const std::size_t tri_bytes = scene_device_bytes(scene);
    const DepthAgreement d = compare_depth(patch_primary.pixels, tri.pixels);
    const double agree = d.pixels > 0 ? double(d.hit_agree) / double(d.pixels) : 1.0;
    print_line(print, "  vs triangles at level %-3u %10zu tris  patches/tris: speed %.2fx  bytes 1/%.1f"
                "  hit agreement %.4f%%  depth rel p99 %.2e max %.2e",
                level, stats.triangles, tri_mrays > 0 ? patch_mrays / tri_mrays : 0.0,
                patch_device_bytes > 0 ? double(tri_bytes) / double(patch_device_bytes) : 0.0,
                100.0 * agree, d.depth_rel_p99, d.depth_rel_max);
    out.push_back({{"level", level},
                   {"triangles", stats.triangles},
                   {"device_bytes", tri_bytes},
                   {"primary_mrays_per_s", tri_mrays},
                   {"speed_ratio", tri_mrays > 0 ? patch_mrays / tri_mrays : 0.0},
                   {"bytes_ratio", tri_bytes > 0 ? double(patch_device_bytes) / double(tri_bytes)
                                                 : 0.0},
                   {"hit_agreement", agree},
                   {"both_hit", d.both_hit},
                   {"depth_rel_p99", d.depth_rel_p99},
                   {"depth_rel_max", d.depth_rel_max}});
  }
  return out;
}

}  // namespace smoothrt::benchmarks
