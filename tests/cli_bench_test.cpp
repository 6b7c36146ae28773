// `smoothrt bench` (issue 18, item 14): the JSON's shape, per-input peak
// memory, --threads 0, a bad --device, the device column.
#include <gtest/gtest.h>

#include <thread>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace smoothrt {
namespace {

using test::contains;

const char* const kSpecKeys[] = {
    "backend", "device", "input_faces", "triangles", "bvh_nodes", "width", "height", "spp",
    "rays", "primary_rays", "load_ms", "smooth_ms", "tessellate_ms", "bvh_build_ms",
    "upload_ms", "trace_ms", "total_ms", "mrays_per_s", "peak_rss_mb"};

nlohmann::json bench_json(const test::TempDir& dir, const std::string& inputs,
                          const std::string& options) {
  auto r = test::run_smoothrt("bench " + inputs + " --backend cpu --repeat 1 --json " +
                              dir.file("b.json") + " " + options);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(test::read_file(dir.file("b.json")));
}

TEST(CliBench, SeveralInputsGiveOneRunEachAndTheFirstRunsFiguresAtTheTop) {
  test::TempDir dir("bench_shape");
  const std::string a = test::mesh_path("catmark_cube.obj"), b = test::mesh_path("bunny_1k_tri.obj");
  const nlohmann::json j = bench_json(dir, a + " " + b, "--width 8 --height 8");
  ASSERT_EQ(j["runs"].size(), 2u);
  // SPEC section 7: the file is one object with the keys, whatever the run count.
  for (const char* key : kSpecKeys) {
    EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j[key], j["runs"][0][key]) << key;
    for (const auto& run : j["runs"]) EXPECT_TRUE(run.contains(key)) << key;
  }
  EXPECT_NE(j["triangles"], j["runs"][1]["triangles"]);
  EXPECT_EQ(j["runs"][0]["input"], a);
  EXPECT_EQ(j["runs"][1]["input"], b);
  EXPECT_EQ(j["inputs"].size(), 2u);
  EXPECT_EQ(j["backends"], nlohmann::json::array({"cpu"}));
  // One run: its figures are the top level (SPEC section 7), and in runs too.
  const nlohmann::json one = bench_json(dir, a, "--width 8 --height 8");
  for (const char* key : kSpecKeys) EXPECT_TRUE(one.contains(key)) << key;
  ASSERT_EQ(one["runs"].size(), 1u);
  EXPECT_EQ(one["runs"][0]["triangles"], one["triangles"]);
}

// `backends` names what traced, as each run's `backend` does: auto's pick.
TEST(CliBench, AutoRecordsTheBackendItPicked) {
  test::TempDir dir("bench_auto");
  auto r = test::run_smoothrt("bench " + test::mesh_path("catmark_cube.obj") +
                              " --backend auto --repeat 1 --width 8 --height 8 --level 1 --json " +
                              dir.file("b.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir.file("b.json")));
  ASSERT_EQ(j["backends"].size(), 1u);
  EXPECT_NE(j["backends"][0], "auto");
  EXPECT_EQ(j["backends"][0], j["runs"][0]["backend"]);
}

TEST(CliBench, PeakMemoryIsMeasuredPerInputNotCarriedOver) {
#if defined(__SANITIZE_ADDRESS__)
  // The reset hands freed memory back first (malloc_trim), which ASan's
  // allocator ignores: it keeps the bunny's freed pages resident in its
  // quarantine, so the cube's peak starts at them. This passed only while the
  // bunny's own peak stood 100 MB higher than the pages it left behind.
  GTEST_SKIP() << "ASan keeps freed memory resident, so no input's peak starts afresh";
#endif
  // The bunny at level 16 (513 k triangles, well over 100 MB) first, then
  // the 6-quad cube: the cube's peak must not be the bunny's.
  test::TempDir dir("bench_rss");
  const std::string big = dir.write(
      "big.json", "{\"image\": {\"width\": 8, \"height\": 8}, \"objects\": [{\"mesh\": \"" +
                      test::mesh_path("bunny_1k_quad.obj") + "\", \"level\": 16}]}");
  const std::string small = dir.write(
      "small.json", "{\"image\": {\"width\": 8, \"height\": 8}, \"objects\": [{\"mesh\": \"" +
                        test::mesh_path("catmark_cube.obj") + "\", \"level\": 1}]}");
  const nlohmann::json j = bench_json(dir, big + " " + small, "");
  ASSERT_EQ(j["runs"].size(), 2u);
  const double big_mb = j["runs"][0]["peak_rss_mb"], small_mb = j["runs"][1]["peak_rss_mb"];
  if (j["runs"][1].value("peak_rss_scope", "") == "process")
    GTEST_SKIP() << "/proc/self/clear_refs cannot reset the peak here";
  EXPECT_GT(big_mb, small_mb + 50.0) << "big " << big_mb << " MB, small " << small_mb << " MB";
}

TEST(CliBench, ThreadsZeroMeansAllCoresAndRecordsTheCount) {
  test::TempDir dir("bench_threads");
  const std::string cube = test::mesh_path("catmark_cube.obj");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  EXPECT_EQ(bench_json(dir, cube, "--width 8 --height 8 --threads 0")["runs"][0]["threads"],
            cores);
  EXPECT_EQ(bench_json(dir, cube, "--width 8 --height 8")["threads"], cores);
  EXPECT_EQ(bench_json(dir, cube, "--width 8 --height 8 --threads 1")["threads"], 1u);
}

TEST(CliBench, ABadDeviceFailsBeforeTheTableHeader) {
  auto r = test::run_smoothrt("bench " + test::mesh_path("catmark_cube.obj") +
                              " --backend vulkan --device 5 --width 8 --height 8");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "triangles")) << r.output;
}

TEST(CliBench, TheDeviceColumnShowsTheWholeName) {
  auto r = test::run_smoothrt("bench " + test::mesh_path("catmark_cube.obj") +
                              " --backend cpu --repeat 1 --width 8 --height 8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  EXPECT_TRUE(contains(r.output, "CPU reference (" + std::to_string(cores) +
                                     " threads available) "))
      << r.output;
}

}  // namespace
}  // namespace smoothrt
