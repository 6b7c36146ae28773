// --backend auto|vulkan|cpu and --device, resolved to a backend.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "render/trace_backend.h"
#include "scene/scene_size_estimate.h"

namespace smoothrt {

// `auto`: the best Vulkan device, else the CPU reference with a one-line
// notice on stderr. `vulkan`: Vulkan or a RuntimeError (exit 1).
// `exact_gpu_math`: VulkanBackendOptions::exact_math (--gpu-math).
std::unique_ptr<TraceBackend> create_backend(const std::string& name,
                                             std::optional<std::uint32_t> device, bool quiet,
                                             bool exact_gpu_math = true);

// The check build_scene makes before tessellating (SceneOverrides::check_size):
// a scene whose buffers (estimate_scene_bytes) would not fit `backend` is
// refused before the work. With `fall_back_to_cpu` (--backend auto) `backend`
// becomes the CPU reference, with a one-line notice unless `quiet`; otherwise
// it is a RuntimeError (exit 1) with the estimate and the device's limit.
std::function<void(const SceneCounts&)> scene_size_check(std::unique_ptr<TraceBackend>& backend,
                                                         bool fall_back_to_cpu, bool quiet);

// Whether this build has the Vulkan backend at all.
bool vulkan_compiled_in();

}  // namespace smoothrt
