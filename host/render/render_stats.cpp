#include "render/render_stats.h"

#include <sys/resource.h>

#include <fstream>
#include <sstream>

namespace smoothrt {

double peak_rss_mb() {
  // VmHWM follows clear_refs' reset; ru_maxrss does not.
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    double kib = 0.0;
    if (fields >> kib) return kib / 1024.0;
  }
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

bool reset_peak_rss() {
  std::ofstream clear_refs("/proc/self/clear_refs");
  clear_refs << "5";  // 5: reset the peak resident set size (proc(5))
  clear_refs.flush();
  return bool(clear_refs);
}

nlohmann::json make_stats_json(const std::string& backend, const std::string& device,
                               const PackedScene& scene, const SceneStats& stats,
                               const TraceResult& trace, double total_ms) {
  nlohmann::json j;
  j["backend"] = backend;
  j["device"] = device;
  j["input_faces"] = stats.input_faces;
  j["duplicate_faces_dropped"] = stats.duplicate_faces_dropped;
  j["triangles"] = stats.triangles;
  j["geometry"] = to_string(stats.geometry);
  j["patches"] = stats.patches;
  j["sub_patches"] = stats.sub_patches;
  j["device_bytes"] = scene_device_bytes(scene);
  j["bvh_nodes"] = stats.bvh_nodes;
  j["sah_cost"] = stats.sah_cost;
  j["width"] = scene.frame.width;
  j["height"] = scene.frame.height;
  j["spp"] = scene.frame.spp;
  j["rays"] = trace.rays;
  j["primary_rays"] = trace.primary_rays;
  j["load_ms"] = stats.load_ms;
  j["smooth_ms"] = stats.smooth_ms;
  j["tessellate_ms"] = stats.tessellate_ms;
  j["bvh_build_ms"] = stats.bvh_build_ms;
  j["upload_ms"] = trace.upload_ms;
  j["trace_ms"] = trace.trace_ms;
  j["total_ms"] = total_ms;
  j["mrays_per_s"] = trace.trace_ms > 0.0 ? double(trace.rays) / trace.trace_ms / 1000.0 : 0.0;
  j["peak_rss_mb"] = peak_rss_mb();
  const std::size_t device_bytes = scene.nodes.size() * sizeof(gpu::WideNode) +
                                   scene.tri_geom.size() * sizeof(gpu::TriGeom) +
                                   scene.tri_shade.size() * sizeof(gpu::TriShade);
  j["device_bytes_per_triangle"] =
      stats.triangles > 0 ? double(device_bytes) / double(stats.triangles) : 0.0;
  return j;
}

}  // namespace smoothrt
