// How long-running steps (load, smooth, tessellate, BVH) announce themselves,
// so the CLI can show what it is doing on a terminal (SPEC section 1).
#pragma once

#include <functional>
#include <string>

namespace smoothrt {

// Called with a short label ("bunny.obj: smoothing") as each stage begins;
// empty: nobody is listening.
using StageCallback = std::function<void(const std::string& label)>;

inline void report_stage(const StageCallback& stage, const std::string& label) {
  if (stage) stage(label);
}

}  // namespace smoothrt
