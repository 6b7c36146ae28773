// The CPU reference: the kernel compiled as C++, run over tiles on threads.
#pragma once

#include "render/trace_backend.h"

namespace smoothrt {

// What --threads means to the CPU backend: `requested`, or every core for 0.
unsigned cpu_threads(unsigned requested);

class CpuBackend final : public TraceBackend {
 public:
  std::string name() const override { return "cpu"; }
  std::string device_name() const override;
  TraceResult trace(const PackedScene& scene, const TraceOptions& options) override;
};

}  // namespace smoothrt
