// `smoothrt render` and `smoothrt devices` from outside: files, stats, exit
// codes and the CPU fallback.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "test_support.h"

namespace smoothrt {
namespace {

const char* kPngMagic = "\x89PNG\r\n\x1a\n";

TEST(Cli, AnUnknownCommandIsNamedWithTheCommandsThereAre) {
  const test::CommandResult r = test::run_smoothrt("frobnicate --level 2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("render, tessellate, conform"), std::string::npos) << r.output;
  // A file's name first is most likely a render.
  const test::CommandResult file = test::run_smoothrt("bunny.obj");
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find("to render a file: smoothrt render bunny.obj"), std::string::npos)
      << file.output;
  // A known command with a bad flag keeps CLI11's own message.
  const test::CommandResult bad = test::run_smoothrt("render --no-such-flag");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_EQ(bad.output.find("unknown command"), std::string::npos) << bad.output;
}

TEST(CliRender, TheEmbeddedDemoWritesAPng) {
  test::TempDir dir("render_demo");
  auto r = test::run_smoothrt("render -o " + dir.file("demo.png") +
                              " --backend cpu --width 64 --height 48 --spp 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::read_file(dir.file("demo.png")).substr(0, 8), kPngMagic);
  EXPECT_EQ(dir.count(), 1u);  // no temporary file left behind
}

TEST(CliRender, ABareMeshGetsTheDefaultSceneAndStatsHaveTheSpecKeys) {
  test::TempDir dir("render_mesh");
  auto r = test::run_smoothrt("render " + test::mesh_path("catmark_pyramid.obj") + " -o " +
                              dir.file("p.png") + " --backend cpu --width 40 --height 30 --stats " +
                              dir.file("s.json") + " --level 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(test::read_file(dir.file("s.json")));
  for (const char* key : {"backend", "device", "input_faces", "triangles", "bvh_nodes", "width",
                          "height", "spp", "rays", "primary_rays", "load_ms", "smooth_ms",
                          "tessellate_ms", "bvh_build_ms", "upload_ms", "trace_ms", "total_ms",
                          "mrays_per_s", "peak_rss_mb"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["backend"], "cpu");
  EXPECT_EQ(j["input_faces"], 5);
  EXPECT_EQ(j["triangles"], 4 * 9 + 2 * 9);
  EXPECT_EQ(j["primary_rays"], 40 * 30);
  EXPECT_GE(j["rays"].get<std::uint64_t>(), 40u * 30u);
  EXPECT_EQ(j["upload_ms"], 0.0);
}

TEST(CliRender, AovsAreWrittenAsPfm) {
  test::TempDir dir("render_aov");
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  for (const char* aov : {"depth", "normal", "primid"}) {
    const std::string out = dir.file(std::string(aov) + ".pfm");
    auto r = test::run_smoothrt("render " + mesh + " -o " + out + " --aov " + aov +
                                " --backend cpu --width 20 --height 10");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const PfmImage img = decode_pfm(test::read_file(out));
    EXPECT_EQ(img.width, 20u);
    EXPECT_EQ(img.height, 10u);
    EXPECT_EQ(img.channels, std::string(aov) == "normal" ? 3 : 1);
  }
}

// --aov depth runs the normal-free mode (kModeDepthIds) on both backends:
// lavapipe's file is the CPU's, byte for byte, and so is the normal-free
// objid AOV, triangles and patches.
TEST(CliRender, DepthAndIdAovsAreTheSameBytesOnLavapipeAndTheCpu) {
  test::TempDir dir("render_depth_backends");
  for (const char* geometry : {"triangles", "patches"})
    for (const char* aov : {"depth", "objid"}) {
      std::string files[2];
      for (int b = 0; b < 2; ++b) {
        const std::string backend = b == 0 ? "cpu" : "vulkan";
        const std::string out = dir.file(std::string(aov) + "_" + geometry + "_" + backend + ".pfm");
        auto r = test::run_smoothrt("render " + test::mesh_path("bunny_hybrid.obj") + " --aov " +
                                    aov + " --geometry " + geometry +
                                    " --width 48 --height 36 --backend " + backend + " -o " + out);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        std::ifstream in(out, std::ios::binary);
        files[b].assign(std::istreambuf_iterator<char>(in), {});
      }
      EXPECT_GT(files[0].size(), 48u * 36u * 4u) << aov << " " << geometry;
      EXPECT_TRUE(files[0] == files[1]) << aov << " " << geometry;
    }
}

TEST(CliRender, AutoFallsBackToTheCpuWhenNoVulkanDriverIsThere) {
  test::TempDir dir("render_fallback");
  const std::string env = "VK_ICD_FILENAMES=/nonexistent VK_DRIVER_FILES=/nonexistent";
  auto r = test::run_smoothrt("render " + test::mesh_path("catmark_cube.obj") + " -o " +
                                  dir.file("a.png") + " --width 16 --height 16",
                              env);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("notice"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("on cpu"), std::string::npos) << r.output;
  auto v = test::run_smoothrt("render " + test::mesh_path("catmark_cube.obj") + " -o " +
                                  dir.file("b.png") + " --width 16 --height 16 --backend vulkan",
                              env);
  EXPECT_EQ(v.exit_code, 1) << v.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.png")));
}

TEST(CliRender, BadScenesExitWithTwoAndWriteNothing) {
  test::TempDir dir("render_bad");
  test::TempDir out("render_bad_out");
  const std::string missing_mesh =
      dir.write("missing.json", "{\"objects\": [{\"mesh\": \"no/such/dir/x.obj\"}]}");
  const std::string bad_json = dir.write("bad.json", "{\n  \"objects\": [\n}\n");
  const std::string bad_level =
      dir.write("level.json", "{\"objects\": [{\"mesh\": \"x.obj\", \"level\": 0}]}");
  for (const std::string& scene : {missing_mesh, bad_json, bad_level}) {
    auto r = test::run_smoothrt("render " + scene + " -o " + out.file("o.png") + " --backend cpu");
    EXPECT_EQ(r.exit_code, 2) << scene << ": " << r.output;
    EXPECT_NE(r.output.find(scene), std::string::npos) << r.output;
  }
  EXPECT_TRUE(out.empty());
  auto no_dir = test::run_smoothrt("render " + test::mesh_path("catmark_cube.obj") +
                                   " -o /nonexistent/out.png --backend cpu");
  EXPECT_EQ(no_dir.exit_code, 2);
  auto unknown = test::run_smoothrt("render mesh.stl -o " + out.file("o.png"));
  EXPECT_EQ(unknown.exit_code, 2);
}

TEST(CliDevices, ListsDevicesOrSaysThereAreNone) {
  auto r = test::run_smoothrt("devices");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("auto picks"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace smoothrt
