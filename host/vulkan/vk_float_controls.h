// Float controls (Vulkan 1.2, VK_KHR_shader_float_controls): what a device
// promises about 32-bit float rounding, denormals and signed zero / Inf /
// NaN, the execution modes trace.comp's SPIR-V then declares, and what that
// leaves of the promise that the GPU gives the CPU's bits.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vulkan/vk_common.h"

namespace smoothrt::vk {

// For 32-bit floats. Each mode is declared in the shader only where the
// device supports it (and, where its independence setting ties the widths
// together, supports it for 16 and 64 bits too).
struct FloatControls {
  bool round_to_nearest_even = false;  // RoundingModeRTE declared
  bool denorm_preserve = false;        // DenormPreserve declared
  bool signed_zero_inf_nan = false;    // SignedZeroInfNanPreserve declared
  // Why a mode the device has for fp32 is not declared; empty when it is.
  std::string rounding_note, denorm_note;
};

FloatControls float_controls_from(const VkPhysicalDeviceFloatControlsProperties& properties);
FloatControls query_float_controls(VkPhysicalDevice device);

// `spirv` with the capabilities and OpExecutionModes of `controls` added for
// every entry point (and OpExtension SPV_KHR_float_controls before SPIR-V
// 1.4). Throws std::invalid_argument on a module it cannot read.
std::vector<std::uint32_t> with_float_controls(std::span<const std::uint32_t> spirv,
                                               const FloatControls& controls);

// One line: what the device guarantees for the tracer's floats.
std::string describe(const FloatControls& controls);

// Reasons the GPU may not reproduce the CPU's bits on this device with these
// settings (nothing when it should): a mode the device cannot declare, or
// `--gpu-math native`.
std::vector<std::string> bit_identity_caveats(const FloatControls& controls, bool exact_math);

}  // namespace smoothrt::vk
