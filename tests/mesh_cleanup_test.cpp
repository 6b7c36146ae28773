// What loading drops and why (issue 18): exact duplicate faces, and the
// reason a degenerate face was dropped.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mesh/obj_loader.h"
#include "test_support.h"

namespace smoothrt {
namespace {

const char* kSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const std::string& line : lines)
    if (line.find(what) != std::string::npos) return true;
  return false;
}

TEST(DuplicateFaces, CopiesFromAnyCornerAndEitherDirectionAreDroppedAndCounted) {
  // The quad, the same quad from corner 3, and reversed: one face.
  const std::string text = std::string(kSquare) + "f 1 2 3 4\nf 3 4 1 2\nf 4 3 2 1\n";
  LoadedMesh m = parse_obj(text, "dup.obj");
  EXPECT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.diagnostics.duplicate_faces_dropped, 2u);
  EXPECT_EQ(m.diagnostics.quads, 1u);
  EXPECT_EQ(m.mesh.face_lines[0], 5u);  // the first copy is the one kept
  EXPECT_TRUE(mentions(m.diagnostics.warnings(), "2 duplicate face(s) dropped"));

  LoadedMesh kept = parse_obj(text, "dup.obj", ObjLoadOptions{true, /*keep_duplicates=*/true});
  EXPECT_EQ(kept.mesh.face_count(), 3u);
  EXPECT_EQ(kept.diagnostics.duplicate_faces_dropped, 0u);
}

TEST(DuplicateFaces, TheSameCornersInAnotherCycleAreADifferentFace) {
  // 1 2 3 4 5 and 1 3 2 4 5 use the same vertices but are different polygons.
  const std::string text = "v 0 0 0\nv 2 0 0\nv 3 2 0\nv 1 3 0\nv -1 2 0\n"
                           "f 1 2 3 4 5\nf 1 3 2 4 5\nf 1 2 3\n";
  LoadedMesh m = parse_obj(text, "cycles.obj");
  EXPECT_EQ(m.diagnostics.duplicate_faces_dropped, 0u);
  EXPECT_EQ(m.mesh.face_count(), 3u);
}

TEST(DuplicateFaces, CoincidentTrianglesAreDuplicatesOnceWelded) {
  // Two triangles at the same positions through different vertex lines.
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                           "f 1 2 3\nf 4 5 6\n";
  EXPECT_EQ(parse_obj(text, "c.obj").diagnostics.duplicate_faces_dropped, 1u);
  EXPECT_EQ(parse_obj(text, "c.obj", ObjLoadOptions{false}).mesh.face_count(), 2u);
}

TEST(DuplicateFaces, AHundredThousandCopiesOfOneQuadLeaveOne) {
  std::string text = kSquare;
  for (int i = 0; i < 100000; ++i) text += i % 2 ? "f 2 3 4 1\n" : "f 1 2 3 4\n";
  LoadedMesh m = parse_obj(text, "many.obj");
  EXPECT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.diagnostics.duplicate_faces_dropped, 99999u);
}

TEST(DuplicateFaces, RenderSaysHowManyAndStatsCountThemUnlessKept) {
  test::TempDir dir("duplicates");
  const std::string mesh =
      dir.write("dup.obj", std::string(kSquare) + "f 1 2 3 4\nf 1 2 3 4\nf 2 1 4 3\n");
  const std::string common = " --backend cpu --width 8 --height 8 --level 1 -o " +
                             dir.file("o.png") + " --stats " + dir.file("s.json");
  auto r = test::run_smoothrt("render " + mesh + common);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 duplicate face(s) dropped"), std::string::npos) << r.output;
  auto j = nlohmann::json::parse(test::read_file(dir.file("s.json")));
  EXPECT_EQ(j["duplicate_faces_dropped"], 2);
  EXPECT_EQ(j["input_faces"], 1);

  auto quiet = test::run_smoothrt("render " + mesh + common + " --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("duplicate"), std::string::npos) << quiet.output;

  auto kept = test::run_smoothrt("render " + mesh + common + " --keep-duplicates");
  ASSERT_EQ(kept.exit_code, 0) << kept.output;
  j = nlohmann::json::parse(test::read_file(dir.file("s.json")));
  EXPECT_EQ(j["duplicate_faces_dropped"], 0);
  EXPECT_EQ(j["input_faces"], 3);

  // The scene key does the same per object.
  const std::string scene = dir.write(
      "scene.json", R"({"objects": [{"mesh": "dup.obj", "keep_duplicates": true}]})");
  auto from_scene = test::run_smoothrt("render " + scene + common);
  ASSERT_EQ(from_scene.exit_code, 0) << from_scene.output;
  j = nlohmann::json::parse(test::read_file(dir.file("s.json")));
  EXPECT_EQ(j["input_faces"], 3);
}

TEST(DuplicateFaces, TessellateKeepsThemOnlyWhenAsked) {
  test::TempDir dir("dup_tess");
  const std::string mesh = dir.write("dup.obj", std::string(kSquare) + "f 1 2 3 4\nf 4 3 2 1\n");
  auto dropped = test::run_smoothrt("tessellate " + mesh + " -o " + dir.file("a.obj") +
                                    " --smoothing flat");
  ASSERT_EQ(dropped.exit_code, 0) << dropped.output;
  EXPECT_NE(dropped.output.find("1 duplicate face(s) dropped"), std::string::npos);
  auto kept = test::run_smoothrt("tessellate " + mesh + " -o " + dir.file("b.obj") +
                                 " --smoothing flat --keep-duplicates");
  ASSERT_EQ(kept.exit_code, 0) << kept.output;
  EXPECT_EQ(load_obj(dir.file("a.obj"), ObjLoadOptions{false}).mesh.face_count(), 2u);
  EXPECT_EQ(load_obj(dir.file("b.obj"), ObjLoadOptions{false, true}).mesh.face_count(), 4u);
}

TEST(DegenerateFaces, ABowTieQuadIsRefusedSayingWhyAndWhere) {
  // Corners 1 and 2 swapped: the diagonals (1,0) and (-1,0) are parallel.
  const std::string error =
      test::obj_error_of("v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n");
  EXPECT_NE(error.find("bad.obj:5: every face is degenerate"), std::string::npos) << error;
  EXPECT_NE(error.find("bow-tie"), std::string::npos) << error;
}

TEST(DegenerateFaces, TheWarningNamesTheFirstDroppedFaceAndItsReason) {
  LoadedMesh m = parse_obj(std::string(kSquare) + "v 2 0 0\nf 1 2 3 4\nf 1 2 5\nf 1 1 2\n",
                           "x.obj");
  EXPECT_EQ(m.diagnostics.degenerate_faces_dropped, 2u);
  EXPECT_EQ(m.diagnostics.first_degenerate_line, 7u);
  EXPECT_TRUE(mentions(m.diagnostics.warnings(),
                       "2 degenerate face(s) dropped; the first, at line 7, has zero area"));
  for (const auto& [text, reason] :
       {std::pair{"f 1 1 2\n", "fewer than three distinct vertices"},
        std::pair{"f 1 2 3 1 4 3\n", "pinches its outline"},
        std::pair{"f 1 2 5\n", "collinear"}}) {
    const std::string error = test::obj_error_of(std::string(kSquare) + "v 2 0 0\n" + text);
    EXPECT_NE(error.find(reason), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace smoothrt
