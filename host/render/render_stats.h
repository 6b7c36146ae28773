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

// Peak resident memory of this process, in MiB: since the last successful
// reset_peak_rss(), else since it started. Linux's VmHWM (/proc/self/status),
// else getrusage's ru_maxrss.
double peak_rss_mb();

// Restarts the peak at the current resident size by writing 5 to
// /proc/self/clear_refs (Linux 4.0+); false where that is not possible, and
// the peak then stays the process's.
bool reset_peak_rss();

}  // namespace smoothrt
