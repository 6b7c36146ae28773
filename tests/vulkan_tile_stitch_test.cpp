// render --tile and stitch on the Vulkan backend (lavapipe in CI): its bands
// join to its own one-machine bytes, and its parts mix with the CPU's only
// where the device promises the CPU's bits (its conformance verdict).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tile_stitch_support.h"

namespace smoothrt {
namespace {

using test::kTileArgs;

TEST(VulkanStitch, BandsJoinToTheOneMachineBytes) {
  test::TempDir dir("vk_stitch");
  for (const auto& [aov, ext] :
       std::vector<std::pair<std::string, std::string>>{{"color", "png"}, {"all", "exr"}}) {
    const std::string args = kTileArgs + " --aov " + aov;
    const std::string whole = test::render_whole(dir, aov + "_whole." + ext, args, "vulkan");
    // 7 bands of 12 rows: more than half the height, bands of 1 and 2 rows.
    const std::uint32_t n = aov == "color" ? 7 : 3;
    const std::vector<std::string> parts =
        test::render_tiles(dir, aov + "_", ext, n, args, "vulkan");
    const std::string out = dir.file(aov + "_joined." + ext);
    const test::CommandResult r = test::stitch(parts, out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(test::read_file(out) == whole) << aov;
  }
}

TEST(VulkanStitch, PartsOfBothBackendsJoinOnlyWhereTheDevicePromisesTheCpusBits) {
  test::TempDir dir("vk_stitch_mixed");
  const std::vector<std::string> parts = test::render_tiles_by(dir, "t", "png", 4, kTileArgs, [](std::uint32_t k) {
    return std::string(k % 2 ? "vulkan" : "cpu");
  });
  const auto vk_record = nlohmann::json::parse(test::read_file(parts[1] + ".json"));
  ASSERT_EQ(vk_record["backend"], "vulkan");
  const test::CommandResult r = test::stitch(parts, dir.file("mixed.png"));
  if (vk_record["caveats"].empty()) {
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(test::read_file(dir.file("mixed.png")) ==
                test::render_whole(dir, "whole.png", kTileArgs));
    return;
  }
  // lavapipe: "may flush denormals to zero", so no promise; the reason is given.
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the parts were traced by different engines"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(vk_record["caveats"][0].get<std::string>()), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("mixed.png")));
}

}  // namespace
}  // namespace smoothrt
