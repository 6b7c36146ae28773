// `bench --geometry patches`: the same scene tessellated at levels 16, 32
// and 64 beside it (issue 13's targets): speed and device bytes against each,
// and how closely the patches' depth image matches the tessellated one.
#pragma once

#include <functional>
#include <span>

#include <nlohmann/json.hpp>

#include "bench/bench_text.h"
#include "render/trace_backend.h"
#include "scene/scene_builder.h"
#include "scene/scene_desc.h"

namespace smoothrt::benchmarks {

// Primary-ray (AOV) images of one scene compared pixel by pixel.
struct DepthAgreement {
  std::size_t pixels = 0, both_hit = 0, hit_agree = 0;
  double depth_rel_p99 = 0.0, depth_rel_max = 0.0;  // over the pixels both hit
};
DepthAgreement compare_depth(std::span<const gpu::PixelOut> a, std::span<const gpu::PixelOut> b);

// Builds and traces `desc` as triangles at each level (the rest of
// `overrides` as given) with `trace_primary`, compares with the patches'
// primary trace, prints a line per level to `print` and returns them as JSON.
// The triangle scenes are traced with the patches' camera (`patch_frame`).
nlohmann::json compare_with_tessellation(
    const SceneDesc& desc, SceneOverrides overrides, const gpu::FrameParams& patch_frame,
    const TraceResult& patch_primary, std::size_t patch_device_bytes,
    const std::function<TraceResult(const PackedScene&)>& trace_primary, const LineSink& print);

}  // namespace smoothrt::benchmarks
