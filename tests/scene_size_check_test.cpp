// A scene too big for the device is refused before the host work (issue 18
// item 17: an 18 M-triangle grid was refused after 17.8 s and 6.5 GB): the
// estimate, the hook build_scene calls before tessellating, and the CLI's
// answer, with a small heap pretended through SMOOTHRT_VK_HEAP_LIMIT.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "scene/scene_builder.h"
#include "scene/scene_size_estimate.h"
#include "test_support.h"

namespace smoothrt {
namespace {

// An n x n grid of unit quads in the y = 0 plane.
std::string quad_grid_obj(int n) {
  std::string obj;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) obj += "v " + std::to_string(i) + " 0 " + std::to_string(j) + "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      obj += "f " + std::to_string(a) + " " + std::to_string(a + n + 1) + " " +
             std::to_string(a + n + 2) + " " + std::to_string(a + 1) + "\n";
    }
  return obj;
}

SceneDesc grid_scene(int n, std::uint32_t level) {
  SceneDesc desc;
  desc.source = "grid.json";
  ObjectDesc grid;
  grid.mesh_path = "grid.obj";
  grid.mesh_text = quad_grid_obj(n);
  grid.level = level;
  desc.objects.push_back(grid);
  desc.floor = FloorDesc{};
  return desc;
}

std::uint64_t packed_bytes(const PackedScene& s) {
  auto bytes = [](const auto& v) { return std::uint64_t(v.size() * sizeof(v[0])); };
  return bytes(s.nodes) + bytes(s.tri_geom) + bytes(s.tri_shade) + bytes(s.materials) +
         bytes(s.lights) + bytes(s.samples) + sizeof(gpu::FrameParams);
}

TEST(SceneSizeEstimate, ErrsHighButNotByMuchOnARealScene) {
  for (const std::uint32_t width : {2u, 4u}) {
    SCOPED_TRACE("BVH width " + std::to_string(width));
    SceneOverrides overrides;
    overrides.bvh_width = width;
    SceneCounts seen;
    overrides.check_size = [&](const SceneCounts& counts) { seen = counts; };
    SceneStats stats;
    const PackedScene scene = build_scene(grid_scene(40, 3), overrides, stats);
    EXPECT_EQ(seen.triangles, scene.tri_geom.size());  // 40^2 quads x 18, and the floor's 2
    const std::uint64_t estimate = estimate_scene_bytes(seen), actual = packed_bytes(scene);
    EXPECT_GE(estimate, actual);
    EXPECT_LE(double(estimate), 1.2 * double(actual));
  }
}

TEST(SceneSizeEstimate, EighteenMillionTrianglesOverflowLavapipesHeapAndFifteenMillionFit) {
  // The 1000 x 1000 grid at level 3, with the 4-wide BVH, against
  // lavapipe's 2048 MiB heap less the tracer's 18 MiB.
  const std::uint64_t limit = std::uint64_t(2030) << 20;
  SceneCounts counts;
  counts.triangles = 18000002;
  EXPECT_GT(estimate_scene_bytes(counts), limit);
  counts.triangles = 15000000;
  EXPECT_LT(estimate_scene_bytes(counts), limit);
}

TEST(SceneSizeEstimate, CheckStopsTheBuildBeforeTessellating) {
  struct TooBig {};
  SceneOverrides overrides;
  std::uint64_t asked = 0;
  overrides.check_size = [&](const SceneCounts& counts) {
    asked = counts.triangles;
    throw TooBig{};
  };
  SceneStats stats;
  EXPECT_THROW(build_scene(grid_scene(10, 4), overrides, stats), TooBig);
  EXPECT_EQ(asked, 10u * 10u * 2u * 16u + 2u);
  EXPECT_EQ(stats.tessellate_ms, 0.0);  // never got that far
}

bool have_vulkan_device() {
  const std::string out = test::run_smoothrt("devices").output;
  const std::size_t at = out.find("auto picks: ");
  return at != std::string::npos && std::isdigit(static_cast<unsigned char>(out[at + 12]));
}

TEST(SceneSizeCheckCli, TooBigForTheDeviceRefusesVulkanAndSendsAutoToTheCpu) {
  if (!have_vulkan_device()) GTEST_SKIP() << "no Vulkan device";
  test::TempDir dir("size_check");
  const std::string mesh = dir.write("grid.obj", quad_grid_obj(20));
  const std::string small_heap = "SMOOTHRT_VK_HEAP_LIMIT=100000";
  const std::string args = "render " + mesh + " --width 16 --height 12 --level 2 -o ";

  test::CommandResult r = test::run_smoothrt(args + dir.file("v.png") + " --backend vulkan",
                                             small_heap);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the scene does not fit on the device: 3200 triangles need about"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(dir.count() == 1) << "no image may be written";

  r = test::run_smoothrt(args + dir.file("a.png") + " --stats " + dir.file("a.json"), small_heap);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("smoothrt: notice: the scene is too big for the device (3200 "
                          "triangles need about"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("rendering on the CPU reference\n"), std::string::npos) << r.output;
  EXPECT_NE(test::read_file(dir.file("a.json")).find("\"backend\": \"cpu\""), std::string::npos);

  r = test::run_smoothrt(args + dir.file("q.png") + " --quiet", small_heap);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

}  // namespace
}  // namespace smoothrt
