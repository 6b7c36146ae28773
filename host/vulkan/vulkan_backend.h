// The Vulkan compute backend: shaders/trace.comp (the shared kernel compiled
// to SPIR-V at build time) dispatched in tiles on one physical device.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/trace_backend.h"
#include "util/errors.h"

namespace smoothrt {

// No Vulkan loader, no instance, or no usable device. Distinct from other
// RuntimeErrors so that `--backend auto` can fall back to the CPU reference.
class VulkanUnavailable : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

struct VulkanDeviceInfo {
  std::uint32_t index = 0;      // position in vkEnumeratePhysicalDevices: what --device takes
  std::string name;             // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string type;             // discrete | integrated | virtual | cpu | other
  std::string driver;           // driver name and info, e.g. "llvmpipe, Mesa 22.3.6 (LLVM 15.0.6)"
  std::string api_version;      // e.g. "1.3.230"
  bool has_compute = false;     // has a queue family with compute
  std::string unusable_reason;  // why the tracer cannot run on it; empty when it can
  // What the device guarantees for 32-bit floats (float controls), one line,
  // and why it cannot promise the CPU's bits with exact kernel math (none: it can).
  std::string float_controls;
  std::vector<std::string> bit_identity_caveats;
};

// Every physical device, in the loader's order. Creates (and destroys) its own
// instance on each call. Throws VulkanUnavailable without a loader or instance.
std::vector<VulkanDeviceInfo> enumerate_vulkan_devices();

// The device `auto` picks: discrete > integrated > virtual > cpu > other, the
// lowest index among equals, skipping devices without compute or otherwise
// unusable. std::nullopt when none qualifies.
std::optional<std::uint32_t> pick_best_device(const std::vector<VulkanDeviceInfo>& devices);

// Knobs for tests and experiments; the defaults are what the CLI uses.
struct VulkanBackendOptions {
  // log2 of the elements per buffer chunk of nodes / tri_geom / tri_shade.
  // Default: the largest that keeps a chunk within maxTexelBufferElements, or
  // the environment variable SMOOTHRT_VK_CHUNK_SHIFT when set.
  std::optional<std::uint32_t> chunk_shift;
  // Tests only: the early size check (scene_bytes_limit) takes the device-local
  // heap to hold at most this many bytes, so that a small scene stands for one
  // too big. Default: the environment variable SMOOTHRT_VK_HEAP_LIMIT when set.
  std::optional<std::uint64_t> heap_limit;
  std::uint32_t tile_size = 256;          // pixels per dispatch side
  std::uint32_t max_tiles_per_batch = 8;  // dispatches per submission (one fence each)
  // `--gpu-math exact` (default): division and square root correctly rounded
  // by shaders/kernel/exact_math.glsl; false: the device's own operations.
  bool exact_math = true;
  // Tests only: the device's own division and square root made off by up to
  // this many ulp, a stand-in for a device at Vulkan's minimum precision.
  // Default: the environment variable SMOOTHRT_VK_IMPRECISE when set, else 0.
  std::optional<std::uint32_t> imprecise_ulps;
};

// A backend on device `device_index`, or on pick_best_device's choice.
// Its trace() gives the CPU reference's bytes for the same PackedScene;
// TraceOptions::threads and tile_size are the CPU's, the Vulkan tiling is
// VulkanBackendOptions'. trace_ms excludes uploads and the shader compiles
// (each pipeline variant is made, with a warm-up dispatch, when a trace
// first needs it; its time counts in upload_ms).
// Throws VulkanUnavailable (no loader, no driver, no usable device),
// InputError (index out of range), RuntimeError (the chosen device cannot
// run the tracer, or device creation failed; a pipeline the driver fails to
// make is reported by the first trace() that needs it).
std::unique_ptr<TraceBackend> create_vulkan_backend(std::optional<std::uint32_t> device_index,
                                                    const VulkanBackendOptions& options = {});

// What a Vulkan backend promises about its floats: its device's float
// controls (VulkanDeviceInfo::float_controls) and why it may not give the CPU
// reference's bits: the device's caveats, plus `--gpu-math native` and
// SMOOTHRT_VK_IMPRECISE when in effect. Nothing for another backend.
struct VulkanMathReport {
  std::string float_controls;
  std::vector<std::string> bit_identity_caveats;
};
std::optional<VulkanMathReport> vulkan_math_report(const TraceBackend& backend);

// SMOOTHRT_VALIDATION=1 enables VK_LAYER_KHRONOS_validation on every instance
// created afterwards; its warnings and errors go to stderr and are counted here.
bool vulkan_validation_requested();
std::uint64_t vulkan_validation_message_count();

}  // namespace smoothrt
