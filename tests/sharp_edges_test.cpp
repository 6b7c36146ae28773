// Sharp edges (SPEC section 8): what marks an edge sharp, and the surface
// that follows — one curve per crease, normals split by side — against
// shapes checked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "mesh/obj_loader.h"
#include "mesh_fixtures.h"
#include "scene/scene_parser.h"
#include "smooth/sharp_edges.h"
#include "smooth/smooth_surface.h"
#include "tessellate/surface_pipeline.h"
#include "test_support.h"

namespace smoothrt {
namespace {

std::size_t sharp_count(const std::string& obj, SharpEdgeOptions options = {}) {
  LoadedMesh m = parse_obj(obj, "x.obj");
  MeshDiagnostics diag;
  const HalfEdgeMesh topo = analyse_input_topology(m.mesh, diag);
  find_sharp_edges(m.mesh, topo, options, diag);
  return diag.sharp_edges;
}

SurfaceOptions creased(double degrees, std::uint32_t level = 4,
                       SmoothingMode mode = SmoothingMode::Auto) {
  SurfaceOptions o;
  o.level = level;
  o.smooth.mode = mode;
  o.smooth.sharp.crease_angle_degrees = degrees;
  return o;
}

TriMesh tessellated(const std::string& obj, const SurfaceOptions& options) {
  return build_surface_from_text(obj, "x.obj", options).mesh;
}

// The distinct normals each position carries over the triangles that use it.
std::map<std::uint32_t, std::vector<glm::vec3>> normals_by_position(const TriMesh& mesh) {
  std::map<std::uint32_t, std::vector<glm::vec3>> out;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      auto& list = out[mesh.triangles[t][c]];
      const glm::vec3 n = mesh.normals[mesh.normal_index(t)[c]];
      bool seen = false;
      for (const glm::vec3& m : list) seen = seen || glm::dot(m, n) > 1.0f - 1e-6f;
      if (!seen) list.push_back(n);
    }
  return out;
}

const std::string kCubeObj = test::read_file(test::mesh_path("catmark_cube.obj"));

// --- what is sharp ---------------------------------------------------------

TEST(ObjLoader, ReadsTheSmoothingGroupOfEveryFace) {
  LoadedMesh m = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\ns 1\nf 1 3 4\ns off\nf 1 2 4\ns 0\n"
      "f 2 3 4\ns 7\nf 4 3 1\n",
      "x.obj", {false, true});
  ASSERT_EQ(m.mesh.face_count(), 5u);
  EXPECT_EQ(m.mesh.smoothing_group(0), kDefaultSmoothingGroup);
  EXPECT_EQ(m.mesh.smoothing_group(1), 1u);
  EXPECT_EQ(m.mesh.smoothing_group(2), kSmoothingOff);
  EXPECT_EQ(m.mesh.smoothing_group(3), kSmoothingOff);
  EXPECT_EQ(m.mesh.smoothing_group(4), 7u);
}

TEST(ObjLoader, ReadsCreaseTagsAsZeroBasedVertexPairsOfPositiveSharpness) {
  LoadedMesh m = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
      "t crease 4/1/0 0 1 1 2 2.0\nt crease 2/1/0 2 3 0\nt crease 4/2/0 3 0 0 2 0 10\n"
      "t interpolateboundary 1/0/0 1\n",
      "x.obj");
  ASSERT_EQ(m.mesh.creases.size(), 3u);  // sharpness 0 is no crease
  EXPECT_EQ(m.mesh.creases[0].vertices, (std::array<std::uint32_t, 2>{0, 1}));
  EXPECT_EQ(m.mesh.creases[1].vertices, (std::array<std::uint32_t, 2>{1, 2}));
  EXPECT_EQ(m.mesh.creases[2].vertices, (std::array<std::uint32_t, 2>{0, 2}));
  EXPECT_EQ(m.mesh.creases[2].line, 8u);
}

TEST(ObjLoader, RejectsBadSmoothingAndCreaseStatementsNamingTheLine) {
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  std::string e = test::obj_error_of(quad + "s smooth\n");
  EXPECT_NE(e.find("bad.obj:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("smoothing group"), std::string::npos) << e;
  e = test::obj_error_of(quad + "t crease 2/1/0 0 4 1.0\n");
  EXPECT_NE(e.find("bad.obj:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = test::obj_error_of(quad + "\nt crease 2/1/0 0 x 1.0\n");
  EXPECT_NE(e.find("bad.obj:7:"), std::string::npos) << e;
  e = test::obj_error_of(quad + "t crease 3/1/0 0 1 2 1.0\n");
  EXPECT_NE(e.find("pairs"), std::string::npos) << e;
}

TEST(SharpEdges, ACreaseAngleMarksTheCubesTwelveEdgesOnlyBelowNinetyDegrees) {
  EXPECT_EQ(sharp_count(kCubeObj, {89.0, true}), 12u);
  EXPECT_EQ(sharp_count(kCubeObj, {91.0, true}), 0u);
  EXPECT_EQ(sharp_count(kCubeObj), 0u);  // no angle, no groups, no tags: all smooth
}

TEST(SharpEdges, SmoothingGroupsMarkEdgesBetweenGroupsAndAroundFacesWithSmoothingOff) {
  // catmark_cube's faces in order: top (z = 1), side, bottom, three sides.
  auto with_groups = [](const std::vector<std::string>& groups) {
    std::string obj, faces;
    std::istringstream in(kCubeObj);
    std::string line;
    std::size_t f = 0;
    while (std::getline(in, line)) {
      if (line.rfind("f ", 0) == 0) obj += "s " + groups[f++] + "\n";
      obj += line + "\n";
    }
    return obj;
  };
  EXPECT_EQ(sharp_count(with_groups({"1", "1", "1", "1", "1", "1"})), 0u);
  // Top and bottom in group 2: their 4 + 4 edges against the sides.
  EXPECT_EQ(sharp_count(with_groups({"2", "1", "2", "1", "1", "1"})), 8u);
  // One face with smoothing off: its four edges, even against its own group number.
  EXPECT_EQ(sharp_count(with_groups({"off", "1", "1", "1", "1", "1"})), 4u);
  EXPECT_EQ(sharp_count(with_groups({"1", "2", "3", "4", "5", "6"})), 12u);
  EXPECT_EQ(sharp_count(with_groups({"1", "2", "3", "4", "5", "6"}), {std::nullopt, false}), 0u);
}

TEST(SharpEdges, ATagNamingTwoVerticesWithoutAnEdgeIsWarnedAboutAndIgnored) {
  LoadedMesh m = parse_obj(kCubeObj + "t crease 2/1/0 0 5 1\n", "x.obj");
  MeshDiagnostics diag;
  build_surface(m.mesh, SurfaceOptions{}, diag);
  EXPECT_EQ(diag.sharp_edges, 0u);
  ASSERT_EQ(diag.unmatched_creases, 1u);
  bool warned = false;
  for (const std::string& w : diag.warnings()) warned |= w.find("line 15") != std::string::npos;
  EXPECT_TRUE(warned);
}

// --- the surface they make -------------------------------------------------

TEST(Creases, ACubeWithEveryEdgeSharpIsFlatFacedWithConstantNormals) {
  // Every corner's normal is its own face's, every edge a straight crease
  // (three sharp edges meet at each corner), so each patch is its square.
  const TriMesh mesh = tessellated(kCubeObj, creased(30.0, 5));
  ASSERT_FALSE(mesh.normal_indices.empty());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3 v = mesh.triangles[t], n = mesh.normal_index(t);
    const glm::vec3 face = glm::normalize(glm::cross(mesh.positions[v[1]] - mesh.positions[v[0]],
                                                     mesh.positions[v[2]] - mesh.positions[v[0]]));
    for (int c = 0; c < 3; ++c)
      ASSERT_GT(glm::dot(mesh.normals[n[c]], face), 1.0f - 1e-6f) << "triangle " << t;
    // On the cube: |z| = 1 or on a side plane |x| + |y| = sqrt 2.
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 p = mesh.positions[v[c]];
      const bool on_cap = std::abs(std::abs(p.z) - 1.0f) < 1e-5f;
      const bool on_side = std::abs(std::abs(p.x) + std::abs(p.y) - 1.41421356f) < 1e-5f;
      ASSERT_TRUE(on_cap || on_side) << p.x << " " << p.y << " " << p.z;
    }
  }
  // Three normals per corner, two per edge sample, one inside.
  const auto by_position = normals_by_position(mesh);
  std::size_t three = 0, two = 0;
  for (const auto& [v, list] : by_position) {
    three += list.size() == 3;
    two += list.size() == 2;
  }
  EXPECT_EQ(three, 8u);
  EXPECT_EQ(two, 12u * 4u);
}

TEST(Creases, CatmarkCubeCreases0SplitsItsNormalsAlongTheTwoTaggedEdgesOnly) {
  // Tags: edges 0-1 and 1-3 (0-based). Vertex 1 has both, so the top face
  // (normal +z) and the two side faces meeting there (normals
  // (0.707, -0.707, 0) and (0.707, 0.707, 0), mean +x) each keep their own;
  // vertices 0 and 3 end a crease inside a smooth surface and keep one.
  const std::uint32_t L = 6;
  const TriMesh mesh = tessellated(test::read_file(test::mesh_path("catmark_cube_creases0_tagged.obj")),
                                   [&] { SurfaceOptions o; o.level = L; return o; }());
  const auto by_position = normals_by_position(mesh);
  std::size_t split = 0;
  for (const auto& [v, list] : by_position) split += list.size() > 1;
  EXPECT_EQ(split, 2 * (L - 1) + 1);
  const auto& at1 = by_position.at(1);
  ASSERT_EQ(at1.size(), 2u);
  for (const glm::vec3& n : at1) {
    const bool up = glm::dot(n, glm::vec3(0, 0, 1)) > 1 - 1e-6f;
    const bool out = glm::dot(n, glm::vec3(1, 0, 0)) > 1 - 1e-6f;
    EXPECT_TRUE(up || out) << n.x << " " << n.y << " " << n.z;
  }
  EXPECT_EQ(by_position.at(0).size(), 1u);
  EXPECT_EQ(by_position.at(3).size(), 1u);
  test::expect_watertight(mesh, "catmark_cube_creases0");

  // Points 0, 1, 3 lie on the circle of radius sqrt 2 about (0, 0, 1): the
  // crease runs through vertex 1 along that circle's tangent, +-y, in z = 1.
  MeshDiagnostics diag;
  LoadedMesh m = parse_obj(test::read_file(test::mesh_path("catmark_cube_creases0_tagged.obj")), "x.obj");
  const SmoothSurface s = build_smooth_surface(m.mesh, analyse_input_topology(m.mesh, diag), {});
  std::size_t checked = 0;
  for (std::size_t e = 0; e < s.curves.size(); ++e) {
    const auto ends = s.topology.edge_vertices[e];
    if (!s.curves[e].sharp) continue;
    const glm::dvec3 handle = ends[0] == 1 ? s.curves[e].points[1] : s.curves[e].points[2];
    const glm::dvec3 d = handle - s.patches.positions[1];
    EXPECT_NEAR(d.x, 0.0, 1e-12);
    EXPECT_NEAR(d.z, 0.0, 1e-12);
    EXPECT_GT(std::abs(d.y), 0.3);
    ++checked;
  }
  EXPECT_EQ(checked, 2u);
}

void expect_capped_cylinder(const std::string& obj, const std::string& name) {
  const TriMesh mesh = tessellated(obj, creased(45.0, 6));
  test::expect_watertight(mesh, name);
  std::size_t rim = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 p = mesh.positions[mesh.triangles[t][c]];
      const glm::vec3 n = mesh.normals[mesh.normal_index(t)[c]];
      const float r = std::hypot(p.x, p.y);
      const bool on_rim = std::abs(std::abs(p.z) - 1.0f) < 1e-6f && r > 0.9f;
      if (on_rim) {
        ++rim;
        EXPECT_NEAR(r, 1.0f, 1e-5f) << name << ": the rim stays on its circle";
      }
      // A cap's normal is its own, the side's horizontal all the way to the rim.
      const bool cap_triangle = std::abs(mesh.positions[mesh.triangles[t][0]].z -
                                         mesh.positions[mesh.triangles[t][1]].z) < 1e-6f &&
                                std::abs(mesh.positions[mesh.triangles[t][0]].z -
                                         mesh.positions[mesh.triangles[t][2]].z) < 1e-6f &&
                                std::abs(std::abs(p.z) - 1.0f) < 1e-6f;
      if (cap_triangle)
        EXPECT_GT(std::abs(n.z), 1.0f - 1e-6f) << name;
      else
        EXPECT_LT(std::abs(n.z), 1e-5f) << name;
    }
  EXPECT_GT(rim, 0u);
}

TEST(Creases, ACappedCylindersRimStaysACircleAndItsSideSmooth) {
  expect_capped_cylinder(test::capped_cylinder_obj(12), "n-gon caps");
  expect_capped_cylinder(test::capped_cylinder_obj(12, true), "triangle-fan caps");
  // Without the crease a rim vertex has one normal, the mean of its two side
  // quads' (horizontal, cos 15 deg out along it) and the cap's (-z).
  const auto smooth = normals_by_position(tessellated(test::capped_cylinder_obj(12), {}));
  ASSERT_EQ(smooth.at(0).size(), 1u);
  const double c15 = std::cos(std::numbers::pi / 12.0);
  EXPECT_NEAR(smooth.at(0)[0].z, -1.0 / std::sqrt(4.0 * c15 * c15 + 1.0), 1e-6);
  const auto sharp = normals_by_position(tessellated(test::capped_cylinder_obj(12), creased(45.0)));
  EXPECT_EQ(sharp.at(0).size(), 2u);
}

TEST(Creases, CreasedMeshesStayWatertightInEveryMode) {
  const std::vector<std::pair<std::string, std::string>> meshes = {
      {"cube", kCubeObj},
      {"catmark_cube_creases0", test::read_file(test::mesh_path("catmark_cube_creases0_tagged.obj"))},
      {"cylinder", test::capped_cylinder_obj(10)},
      {"fan cylinder", test::capped_cylinder_obj(9, true)},
      {"bunny_hybrid", test::read_file(test::mesh_path("bunny_hybrid.obj"))},
      {"bunny_1k_quad", test::read_file(test::mesh_path("bunny_1k_quad.obj"))},
      {"bunny_1k_tri", test::read_file(test::mesh_path("bunny_1k_tri.obj"))},
      {"pyramid", test::read_file(test::mesh_path("catmark_pyramid.obj"))}};
  for (const auto& [name, obj] : meshes)
    for (SmoothingMode mode : {SmoothingMode::Auto, SmoothingMode::Bezier, SmoothingMode::Pn}) {
      const TriMesh mesh = tessellated(obj, creased(35.0, 4, mode));
      test::expect_watertight(mesh, name + " " + to_string(mode));
    }
}

TEST(Creases, TheBunnysCreasesSplitNormalsOnlyWhereTheyAreSharp) {
  // Without sharp edges nothing is split and tessellate's normals keep the
  // index of their vertex, exactly as before.
  const std::string bunny = test::read_file(test::mesh_path("bunny_hybrid.obj"));
  EXPECT_TRUE(tessellated(bunny, SurfaceOptions{}).normal_indices.empty());
  const TriMesh mesh = tessellated(bunny, creased(40.0, 3));
  MeshDiagnostics diag;
  LoadedMesh m = parse_obj(bunny, "x.obj");
  build_surface(m.mesh, creased(40.0, 3), diag);
  ASSERT_GT(diag.sharp_edges, 10u);
  std::size_t split = 0;
  for (const auto& [v, list] : normals_by_position(mesh)) split += list.size() > 1;
  EXPECT_GE(split, diag.sharp_edges * 2);  // the L - 1 = 2 samples of each sharp edge
  EXPECT_LE(split, diag.sharp_edges * 2 + m.mesh.positions.size());
}

// --- geometric normals -----------------------------------------------------

TEST(GeometricNormals, ShowTheCubesSeamsThatInterpolatedNormalsHide) {
  // METHOD.md: across a seam of the smoothed cube the two patches' true
  // normals differ by up to 6.3 degrees; the interpolated ones agree.
  auto widest_seam = [](NormalsMode normals) {
    SurfaceOptions o;
    o.level = 16;
    o.normals = normals;
    double widest = 0.0;
    for (const auto& [v, list] : normals_by_position(tessellated(kCubeObj, o)))
      for (const glm::vec3& a : list)
        for (const glm::vec3& b : list)
          widest = std::max(widest, std::acos(std::min(1.0, double(glm::dot(a, b)))));
    return widest * 180.0 / std::numbers::pi;
  };
  EXPECT_LT(widest_seam(NormalsMode::Interpolated), 0.1);  // float rounding only
  EXPECT_NEAR(widest_seam(NormalsMode::Geometric), 6.3, 0.3);
}

TEST(GeometricNormals, AreNormalToTheFineTessellation) {
  // At level 32 the triangles around an interior vertex are nearly the
  // tangent plane: the true normal agrees with their mean within a degree.
  SurfaceOptions o;
  o.level = 32;
  o.normals = NormalsMode::Geometric;
  const std::string bunny = test::read_file(test::mesh_path("bunny_hybrid.obj"));
  const TriMesh mesh = tessellated(bunny, o);
  std::vector<glm::dvec3> around(mesh.positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 n = glm::cross(glm::dvec3(mesh.positions[t[1]] - mesh.positions[t[0]]),
                                    glm::dvec3(mesh.positions[t[2]] - mesh.positions[t[0]]));
    for (int c = 0; c < 3; ++c) around[t[c]] += n;
  }
  // Inside the patches only: on a seam the mean mixes two patches' planes.
  const auto by_position = normals_by_position(mesh);
  std::size_t checked = 0, off = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 7)
    for (int c = 0; c < 3; ++c) {
      if (by_position.at(mesh.triangles[t][c]).size() > 1) continue;
      const glm::dvec3 mean = glm::normalize(around[mesh.triangles[t][c]]);
      off += glm::dot(mean, glm::dvec3(mesh.normals[mesh.normal_index(t)[c]])) <
             std::cos(2.0 * std::numbers::pi / 180.0);
      ++checked;
    }
  EXPECT_GT(checked, 10000u);
  EXPECT_LT(double(off) / double(checked), 0.005);
}

// --- scene keys and the command line ---------------------------------------

TEST(SceneKeys, ReadCreaseAngleSmoothingGroupsAndNormalsPerObject) {
  const SceneDesc d = parse_scene(
      R"({"objects": [{"mesh": "a.obj", "crease_angle": 40, "smoothing_groups": false,
                       "normals": "geometric"}, {"mesh": "b.obj"}]})",
      "/tmp/s.json");
  EXPECT_EQ(d.objects[0].crease_angle, 40.0);
  EXPECT_FALSE(d.objects[0].smoothing_groups);
  EXPECT_EQ(d.objects[0].normals, NormalsMode::Geometric);
  EXPECT_FALSE(d.objects[1].crease_angle.has_value());
  EXPECT_TRUE(d.objects[1].smoothing_groups);
  auto error_of = [](const std::string& object) {
    try {
      parse_scene(R"({"objects": [{"mesh": "a.obj", )" + object + "}]}", "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(R"("crease_angle": 181)").find("/objects/0/crease_angle: must be an angle"),
            std::string::npos);
  EXPECT_NE(error_of(R"("normals": "shiny")").find("/objects/0/normals: unknown normals"),
            std::string::npos);
}

TEST(CliTessellate, WritesNormalsSplitAlongCreases) {
  test::TempDir dir("creases");
  const std::string out = dir.file("cube.obj");
  const auto r = test::run_smoothrt("tessellate " + test::mesh_path("catmark_cube.obj") + " -o " +
                                    out + " --level 4 --crease-angle 30 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = test::read_file(out);
  std::size_t v = 0, vn = 0;
  std::map<std::string, std::set<std::string>> normals_of_vertex;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    v += line.rfind("v ", 0) == 0;
    vn += line.rfind("vn ", 0) == 0;
    if (line.rfind("f ", 0) != 0) continue;
    std::istringstream refs(line.substr(2));
    std::string ref;
    while (refs >> ref) {
      const auto slash = ref.find("//");
      normals_of_vertex[ref.substr(0, slash)].insert(ref.substr(slash + 2));
    }
  }
  // 98 vertices (SharedEdgeVerticesAreWrittenOnce); two more normals per
  // corner, one more per edge sample: 98 + 8 * 2 + 12 * 3.
  EXPECT_EQ(v, 98u);
  EXPECT_EQ(vn, 150u);
  EXPECT_EQ(normals_of_vertex["1"].size(), 3u);  // a corner, three faces
}

TEST(CliRender, SharpEdgeOptionsAreCheckedAsUsage) {
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  EXPECT_EQ(test::run_smoothrt("render " + mesh + " --crease-angle 200 -o /tmp/x.png").exit_code,
            2);
  EXPECT_EQ(test::run_smoothrt("render " + mesh + " --normals shiny -o /tmp/x.png").exit_code, 2);
}

}  // namespace
}  // namespace smoothrt
