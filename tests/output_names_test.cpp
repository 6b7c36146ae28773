// Per-input output names (issue 18, item 8): `conform ca/x.json cb/x.json`
// must not write both inputs' images to one x.*.png set.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "util/output_names.h"

namespace smoothrt {
namespace {

using Names = std::vector<std::string>;

TEST(OutputNames, DistinctStemsStayAsTheyAre) {
  EXPECT_EQ(distinct_output_names({"a/x.json", "b/y.obj", "z.json"}), (Names{"x", "y", "z"}));
}

TEST(OutputNames, SharedStemsArePrefixedWithTheirFolder) {
  EXPECT_EQ(distinct_output_names({"ca/x.json", "cb/x.json", "y.json"}),
            (Names{"ca_x", "cb_x", "y"}));
  EXPECT_EQ(distinct_output_names({"ca/x.json", "cb/x.obj"}), (Names{"ca_x", "cb_x"}));
}

TEST(OutputNames, NamesStillTakenGetANumberInInputOrder) {
  // Same folder name, the same input twice, a plain stem equal to a prefixed one.
  EXPECT_EQ(distinct_output_names({"a/s/x.json", "b/s/x.json"}), (Names{"s_x", "s_x-2"}));
  EXPECT_EQ(distinct_output_names({"x.json", "x.json", "x.json"}).size(), 3u);
  const Names names = distinct_output_names({"ca/x.json", "cb/x.json", "ca_x.json"});
  EXPECT_EQ(names, (Names{"ca_x", "cb_x", "ca_x-2"}));
}

TEST(OutputNames, ConformKeepsOneImageSetPerInputWhenFileNamesCollide) {
  if (test::run_smoothrt("devices").output.find("auto picks:") == std::string::npos)
    GTEST_SKIP() << "no Vulkan device";
  test::TempDir dir("conform_names");
  std::filesystem::create_directories(dir.file("ca"));
  std::filesystem::create_directories(dir.file("cb"));
  const std::string scene = "{\"image\": {\"width\": 8, \"height\": 6}, \"objects\": [{\"mesh\": \"" +
                            test::mesh_path("catmark_cube.obj") + "\", \"level\": 2}]}";
  const std::string a = dir.write("ca/x.json", scene), b = dir.write("cb/x.json", scene);
  auto r = test::run_smoothrt("conform " + a + " " + b + " --quiet --out-dir " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"ca_x", "cb_x"})
    for (const char* kind : {".gpu.png", ".cpu.png", ".diff.png"})
      EXPECT_TRUE(std::filesystem::exists(dir.file("out/" + std::string(name) + kind)))
          << name << kind << "\n" << r.output;
}

// A bad input after a good one: exit 2 and no output at all, the folder
// included (the good input's three images had been written already).
TEST(OutputNames, ConformWritesNothingWhenALaterInputIsBad) {
  if (test::run_smoothrt("devices").output.find("auto picks:") == std::string::npos)
    GTEST_SKIP() << "no Vulkan device";
  test::TempDir dir("conform_bad_later");
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nf 1 2 3\n");
  for (const std::string& second : {bad, dir.file("missing.obj")}) {
    auto r = test::run_smoothrt("conform " + test::mesh_path("catmark_cube.obj") + " " + second +
                                " --width 8 --height 8 --level 1 --quiet --out-dir " +
                                dir.file("out/sub"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(second), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << second;
  }
  // A folder that cannot be made is refused before any work.
  const std::string file = dir.write("a_file", "");
  auto r = test::run_smoothrt("conform " + test::mesh_path("catmark_cube.obj") + " --quiet --out-dir " +
                              file + "/sub");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create the output folder"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("catmark_cube "), std::string::npos) << r.output;  // no table row
}

}  // namespace
}  // namespace smoothrt
