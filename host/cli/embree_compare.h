// The optional Embree comparison of `smoothrt bench` (CMake option
// SMOOTHRT_EMBREE): Embree traces exactly our triangles and our primary rays.
#pragma once

#include <cstdint>

#include "render/packed_scene.h"

namespace smoothrt::cli {

struct EmbreeFigures {
  double build_ms = 0.0;          // rtcCommitScene over the same triangles
  double trace_ms = 0.0;          // rtcIntersect1 on every primary ray, same threads
  double mrays_per_s = 0.0;
  double hit_agreement = 0.0;     // fraction of rays whose hit triangle (or miss) matches ours
};

// Builds an Embree scene from scene.tri_geom, traces one ray per pixel
// through the pixel centre (sample 0, the kernel's own camera_ray) on
// `threads` threads (0 = all cores), best of `repeat`.
EmbreeFigures run_embree_comparison(const PackedScene& scene, unsigned threads, unsigned repeat);

}  // namespace smoothrt::cli
