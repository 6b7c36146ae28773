// pick_best_device is pure logic: no Vulkan device needed.
#include <gtest/gtest.h>

#include "vulkan/vulkan_backend.h"

namespace smoothrt {
namespace {

VulkanDeviceInfo device(std::uint32_t index, const std::string& type, bool compute = true,
                        const std::string& unusable = "") {
  VulkanDeviceInfo info;
  info.index = index;
  info.name = type + " device " + std::to_string(index);
  info.type = type;
  info.driver = "test";
  info.api_version = "1.3.0";
  info.has_compute = compute;
  info.unusable_reason = compute ? unusable : "no compute queue";
  return info;
}

TEST(VulkanDeviceSelection, DiscreteBeatsCpu) {
  EXPECT_EQ(pick_best_device({device(0, "cpu"), device(1, "discrete")}), 1u);
  EXPECT_EQ(pick_best_device({device(0, "discrete"), device(1, "cpu")}), 0u);
}

TEST(VulkanDeviceSelection, RanksDiscreteIntegratedVirtualCpuOther) {
  EXPECT_EQ(pick_best_device({device(0, "other"), device(1, "cpu"), device(2, "virtual"),
                              device(3, "integrated"), device(4, "discrete")}),
            4u);
  EXPECT_EQ(pick_best_device({device(0, "other"), device(1, "cpu"), device(2, "virtual"),
                              device(3, "integrated")}),
            3u);
  EXPECT_EQ(pick_best_device({device(0, "other"), device(1, "cpu"), device(2, "virtual")}), 2u);
  EXPECT_EQ(pick_best_device({device(0, "other"), device(1, "cpu")}), 1u);
  EXPECT_EQ(pick_best_device({device(0, "other")}), 0u);
}

TEST(VulkanDeviceSelection, SkipsDeviceWithoutCompute) {
  EXPECT_EQ(pick_best_device({device(0, "discrete", false), device(1, "cpu")}), 1u);
  EXPECT_EQ(pick_best_device({device(0, "discrete", false)}), std::nullopt);
}

TEST(VulkanDeviceSelection, SkipsDeviceTheTracerCannotUse) {
  EXPECT_EQ(pick_best_device({device(0, "discrete", true, "Vulkan 1.1.0 device"),
                              device(1, "integrated")}),
            1u);
}

TEST(VulkanDeviceSelection, LowerIndexWinsAmongEquals) {
  EXPECT_EQ(pick_best_device({device(3, "discrete"), device(1, "discrete"), device(2, "cpu")}),
            1u);
}

TEST(VulkanDeviceSelection, EmptyListHasNoBest) {
  EXPECT_EQ(pick_best_device({}), std::nullopt);
}

}  // namespace
}  // namespace smoothrt
