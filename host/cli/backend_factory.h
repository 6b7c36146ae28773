// --backend auto|vulkan|cpu and --device, resolved to a backend.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "render/trace_backend.h"

namespace smoothrt::cli {

// `auto`: the best Vulkan device, else the CPU reference with a one-line
// notice on stderr. `vulkan`: Vulkan or a RuntimeError (exit 1).
std::unique_ptr<TraceBackend> create_backend(const std::string& name,
                                             std::optional<std::uint32_t> device, bool quiet);

// Whether this build has the Vulkan backend at all.
bool vulkan_compiled_in();

}  // namespace smoothrt::cli
