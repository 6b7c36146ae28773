// --gpu-math exact|native on a device made imprecise on purpose
// (SMOOTHRT_VK_IMPRECISE=N: the shader's own division and square root off by
// up to N ulp), and what `devices` and `conform` say the device promises.
// The whole conformance suite under SMOOTHRT_VK_IMPRECISE=2 runs in ctest
// (conformance.imprecise_device_*); these are the quick cases.
#include <gtest/gtest.h>

#include <cctype>
#include <initializer_list>
#include <string>

#include "test_support.h"

namespace smoothrt {
namespace {

bool have_vulkan_device() {
  const std::string out = test::run_smoothrt("devices").output;
  const std::size_t at = out.find("auto picks: ");
  return at != std::string::npos && std::isdigit(static_cast<unsigned char>(out[at + 12]));
}

std::string scene(const std::string& name) {
  return test::source_path("scenes/conformance/" + name + ".json");
}

// Shading divides (normalisation, light falloff) and takes roots, camera
// rays divide: a scene with both, and one with mirror bounces.
const std::string kScenes = scene("quad_bezier") + " " + scene("spp4_shadows_two_bounces");

TEST(VulkanGpuMath, ExactMathGivesTheCpuBitsOnAnImpreciseDevice) {
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  test::TempDir dir("gpu_math_exact");
  const auto r = test::run_smoothrt("conform " + kScenes + " --bit-identical --out-dir " +
                                        dir.file("out"),
                                    "SMOOTHRT_VK_IMPRECISE=2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SMOOTHRT_VK_IMPRECISE=2"), std::string::npos) << r.output;
}

TEST(VulkanGpuMath, NativeMathOnAnImpreciseDeviceDiffersFromTheCpu) {
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  test::TempDir dir("gpu_math_native");
  const auto r = test::run_smoothrt("conform " + kScenes + " --gpu-math native --out-dir " +
                                        dir.file("out"),
                                    "SMOOTHRT_VK_IMPRECISE=2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--gpu-math native"), std::string::npos) << r.output;
}

TEST(VulkanGpuMath, NativeMathOnAnExactDeviceMayStillMatch) {
  // lavapipe's own division and sqrt are correctly rounded: without the
  // stand-in, native is bit-identical there (and faster), which is why the
  // tests need SMOOTHRT_VK_IMPRECISE to tell the two apart.
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  const std::string devices = test::run_smoothrt("devices").output;
  if (devices.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not lavapipe";
  test::TempDir dir("gpu_math_lavapipe");
  const auto r = test::run_smoothrt("conform " + scene("quad_bezier") +
                                    " --gpu-math native --bit-identical --out-dir " +
                                    dir.file("out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(VulkanGpuMath, DevicesAndConformSayWhatTheDeviceGuarantees) {
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  const std::string devices = test::run_smoothrt("devices").output;
  EXPECT_NE(devices.find("float controls: fp32 "), std::string::npos) << devices;
  EXPECT_NE(devices.find("bit identity with the CPU"), std::string::npos) << devices;
  test::TempDir dir("gpu_math_promise");
  const auto r = test::run_smoothrt("conform " + scene("size_1x1") + " --out-dir " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bit identity: "), std::string::npos) << r.output;
  // The promise comes before the table.
  EXPECT_LT(r.output.find("bit identity: "), r.output.find("scene ")) << r.output;
  if (devices.find("llvmpipe") != std::string::npos) {
    EXPECT_NE(r.output.find("rounds to nearest even (declared)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("may flush denormals"), std::string::npos) << r.output;
  }
}

// A bad value of a test-only environment variable: exit code 2, the
// variable named, nothing written.
void expect_refused(const std::string& variable, std::initializer_list<std::string> values) {
  test::TempDir dir("gpu_math_bad");
  for (const std::string& value : values) {
    const auto r = test::run_smoothrt("render " + scene("size_1x1") + " --backend vulkan -o " +
                                          dir.file("o.png"),
                                      variable + "=" + value);
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find(variable + "=" + value), std::string::npos) << r.output;
    EXPECT_TRUE(dir.count() == 0) << value;
  }
}

TEST(VulkanGpuMath, ABadImpreciseSettingIsRefused) {
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  expect_refused("SMOOTHRT_VK_IMPRECISE", {"two", "-1", "33"});
}

TEST(VulkanGpuMath, ABadExactCheckSettingIsRefused) {
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  expect_refused("SMOOTHRT_VK_EXACT_CHECK", {"2", "yes"});
}

TEST(VulkanGpuMath, AnUnknownGpuMathIsBadUsage) {
  const auto r = test::run_smoothrt("render " + scene("size_1x1") + " --gpu-math fast");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace smoothrt
