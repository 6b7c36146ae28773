// The public API's Conformance on whatever Vulkan device the machine has
// (lavapipe in CI): what `smoothrt conform` prints comes from here.
#include <gtest/gtest.h>

#include <algorithm>

#include "smoothrt/smoothrt.h"
#include "test_support.h"

namespace smoothrt {
namespace {

TEST(VulkanApi, ConformanceGivesBothRendersAndTheirDifference) {
  if (!vulkan_devices().auto_pick) GTEST_SKIP() << "no usable Vulkan device";
  Conformance conformance({.width = 40, .height = 30, .level = 3});
  EXPECT_FALSE(conformance.device().empty());
  const ConformanceResult r =
      conformance.compare(Scene::load(test::mesh_path("bunny_hybrid.obj")), {}, true);
  EXPECT_EQ(r.pixels, 40u * 30u);
  EXPECT_EQ(r.vulkan.backend, "vulkan");
  EXPECT_EQ(r.cpu.backend, "cpu");
  ASSERT_EQ(r.diff_rgb8.size(), 40u * 30u * 3u);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.bit_different, 0u);
  EXPECT_EQ(r.vulkan.color, r.cpu.color);
  EXPECT_EQ(r.vulkan.depth, r.cpu.depth);
  EXPECT_EQ(r.vulkan.primid, r.cpu.primid);
  EXPECT_EQ(r.ray_count_difference, 0);
  EXPECT_TRUE(std::all_of(r.diff_rgb8.begin(), r.diff_rgb8.end(), [](auto b) { return b == 0; }));
  // The same object compares scene after scene on the one device.
  const ConformanceResult again = conformance.compare(Scene::load(""), {.color = false}, true);
  EXPECT_TRUE(again.passed);
  EXPECT_EQ(again.vulkan.width, 40u);  // the settings' size, over the demo's own
}

}  // namespace
}  // namespace smoothrt
