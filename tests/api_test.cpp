// The public API (include/smoothrt/smoothrt.h) against the paths the CLI
// takes: the same bytes, the same messages, and the face ids and normal
// indices only the API hands out.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "smoothrt/smoothrt.h"
#include "tessellate/obj_writer.h"
#include "tessellate/surface_pipeline.h"
#include "test_support.h"

namespace smoothrt {
namespace {

using test::mesh_path;
using test::read_file;
using test::run_smoothrt;

MeshArrays cube() {
  return {{-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1},
          {4, 4, 4, 4, 4, 4},
          {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 3, 7, 6, 2, 1, 2, 6, 5, 0, 4, 7, 3}};
}

TEST(Api, SaveImageWritesTheBytesOfTheCliRender) {
  const test::TempDir dir("api_save");
  const std::string mesh = mesh_path("bunny_hybrid.obj");
  const Image all = render(Scene::load(mesh), {.backend = "cpu", .width = 48, .height = 36,
                                               .level = 3});
  // A depth render has no ids: the misses must still save as +inf.
  const Image depth = render(Scene::load(mesh), {.backend = "cpu", .width = 48, .height = 36,
                                                 .level = 3, .aov = "depth"});
  for (const char* aov : {"color", "depth", "objid", "normal"}) {
    const std::string ext = std::string(aov) == "color" ? ".png" : ".exr";
    const std::string ours = dir.file(std::string("api_") + aov + ext);
    const std::string cli = dir.file(std::string("cli_") + aov + ext);
    save_image(std::string(aov) == "depth" ? depth : all, ours, aov);
    const auto r = run_smoothrt("render " + mesh + " --backend cpu --width 48 --height 36 "
                                "--level 3 --quiet --aov " + aov + " -o " + cli);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_file(ours), read_file(cli)) << aov;
  }
}

TEST(Api, ASingleAovRendersOnlyWhatItNeeds) {
  const Image depth = render(Scene::from_mesh(cube()), {.backend = "cpu", .width = 20,
                                                        .height = 15, .aov = "depth"});
  EXPECT_EQ(depth.depth.size(), 20u * 15u);
  EXPECT_TRUE(depth.color.empty() && depth.normal.empty() && depth.primid.empty());
  const Image all = render(Scene::from_mesh(cube()), {.backend = "cpu", .width = 20, .height = 15});
  EXPECT_EQ(all.depth, depth.depth);  // the same hits, whatever else was traced
  try {
    save_image(depth, "unused.png", "color");
    FAIL() << "an image without colour cannot be saved as colour";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unused.png: the image has no color (render it with aov \"color\" or \"all\")");
  }
}

TEST(Api, FaceIdsNameTheFacesAsGivenAcrossDroppedOnes) {
  // Face 1 is degenerate and face 3 repeats face 0: both are dropped, and the
  // ids of the rest still count them.
  const std::vector<float> p{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0.5f, 0};
  const std::vector<std::uint32_t> sizes{4, 3, 3, 4};
  const std::vector<std::uint32_t> corners{0, 1, 2, 3, 1, 1, 2, 1, 4, 2, 1, 2, 3, 0};
  const SmoothMesh m = smooth(p, sizes, corners, {.level = 2, .smoothing = "flat"});
  EXPECT_EQ(m.face_ids, (std::vector<std::uint32_t>{0, 0, 2}));
  EXPECT_EQ(m.report.input_faces, 2u);  // the faces smoothed, after the repairs
  EXPECT_EQ(m.report.quads, 1u);
  EXPECT_EQ(m.report.triangles, 1u);
  auto warned = [&](const char* what) {
    for (const std::string& w : m.report.warnings)
      if (w.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned("degenerate face(s) dropped"));
  EXPECT_TRUE(warned("duplicate face(s) dropped"));
}

TEST(Api, NormalIndicesKeepPositionsSharedAndSplittingGivesTheSameCorners) {
  const std::string mesh = mesh_path("catmark_pawn_creased.obj");
  const SmoothMesh shared = smooth_file(mesh, {.level = 2, .normal_indices = true});
  const SmoothMesh split = smooth_file(mesh, {.level = 2});
  ASSERT_FALSE(shared.normal_triangles.empty());  // the creases need normals of their own
  EXPECT_TRUE(split.normal_triangles.empty());
  EXPECT_GT(split.positions.size(), shared.positions.size());
  ASSERT_EQ(split.triangles.size(), shared.triangles.size());
  EXPECT_EQ(split.face_ids, shared.face_ids);
  for (std::size_t c = 0; c < split.triangles.size(); ++c) {
    const std::uint32_t v = shared.triangles[c], n = shared.normal_triangles[c];
    const std::uint32_t s = split.triangles[c];
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(split.positions[3 * s + a], shared.positions[3 * v + a]) << c;
      ASSERT_EQ(split.normals[3 * s + a], shared.normals[3 * n + a]) << c;
    }
  }
}

TEST(Api, WriteObjOfSmoothFileIsTheInternalPipelinesObj) {
  // smooth_file -> arrays -> write_obj against the pipeline the scene build
  // uses (build_surface_from_file -> format_obj), not through the API.
  const test::TempDir dir("api_obj");
  const std::string mesh = mesh_path("catmark_pawn_creased.obj");
  SurfaceOptions options;
  options.level = 3;
  const std::string expected = format_obj(build_surface_from_file(mesh, options).mesh, "x");
  write_obj(smooth_file(mesh, {.level = 3, .normal_indices = true}), dir.file("api.obj"), "x");
  EXPECT_EQ(read_file(dir.file("api.obj")), expected);
}

TEST(Api, OptionValuesOutsideTheChoicesAreInputErrorsNamingTheOption) {
  auto message = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message([] { (void)smooth(cube(), {.smoothing = "loop"}); }),
            "smoothing: 'loop' is not one of flat | bezier | pn | auto");
  EXPECT_EQ(message([] { (void)render(Scene::from_mesh(cube()), {.backend = "gpu"}); }),
            "backend: 'gpu' is not one of auto | vulkan | cpu");
  EXPECT_EQ(message([] { (void)render(Scene::from_mesh(cube()), {.width = 0}); }),
            "width: 0 is outside 1 to 16384");
  EXPECT_EQ(message([] { (void)smooth(cube(), {.level = 300}); }).find("300") != std::string::npos,
            true);
  // Scene::from_mesh checks the arrays as smooth() does, before they become OBJ text.
  EXPECT_EQ(message([] { (void)Scene::from_mesh({}, "cube"); }), "cube: no faces");
  MeshArrays bad = cube();
  bad.face_vertices[5] = 9;
  EXPECT_EQ(message([&] { (void)Scene::from_mesh(bad); }), "mesh: face 1 uses vertex 9 of 8");
}

TEST(Api, SceneJsonTextResolvesMeshesAgainstItsFolder) {
  const std::string json =
      R"({"image": {"width": 16, "height": 12},
          "objects": [{"mesh": "catmark_cube.obj", "level": 2}]})";
  const Image image = render(Scene::parse(json, test::source_path("scenes/meshes")),
                             {.backend = "cpu"});
  EXPECT_EQ(image.width, 16u);
  EXPECT_NE(image.stats_json.find("\"triangles\": 48"), std::string::npos);
  try {
    (void)Scene::parse("{\"objects\": 3}", ".", "mine.json");
    FAIL() << "a bad scene is refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("./mine.json:1: /objects", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace smoothrt
