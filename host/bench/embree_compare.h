// The optional Embree comparison of `smoothrt bench` (CMake option
// SMOOTHRT_EMBREE): Embree traces exactly our triangles and our primary rays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/bench_text.h"
#include "render/packed_scene.h"

namespace smoothrt::benchmarks {

struct EmbreeFigures {
  std::string isa = "default";    // SMOOTHRT_EMBREE_ISA, where set
  double build_ms = 0.0;          // rtcCommitScene over the same triangles
  double trace_ms = 0.0;          // rtcIntersect1 on every primary ray, same threads
  double mrays_per_s = 0.0;
  // Embree's depth render: per pixel the kernel's camera_ray, rtcIntersect1,
  // depth and ids written; the same work as our kModeDepthIds render.
  double render_ms = 0.0;
  double render_mrays_per_s = 0.0;
  double hit_agreement = 0.0;     // fraction of rays whose hit triangle (or miss) matches ours
  // Our kernel's trace_closest on the same rays, threads and batches.
  double our_kernel_trace_ms = 0.0;
  double our_kernel_mrays_per_s = 0.0;

  // Embree's own builder (rtcBuildBVH) against ours on the same triangle
  // boxes, binary nodes, leaves of at most 4, Ct = Ci = 1; both trees judged
  // by sah_cost(). Times are the build alone, best of `repeat`.
  unsigned builder_threads = 0;      // threads both builders got (Embree's device, ours)
  double our_sah = 0.0;              // build_bvh with the default options (any thread count)
  double our_build_ms = 0.0;         // build_bvh on builder_threads threads
  double our_build_ms_1thread = 0.0; // build_bvh on one thread
  double embree_builder_sah = 0.0;   // RTC_BUILD_QUALITY_MEDIUM: binned SAH, as rtcCommitScene
  double embree_builder_ms = 0.0;
  std::size_t embree_builder_nodes = 0;
  double embree_builder_high_sah = 0.0;  // HIGH with spatial splits (references copied)
  double embree_builder_high_ms = 0.0;
  double embree_builder_high_refs_per_prim = 0.0;
  // The 4-wide trees: Embree's rtcBuildBVH with branching factor 4 (MEDIUM)
  // and ours, build_bvh collapsed by collapse_bvh; sah_cost(WideTree) for both.
  double embree_bvh4_sah = 0.0;
  double our_wide_sah = 0.0;
};

// Builds an Embree scene from scene.tri_geom, traces one ray per pixel
// through the pixel centre (sample 0, the kernel's own camera_ray) on
// `threads` threads (0 = all cores), best of `repeat`: once on precomputed
// rays beside our kernel, once as a depth render.
// Fills in the builder fields too (add_embree_builder_figures).
EmbreeFigures run_embree_comparison(const PackedScene& scene, unsigned threads, unsigned repeat);

// The builder half (embree_builder.cpp): rtcBuildBVH at MEDIUM and HIGH and
// our build_bvh over scene.tri_geom's boxes. Throws RuntimeError when Embree
// fails or its tree does not hold every primitive (exactly once for MEDIUM).
void add_embree_builder_figures(const PackedScene& scene, unsigned threads, unsigned repeat,
                                EmbreeFigures& figures);

// Prints the `embree` lines of `smoothrt bench` (under the CPU line) to `print` and
// adds the figures and ratios to that run's JSON; `our_bvh_ms` is the whole
// BVH stage, `our_render_rate` the primary render's Mrays/s.
void report_embree_figures(const EmbreeFigures& e, double our_bvh_ms, double our_render_rate,
                           nlohmann::json& j, const LineSink& print);

}  // namespace smoothrt::benchmarks
