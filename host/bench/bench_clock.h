// Milliseconds on the steady clock, the one timer of `smoothrt bench`'s
// figures (ours and Embree's alike).
#pragma once

#include <chrono>

namespace smoothrt::benchmarks {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace smoothrt::benchmarks
