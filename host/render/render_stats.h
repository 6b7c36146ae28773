// The stats JSON of SPEC section 7.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "render/trace_backend.h"
#include "scene/scene_builder.h"

namespace smoothrt {

struct RenderTimes {
  double total_ms = 0.0;
};

nlohmann::json make_stats_json(const std::string& backend, const std::string& device,
                               const PackedScene& scene, const SceneStats& stats,
                               const TraceResult& trace, double total_ms);

// Peak resident memory of this process so far, in MiB.
double peak_rss_mb();

}  // namespace smoothrt
