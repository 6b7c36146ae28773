// `smoothrt tessellate` seen from outside: output, summary, exit codes.
#include <gtest/gtest.h>

#include "image/image_io.h"
#include "mesh/obj_loader.h"
#include "test_support.h"

namespace smoothrt {
namespace {

TEST(CliTessellate, WritesTheSmoothMeshWithNormals) {
  test::TempDir dir("tess_ok");
  const std::string out = dir.file("cube.obj");
  auto r = test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") + " -o " + out +
                              " --level 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("192 triangles"), std::string::npos) << r.output;
  const std::string text = test::read_file(out);
  std::size_t v = 0, vn = 0, f = 0;
  for (std::size_t pos = 0; pos < text.size(); pos = text.find('\n', pos) + 1) {
    if (text.compare(pos, 2, "v ") == 0) ++v;
    if (text.compare(pos, 3, "vn ") == 0) ++vn;
    if (text.compare(pos, 2, "f ") == 0) ++f;
    if (text.find('\n', pos) == std::string::npos) break;
  }
  EXPECT_EQ(v, 8u + 12u * 3u + 6u * 9u);  // each shared vertex once
  EXPECT_EQ(vn, v);
  EXPECT_EQ(f, 192u);
  // The output reads back as a closed mesh of the same size.
  LoadedMesh back = load_obj(out, ObjLoadOptions{false});
  EXPECT_EQ(back.mesh.face_count(), 192u);
  EXPECT_EQ(back.diagnostics.welded_vertices, 0u);
}

struct BadInput {
  const char* name;
  const char* text;
  const char* expected;  // part of the message
};

TEST(CliTessellate, BadInputExitsWithTwoNamesTheLineAndWritesNothing) {
  const BadInput cases[] = {
      {"short_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "short_face.obj:4:"},
      {"index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "index_zero.obj:4:"},
      {"too_large.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "too_large.obj:4:"},
      {"negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -5\n", "negative.obj:4:"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan.obj:2:"},
      {"no_faces.obj", "v 0 0 0\n", "no faces"},
      {"binary.obj", "\x7f\x45LF\x01\x01\x01", "binary"},
  };
  test::TempDir dir("tess_bad");
  test::TempDir out_dir("tess_bad_out");
  for (const BadInput& c : cases) {
    const std::string input = dir.write(c.name, c.text);
    auto r = test::run_smoothrt("tessellate " + input + " -o " + out_dir.file("out.obj"));
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_TRUE(out_dir.empty()) << c.name << " left a file behind";
  }
  auto missing = test::run_smoothrt("tessellate /nonexistent/x.obj -o " + out_dir.file("o.obj"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent/x.obj"), std::string::npos);
  auto directory = test::run_smoothrt("tessellate " + test::source_path("scenes") + " -o " +
                                      out_dir.file("o.obj"));
  EXPECT_EQ(directory.exit_code, 2);
  auto bad_dir = test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") +
                                    " -o /nonexistent/dir/o.obj");
  EXPECT_EQ(bad_dir.exit_code, 2);
  EXPECT_NE(bad_dir.output.find("does not exist"), std::string::npos) << bad_dir.output;
  auto bad_level = test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") +
                                      " -o " + out_dir.file("o.obj") + " --level 0");
  EXPECT_EQ(bad_level.exit_code, 2);
  auto huge_level = test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") +
                                       " -o " + out_dir.file("o.obj") + " --level 257");
  EXPECT_EQ(huge_level.exit_code, 2);
  EXPECT_TRUE(out_dir.empty());
  // OBJ text is written under an OBJ name only (or to a device), so an image
  // of the same name is never overwritten with it.
  const std::string image = out_dir.write("o.png", "an image");
  for (const std::string& name : {image, out_dir.file("o")}) {
    auto r = test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") + " -o " + name);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find("name the output .obj"), std::string::npos) << r.output;
  }
  EXPECT_EQ(test::read_file(image), "an image");
  EXPECT_EQ(out_dir.count(), 1u);
  EXPECT_EQ(test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") +
                               " -o /dev/null --quiet")
                .exit_code,
            0);
}

TEST(CliTessellate, ToleratedProblemsAreWarnedAboutOnOneLineEach) {
  test::TempDir dir("tess_warn");
  auto r = test::run_smoothrt("tessellate " + test::mesh_path("catmark_nonman_edges.obj") +
                              " -o " + dir.file("o.obj") + " --level 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos);
  EXPECT_NE(r.output.find("non-manifold"), std::string::npos);
}

TEST(CliTessellate, UsageErrorsExitWithTwo) {
  EXPECT_EQ(test::run_smoothrt("tessellate").exit_code, 2);
  EXPECT_EQ(test::run_smoothrt("frobnicate").exit_code, 2);
  EXPECT_EQ(test::run_smoothrt("tessellate x.obj -o y.obj --smoothing wavy").exit_code, 2);
  EXPECT_EQ(test::run_smoothrt("--help").exit_code, 0);
  EXPECT_EQ(test::run_smoothrt("tessellate --help").exit_code, 0);
  auto v = test::run_smoothrt("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("smoothrt 0."), std::string::npos);
}

}  // namespace
}  // namespace smoothrt
