// Float controls: which fp32 modes a device's properties allow, the SPIR-V
// that declares them (valid by spirv-val), and what `devices` and `conform`
// say the device can promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <vector>

#include "test_support.h"
#include "trace_spv.h"  // generated: const uint32_t kTraceSpirv[]
#include "vulkan/vk_float_controls.h"

namespace smoothrt {
namespace {

using vk::FloatControls;

// lavapipe's (Mesa 22.3): RTE and signed zero/Inf/NaN for every width, no
// denormal preservation, every width independent.
VkPhysicalDeviceFloatControlsProperties lavapipe_like() {
  VkPhysicalDeviceFloatControlsProperties p{};
  p.denormBehaviorIndependence = VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_ALL;
  p.roundingModeIndependence = VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_ALL;
  p.shaderSignedZeroInfNanPreserveFloat32 = VK_TRUE;
  p.shaderRoundingModeRTEFloat16 = p.shaderRoundingModeRTEFloat32 = VK_TRUE;
  p.shaderRoundingModeRTEFloat64 = VK_TRUE;
  return p;
}

// The (opcode, operands) instructions of a module after its header.
std::vector<std::vector<std::uint32_t>> instructions(const std::vector<std::uint32_t>& spirv) {
  std::vector<std::vector<std::uint32_t>> out;
  for (std::size_t at = 5; at < spirv.size(); at += spirv[at] >> 16)
    out.emplace_back(spirv.begin() + at, spirv.begin() + at + (spirv[at] >> 16));
  return out;
}

std::size_t count_of(const std::vector<std::vector<std::uint32_t>>& code,
                     std::vector<std::uint32_t> wanted_prefix) {
  return std::size_t(std::count_if(code.begin(), code.end(), [&](const auto& inst) {
    return inst.size() >= wanted_prefix.size() &&
           std::equal(wanted_prefix.begin(), wanted_prefix.end(), inst.begin());
  }));
}

TEST(FloatControls, LavapipeGetsRoundToNearestAndSignedZerosButNotDenormals) {
  const FloatControls c = vk::float_controls_from(lavapipe_like());
  EXPECT_TRUE(c.round_to_nearest_even);
  EXPECT_FALSE(c.denorm_preserve);
  EXPECT_TRUE(c.signed_zero_inf_nan);
  const std::vector<std::string> caveats = vk::bit_identity_caveats(c, true);
  ASSERT_EQ(caveats.size(), 1u);
  EXPECT_NE(caveats[0].find("flush denormals"), std::string::npos) << caveats[0];
}

TEST(FloatControls, AModeTiedToEveryWidthIsDeclaredOnlyWhereEveryWidthHasIt) {
  VkPhysicalDeviceFloatControlsProperties p = lavapipe_like();
  p.roundingModeIndependence = VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_NONE;
  EXPECT_TRUE(vk::float_controls_from(p).round_to_nearest_even);
  p.shaderRoundingModeRTEFloat16 = VK_FALSE;
  const FloatControls c = vk::float_controls_from(p);
  EXPECT_FALSE(c.round_to_nearest_even);
  EXPECT_FALSE(c.rounding_note.empty());
  p.roundingModeIndependence = VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_32_BIT_ONLY;
  EXPECT_TRUE(vk::float_controls_from(p).round_to_nearest_even);
}

TEST(FloatControls, EveryModeDeclaredAndExactMathPromisesBitIdentityNativeDoesNot) {
  const FloatControls all{true, true, true, "", ""};
  EXPECT_TRUE(vk::bit_identity_caveats(all, true).empty());
  const std::vector<std::string> native = vk::bit_identity_caveats(all, false);
  ASSERT_EQ(native.size(), 1u);
  EXPECT_NE(native[0].find("--gpu-math native"), std::string::npos);
  EXPECT_EQ(vk::bit_identity_caveats(FloatControls{}, true).size(), 3u);
}

TEST(FloatControls, TheTracerDeclaresEachSupportedModeOnceForItsEntryPoint) {
  const std::vector<std::uint32_t> original(std::begin(kTraceSpirv), std::end(kTraceSpirv));
  const std::vector<std::uint32_t> patched =
      vk::with_float_controls(original, FloatControls{true, true, true, "", ""});
  const auto code = instructions(patched);
  // OpCapability (17) RoundingModeRTE 4467, DenormPreserve 4464, SignedZeroInfNanPreserve 4466.
  for (std::uint32_t capability : {4467u, 4464u, 4466u})
    EXPECT_EQ(count_of(code, {2u << 16 | 17u, capability}), 1u) << capability;
  // OpExecutionMode (16) main <mode> 32, after the entry point and LocalSize.
  std::uint32_t entry = 0;
  for (const auto& inst : code)
    if ((inst[0] & 0xFFFFu) == 15u) entry = inst[2];
  ASSERT_NE(entry, 0u);
  for (std::uint32_t mode : {4462u, 4459u, 4461u})
    EXPECT_EQ(count_of(code, {4u << 16 | 16u, entry, mode, 32u}), 1u) << mode;
  EXPECT_EQ(patched.size(), original.size() + 3 * 2 + 3 * 4);
  // Nothing to declare: the module as it was.
  EXPECT_EQ(vk::with_float_controls(original, FloatControls{}), original);
}

TEST(FloatControls, TheDeclaringModuleIsValidSpirv) {
  if (std::system("spirv-val --version > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "spirv-val not installed (Debian: spirv-tools)";
  test::TempDir dir("float_controls");
  const std::vector<std::uint32_t> original(std::begin(kTraceSpirv), std::end(kTraceSpirv));
  for (const FloatControls& c : {FloatControls{true, true, true, "", ""},
                                 FloatControls{true, false, true, "", ""},
                                 FloatControls{false, true, false, "", ""}}) {
    const std::vector<std::uint32_t> patched = vk::with_float_controls(original, c);
    const std::string path = dir.file("trace.spv");
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(patched.data()),
               std::streamsize(patched.size() * sizeof(std::uint32_t)));
    EXPECT_EQ(std::system(("spirv-val --target-env vulkan1.2 " + path).c_str()), 0);
  }
}

TEST(FloatControls, ModulesBeforeSpirv14NameTheExtension) {
  std::vector<std::uint32_t> old(std::begin(kTraceSpirv), std::end(kTraceSpirv));
  old[1] = 0x00010300u;
  const auto code = instructions(vk::with_float_controls(old, FloatControls{true, false, false, "", ""}));
  const std::string name = "SPV_KHR_float_controls";
  const bool found = std::any_of(code.begin(), code.end(), [&](const auto& inst) {
    return (inst[0] & 0xFFFFu) == 10u &&
           std::string(reinterpret_cast<const char*>(inst.data() + 1)) == name;
  });
  EXPECT_TRUE(found);
}

TEST(FloatControls, ANonModuleIsRefused) {
  const std::vector<std::uint32_t> junk = {1, 2, 3, 4, 5, 6};
  EXPECT_THROW(vk::with_float_controls(junk, FloatControls{true, true, true, "", ""}),
               std::invalid_argument);
}

}  // namespace
}  // namespace smoothrt
