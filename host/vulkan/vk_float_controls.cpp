#include "vulkan/vk_float_controls.h"

#include <cstring>
#include <stdexcept>

namespace smoothrt::vk {
namespace {

// SPIR-V numbers (the SPIR-V specification, sections 3.6, 3.31 and 3.49;
// the float-control ones are SPV_KHR_float_controls', core from 1.4).
constexpr std::uint32_t kMagic = 0x07230203u;
constexpr std::uint32_t kVersion14 = 0x00010400u;
constexpr std::uint32_t kOpExtension = 10, kOpEntryPoint = 15, kOpExecutionMode = 16,
                        kOpCapability = 17, kOpExecutionModeId = 331;
constexpr std::uint32_t kCapDenormPreserve = 4464, kCapSignedZeroInfNanPreserve = 4466,
                        kCapRoundingModeRTE = 4467;
constexpr std::uint32_t kModeDenormPreserve = 4459, kModeSignedZeroInfNanPreserve = 4461,
                        kModeRoundingModeRTE = 4462;

std::uint32_t instruction(std::uint32_t opcode, std::uint32_t words) { return words << 16 | opcode; }

// OpExtension with a literal string: nul-terminated, padded to whole words.
std::vector<std::uint32_t> extension(const char* name) {
  const std::size_t bytes = std::strlen(name) + 1;
  std::vector<std::uint32_t> words(1 + (bytes + 3) / 4, 0);
  std::memcpy(words.data() + 1, name, bytes);
  words[0] = instruction(kOpExtension, std::uint32_t(words.size()));
  return words;
}

// Whether fp32 can have a mode on its own, or with 16 and 64 bits alike.
bool width_free(VkShaderFloatControlsIndependence independence) {
  return independence != VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_NONE;
}

}  // namespace

FloatControls float_controls_from(const VkPhysicalDeviceFloatControlsProperties& p) {
  FloatControls c;
  // With independence NONE every width must use the same mode; the shader
  // has no 16- or 64-bit floats, but declaring fp32 alone would break the rule.
  const bool rte_all = p.shaderRoundingModeRTEFloat16 && p.shaderRoundingModeRTEFloat64;
  c.round_to_nearest_even =
      p.shaderRoundingModeRTEFloat32 && (width_free(p.roundingModeIndependence) || rte_all);
  if (p.shaderRoundingModeRTEFloat32 && !c.round_to_nearest_even)
    c.rounding_note = "round-to-nearest-even only for every float width together";
  const bool preserve_all = p.shaderDenormPreserveFloat16 && p.shaderDenormPreserveFloat64;
  c.denorm_preserve =
      p.shaderDenormPreserveFloat32 && (width_free(p.denormBehaviorIndependence) || preserve_all);
  if (p.shaderDenormPreserveFloat32 && !c.denorm_preserve)
    c.denorm_note = "denormal preservation only for every float width together";
  c.signed_zero_inf_nan = p.shaderSignedZeroInfNanPreserveFloat32;
  return c;
}

FloatControls query_float_controls(VkPhysicalDevice device) {
  VkPhysicalDeviceFloatControlsProperties controls{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FLOAT_CONTROLS_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                         .pNext = &controls};
  vkGetPhysicalDeviceProperties2(device, &properties);
  return float_controls_from(controls);
}

std::vector<std::uint32_t> with_float_controls(std::span<const std::uint32_t> spirv,
                                               const FloatControls& c) {
  if (spirv.size() < 5 || spirv[0] != kMagic)
    throw std::invalid_argument("with_float_controls: not a SPIR-V module");
  std::vector<std::uint32_t> capabilities, modes;
  auto declare = [&](bool on, std::uint32_t capability, std::uint32_t mode) {
    if (!on) return;
    capabilities.push_back(capability);
    modes.push_back(mode);
  };
  declare(c.round_to_nearest_even, kCapRoundingModeRTE, kModeRoundingModeRTE);
  declare(c.denorm_preserve, kCapDenormPreserve, kModeDenormPreserve);
  declare(c.signed_zero_inf_nan, kCapSignedZeroInfNanPreserve, kModeSignedZeroInfNanPreserve);
  if (modes.empty()) return {spirv.begin(), spirv.end()};

  // The logical layout (SPIR-V 2.4): capabilities, extensions, imports,
  // memory model, entry points, execution modes, then the rest.
  std::vector<std::uint32_t> entry_points;
  std::size_t after_capabilities = 5, after_modes = 5;
  for (std::size_t at = 5; at < spirv.size();) {
    const std::uint32_t opcode = spirv[at] & 0xFFFFu, words = spirv[at] >> 16;
    if (words == 0 || at + words > spirv.size())
      throw std::invalid_argument("with_float_controls: a truncated SPIR-V instruction");
    if (opcode == kOpCapability) after_capabilities = at + words;
    if (opcode == kOpEntryPoint) {
      if (words < 3) throw std::invalid_argument("with_float_controls: a short OpEntryPoint");
      entry_points.push_back(spirv[at + 2]);
    }
    if (opcode == kOpEntryPoint || opcode == kOpExecutionMode || opcode == kOpExecutionModeId)
      after_modes = at + words;
    at += words;
  }
  if (entry_points.empty()) throw std::invalid_argument("with_float_controls: no entry point");

  std::vector<std::uint32_t> out(spirv.begin(), spirv.begin() + after_capabilities);
  for (std::uint32_t capability : capabilities) {
    out.push_back(instruction(kOpCapability, 2));
    out.push_back(capability);
  }
  if (spirv[1] < kVersion14) {
    const std::vector<std::uint32_t> ext = extension("SPV_KHR_float_controls");
    out.insert(out.end(), ext.begin(), ext.end());
  }
  out.insert(out.end(), spirv.begin() + after_capabilities, spirv.begin() + after_modes);
  for (std::uint32_t entry : entry_points) {
    for (std::uint32_t mode : modes) {
      out.insert(out.end(), {instruction(kOpExecutionMode, 4), entry, mode, 32u});
    }
  }
  out.insert(out.end(), spirv.begin() + after_modes, spirv.end());
  return out;
}

std::string describe(const FloatControls& c) {
  std::string s = "fp32 ";
  s += c.round_to_nearest_even ? "rounds to nearest even (declared)"
                               : "rounding is the driver's (nearest or toward zero)";
  s += c.denorm_preserve ? ", keeps denormals (declared)" : ", may flush denormals to zero";
  s += c.signed_zero_inf_nan ? ", keeps signed zero, Inf and NaN (declared)"
                             : ", may not keep signed zero, Inf and NaN";
  return s;
}

std::vector<std::string> bit_identity_caveats(const FloatControls& c, bool exact_math) {
  std::vector<std::string> out;
  if (!exact_math)
    out.push_back(
        "--gpu-math native: division and square root are the device's own, which Vulkan lets "
        "be off by 2.5 ulp (sqrt: as loose as inversesqrt)");
  if (!c.round_to_nearest_even)
    out.push_back("the device cannot be told to round to nearest even" +
                  (c.rounding_note.empty() ? std::string() : " (" + c.rounding_note + ")") +
                  ", and Vulkan also allows rounding toward zero");
  if (!c.denorm_preserve)
    out.push_back("the device may flush denormals to zero (shaderDenormPreserveFloat32 is " +
                  std::string(c.denorm_note.empty() ? "false" : "true, but " + c.denorm_note) +
                  "): results that pass through values below 2^-126 may differ");
  if (!c.signed_zero_inf_nan)
    out.push_back(
        "the device need not keep signed zeros, infinities and NaN "
        "(shaderSignedZeroInfNanPreserveFloat32 is false)");
  return out;
}

}  // namespace smoothrt::vk
