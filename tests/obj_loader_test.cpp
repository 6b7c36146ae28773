// Loading and validating OBJ files: what is refused (with file and line) and
// what is tolerated and repaired.
#include <gtest/gtest.h>

#include "mesh/obj_loader.h"
#include "test_support.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

TEST(ObjLoader, KeepsQuadsAsAuthored) {
  LoadedMesh m = load_obj(test::mesh_path("bunny_hybrid.obj"));
  EXPECT_EQ(m.mesh.face_count(), 653u);
  EXPECT_EQ(m.diagnostics.quads, 347u);
  EXPECT_EQ(m.diagnostics.triangles, 306u);
  EXPECT_EQ(m.mesh.positions.size(), 502u);
}

TEST(ObjLoader, RecordsTheSourceLineOfEveryFace) {
  LoadedMesh m = parse_obj("# cube corner\nv 0 0 0\nv 1 0 0\n\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n", "x.obj");
  ASSERT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.mesh.face_lines[0], 7u);
  EXPECT_EQ(m.mesh.face_size(0), 4u);
}

TEST(ObjLoader, RejectsAFaceWithTwoVerticesNamingItsLine) {
  const std::string e = test::obj_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n");
  EXPECT_NE(e.find("bad.obj:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 3 vertices"), std::string::npos) << e;
}

TEST(ObjLoader, RejectsIndexZero) {
  const std::string e = test::obj_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_NE(e.find("bad.obj:4:"), std::string::npos) << e;
}

TEST(ObjLoader, RejectsAnIndexPastTheEnd) {
  const std::string e = test::obj_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  EXPECT_NE(e.find("bad.obj:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(ObjLoader, RejectsANegativeIndexBeforeTheStart) {
  const std::string e = test::obj_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_NE(e.find("bad.obj:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(ObjLoader, AcceptsNegativeIndicesAndSlashForms) {
  LoadedMesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf -3/1/1 -2/1/1 -1/1/1\n",
                           "x.obj");
  ASSERT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.mesh.face(0)[0], 0u);
  EXPECT_EQ(m.mesh.face(0)[2], 2u);
}

TEST(ObjLoader, RejectsNonFiniteCoordinates) {
  EXPECT_NE(test::obj_error_of("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n").find("bad.obj:2:"),
            std::string::npos);
  EXPECT_NE(test::obj_error_of("v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n").find("bad.obj:2:"),
            std::string::npos);
  EXPECT_NE(test::obj_error_of("v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n").find("bad.obj:2:"),
            std::string::npos);
}

// strtod reads "0x10" as 16, tinyobjloader as 0: refused, not moved.
TEST(ObjLoader, RejectsHexadecimalCoordinates) {
  const std::string e = test::obj_error_of("v 0 0 0\nv 0x10 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(e.find("bad.obj:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("'0x10' is not a number"), std::string::npos) << e;
}

// A bare "f" or "v" is a statement without its words, not a line to skip.
TEST(ObjLoader, RejectsAFaceOrVertexLineWithNothingOnIt) {
  std::string e = test::obj_error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf\n");
  EXPECT_NE(e.find("bad.obj:5: a face needs at least 3 vertices, this one has 0"), std::string::npos)
      << e;
  e = test::obj_error_of("v 0 0 0\nv 1 0 0\nv\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(e.find("bad.obj:3: a 'v' line needs three coordinates"), std::string::npos) << e;
}

// tinyobjloader reads a '#' on a face line as vertex index 0; the comment is
// the face's own business, as on every other line.
TEST(ObjLoader, AcceptsACommentAtTheEndOfAFaceLine) {
  const LoadedMesh m = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3 # the quad\nf 2 4 1#no space\n", "x.obj");
  ASSERT_EQ(m.mesh.face_count(), 2u);
  EXPECT_EQ(m.mesh.face_size(0), 4u);
  EXPECT_EQ(m.mesh.face(0)[2], 3u);
  EXPECT_EQ(m.mesh.face(1)[2], 0u);
  EXPECT_EQ(m.mesh.face_lines[1], 6u);
}

TEST(ObjLoader, RejectsBinaryData) {
  std::string garbage = "v 0 0 0\n";
  garbage += std::string("\x7f" "ELF\x02\x01\x01\x00\x00", 9);
  EXPECT_NE(test::obj_error_of(garbage).find("binary"), std::string::npos);
}

TEST(ObjLoader, RejectsAFileWithoutFaces) {
  EXPECT_NE(test::obj_error_of("v 0 0 0\nv 1 0 0\n").find("no faces"), std::string::npos);
  EXPECT_NE(test::obj_error_of("").find("no faces"), std::string::npos);
}

TEST(ObjLoader, RejectsMissingFilesAndDirectories) {
  EXPECT_THROW(load_obj("/nonexistent/mesh.obj"), InputError);
  EXPECT_THROW(load_obj(test::source_path("scenes")), InputError);
}

TEST(ObjLoader, ToleratesCrlfBomTabsAndComments) {
  LoadedMesh m = parse_obj("\xEF\xBB\xBFv 0 0 0\r\nv\t1 0 0 # x\r\nv 0 1 0\r\nf 1 2 3\r\n", "x.obj");
  EXPECT_EQ(m.mesh.face_count(), 1u);
  EXPECT_EQ(m.mesh.positions[1], glm::vec3(1, 0, 0));
}

TEST(ObjLoader, DropsDegenerateFacesAndRepeatedIndices) {
  // Face 2 repeats a vertex consecutively (repaired), face 3 has zero area
  // (dropped), face 4 collapses to two vertices (dropped).
  LoadedMesh m = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 1 1 0\nf 1 2 3\nf 2 5 5 3\nf 1 2 4\nf 1 1 2\n",
      "x.obj");
  EXPECT_EQ(m.mesh.face_count(), 2u);
  EXPECT_EQ(m.diagnostics.repeated_indices_removed, 2u);
  EXPECT_EQ(m.diagnostics.degenerate_faces_dropped, 2u);
  EXPECT_EQ(m.diagnostics.unreferenced_vertices, 1u);  // vertex 4 only served the dropped face
}

TEST(ObjLoader, RejectsAMeshWhoseFacesAreAllDegenerate) {
  EXPECT_NE(test::obj_error_of("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n").find("degenerate"),
            std::string::npos);
}

TEST(ObjLoader, WeldsEqualPositionsUnlessAskedNotTo) {
  const std::string two_triangles = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                    "f 1 2 3\nf 4 6 5\n";
  LoadedMesh welded = parse_obj(two_triangles, "x.obj");
  EXPECT_EQ(welded.diagnostics.welded_vertices, 2u);
  EXPECT_EQ(welded.mesh.face(1)[0], 1u);  // vertex 4 became vertex 2
  LoadedMesh apart = parse_obj(two_triangles, "x.obj", ObjLoadOptions{false});
  EXPECT_EQ(apart.mesh.face(1)[0], 3u);
}

TEST(ObjLoader, KeepsAThousandVertexFace) {
  std::string text;
  for (int i = 0; i < 1000; ++i) {
    const double a = 2 * 3.14159265358979 * i / 1000;
    text.append("v ").append(std::to_string(std::cos(a))).append(" ");
    text.append(std::to_string(std::sin(a))).append(" 0\n");
  }
  text += "f";
  for (int i = 1; i <= 1000; ++i) text.append(" ").append(std::to_string(i));
  text += "\n";
  LoadedMesh m = parse_obj(text, "x.obj");
  EXPECT_EQ(m.mesh.face_size(0), 1000u);
  EXPECT_EQ(m.diagnostics.ngons, 1u);
}

TEST(ObjLoader, LoadsTheDeliberatelyBrokenMeshes) {
  LoadedMesh nonman = load_obj(test::mesh_path("catmark_nonman_edges.obj"));
  EXPECT_GT(nonman.mesh.face_count(), 0u);
  EXPECT_GT(nonman.diagnostics.degenerate_faces_dropped, 0u);
  LoadedMesh fan = load_obj(test::mesh_path("catmark_fan.obj"));
  EXPECT_EQ(fan.mesh.face_count(), 13u);
}

}  // namespace
}  // namespace smoothrt
