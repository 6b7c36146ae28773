// The memory refusal's message (issue 18, "Messages"): a bare mesh is named
// once, with no JSON pointer, and the limit applied is quoted.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "tessellate/surface_pipeline.h"
#include "test_support.h"

namespace smoothrt {
namespace {

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// A strip of n quads: at level 256, 2 * 65536 * n triangles.
std::string quad_strip_obj(int n) {
  std::string text;
  for (int i = 0; i <= n; ++i)
    text += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\n";
  for (int i = 0; i < n; ++i)
    text += "f " + std::to_string(2 * i + 1) + " " + std::to_string(2 * i + 3) + " " +
            std::to_string(2 * i + 4) + " " + std::to_string(2 * i + 2) + "\n";
  return text;
}

TEST(MemoryMessage, ABareMeshIsNamedOnceAndTheLimitAppliedIsQuoted) {
  // 100 000 quads at level 256: 13 billion triangles, about 4 TB by the estimate.
  test::TempDir dir("memory_message");
  const std::string mesh = dir.write("strip.obj", quad_strip_obj(100000));
  const std::uint64_t memory =
      std::uint64_t(::sysconf(_SC_PHYS_PAGES)) * std::uint64_t(::sysconf(_SC_PAGE_SIZE));
  const std::string limit = std::to_string((memory / 4 * 3) >> 20) + " MiB allowed (3/4 of " +
                            "this machine's " + std::to_string(memory >> 20) + " MiB)";
  for (const std::string& command :
       {"render " + mesh + " -o " + dir.file("o.png") + " --level 256 --backend cpu",
        "tessellate " + mesh + " -o " + dir.file("o.obj") + " --level 256"}) {
    auto r = test::run_smoothrt(command);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(count_of(r.output, "strip.obj"), 1u) << r.output;
    EXPECT_EQ(r.output.find("/objects/"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(limit), std::string::npos) << limit << "\n" << r.output;
  }
}

TEST(MemoryMessage, AMeshInASceneKeepsTheSceneAndItsPointer) {
  test::TempDir dir("memory_message_scene");
  dir.write("strip.obj", quad_strip_obj(100000));
  const std::string scene =
      dir.write("s.json", R"({"objects": [{"mesh": "strip.obj", "level": 256}]})");
  auto r = test::run_smoothrt("render " + scene + " -o " + dir.file("o.png") + " --backend cpu");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.json:1: /objects/0/mesh: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("MiB allowed"), std::string::npos) << r.output;
}

// Objects that each fit but not together: refused before any is smoothed
// (the check summed what was tessellated so far, so 16 copies of a mesh ran
// for 19 s and 7 GB before the refusal), pointing at the scene's objects.
TEST(MemoryMessage, ObjectsThatFitAloneButNotTogetherAreRefusedBeforeAnyWork) {
  test::TempDir dir("memory_message_together");
  const std::uint64_t memory =
      std::uint64_t(::sysconf(_SC_PHYS_PAGES)) * std::uint64_t(::sysconf(_SC_PAGE_SIZE));
  // Each object 0.6 of the limit: the level-256 quads of a strip of n quads
  // are 2 * 65536 * n triangles of kBytesPerTriangleEstimate bytes each.
  const std::uint64_t limit_triangles = memory / 4 * 3 / kBytesPerTriangleEstimate;
  const int quads = int(0.6 * double(limit_triangles) / (2.0 * 65536.0)) + 1;
  dir.write("strip.obj", quad_strip_obj(quads));
  const std::string scene = dir.write(
      "s.json", "{\"objects\": [\n  {\"mesh\": \"strip.obj\", \"level\": 256},\n"
                "  {\"mesh\": \"strip.obj\", \"level\": 256}]}");
  auto r = test::run_smoothrt("render " + scene + " -o " + dir.file("o.png") + " --backend cpu");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.json:1: /objects: its 2 objects together: would produce"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.png")));
}

}  // namespace
}  // namespace smoothrt
