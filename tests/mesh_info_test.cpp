// `smoothrt info MESH [--json]` (issue 15): the figures a user checks before
// a big render, computed from the mesh as render would load it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mesh/obj_tag_count.h"
#include "mesh_file_writers.h"
#include "scene/scene_size_estimate.h"
#include "tessellate/surface_pipeline.h"
#include "test_support.h"

namespace smoothrt {
namespace {

using test::contains;

nlohmann::json info_json(const std::string& args) {
  auto r = test::run_smoothrt("info " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output);
}

TEST(MeshInfo, CountsSmoothingGroupsAndCreaseTagsOfAnObj) {
  const ObjTagCounts t = count_obj_tags(
      "v 0 0 0\ns 1\nf 1 2 3\ns 2\n  s 1\ns off\ns 0\nt crease 2/1/0 0 1 2.0\n"
      "t crease 3/1/0 1 2 3 1.0\nt interpolateboundary 1/0/0 1\n# s 5\nsmooth 3\n");
  EXPECT_EQ(t.smoothing_statements, 5u);
  EXPECT_EQ(t.smoothing_groups, 2u);
  EXPECT_EQ(t.smoothing_off, 2u);
  EXPECT_EQ(t.crease_tags, 2u);
  EXPECT_EQ(t.crease_edges, 3u);
}

TEST(MeshInfo, ReportsFacesByKindEdgesAndBoundsOfAPly) {
  test::TempDir dir("info_ply");
  // A quad, a pentagon and a triangle sharing three edges, and a fin of two
  // triangles on the quad's edge 1-4: that edge has three faces.
  PolyMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0},    {2, 1, 0},    {1, 1, 0},
                 {0, 1, 0}, {1, 2, 0}, {1, 0.5f, 1}, {1, 0.5f, -2}};
  const std::uint32_t quad[] = {0, 1, 4, 5}, pentagon[] = {1, 2, 3, 6, 4}, tri[] = {5, 4, 6},
                      fin[] = {1, 7, 4};
  m.add_face(quad);
  m.add_face(pentagon);
  m.add_face(tri);
  m.add_face(fin);
  const std::string ply = dir.write("m.ply", test::ply_ascii(m));
  const nlohmann::json j = info_json(ply);
  EXPECT_EQ(j["format"], "ply");
  // Vertex 8 is used by no face: assimp's JoinIdenticalVertices drops it.
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["unreferenced_vertices"], 0);
  EXPECT_EQ(j["faces"]["total"], 4);
  EXPECT_EQ(j["faces"]["triangles"], 2);
  EXPECT_EQ(j["faces"]["quads"], 1);
  EXPECT_EQ(j["faces"]["ngons"], 1);
  EXPECT_EQ(j["edges"]["total"], 11);
  EXPECT_EQ(j["edges"]["nonmanifold"], 1);
  EXPECT_EQ(j["edges"]["boundary"], 8);  // the outline's 6, the fin's 2
  EXPECT_TRUE(j["smoothing_groups"].is_null());
  EXPECT_EQ(j["bounds"]["min"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(j["bounds"]["max"], nlohmann::json::array({2.0, 2.0, 1.0}));  // vertex 8 unused
}

TEST(MeshInfo, GivesTheTrianglesAndMemoryOfEveryLevel) {
  const std::string mesh = test::mesh_path("bunny_1k_quad.obj");
  const nlohmann::json j = info_json(mesh);
  EXPECT_EQ(j["faces"]["quads"], 1002);
  ASSERT_EQ(j["levels"].size(), 7u);
  std::uint32_t level = 1;
  for (const nlohmann::json& row : j["levels"]) {
    const std::uint64_t triangles = 1002ull * 2 * level * level;
    EXPECT_EQ(row["level"], level);
    EXPECT_EQ(row["triangles"], triangles);
    EXPECT_EQ(row["host_bytes"], triangles * kBytesPerTriangleEstimate);
    SceneCounts counts;
    counts.triangles = triangles;
    EXPECT_EQ(row["device_bytes"], estimate_scene_bytes(counts));
    level *= 2;
  }
  EXPECT_EQ(j["render"]["level"], kDefaultLevel);
  EXPECT_EQ(j["render"]["triangles"], 128256);  // what render builds (CliProgress checks it too)
  EXPECT_EQ(j["edges"]["boundary"], 0);
  EXPECT_EQ(j["smoothing_groups"]["groups"], 0);

  const nlohmann::json flat = info_json(mesh + " --smoothing flat --level 4");
  EXPECT_EQ(flat["smoothing"], "flat");
  EXPECT_EQ(flat["render"]["triangles"], 2004);
  EXPECT_EQ(flat["levels"][6]["triangles"], 2004);  // flat ignores the level
}

TEST(MeshInfo, PrintsTheFiguresAsText) {
  test::TempDir dir("info_text");
  const std::string obj =
      dir.write("t.obj",
                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\ns 1\nf 1 2 3 4\ns 2\nf 1 2 5\n"
                "t crease 2/1/0 0 1 2.0\n");
  auto r = test::run_smoothrt("info " + obj + " --level 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line :
       {"faces             2: 1 triangles, 1 quads, 0 n-gons",
        "smoothing groups  2 (2 's' lines, 0 off)", "crease tags       1 (1 edges)",
        "edges             6: 5 boundary, 0 non-manifold", "min (0, 0, 0), max (1, 1, 1)",
        "render at level 2: 12 triangles"})
    EXPECT_TRUE(contains(r.output, line)) << line << "\n" << r.output;
}

TEST(MeshInfo, BadInputIsExitTwoNamingTheFile) {
  test::TempDir dir("info_bad");
  for (const auto& [name, bytes] :
       {std::pair{"e.ply", std::string()}, std::pair{"b.obj", std::string("v 0 0 0\nf 1 2 3\n")},
        std::pair{"x.xyz", std::string("x")}}) {
    const std::string path = dir.write(name, bytes);
    auto r = test::run_smoothrt("info " + path);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_TRUE(contains(r.output, path)) << r.output;
  }
}

}  // namespace
}  // namespace smoothrt
