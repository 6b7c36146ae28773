// Control nets and the smooth surface against hand-derived values.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/obj_loader.h"
#include "smooth/smooth_surface.h"
#include "tessellate/surface_pipeline.h"
#include "tessellate/tessellator.h"
#include "test_support.h"

namespace smoothrt {
namespace {

SmoothSurface smooth(const PolyMesh& mesh, SmoothingMode mode = SmoothingMode::Auto) {
  MeshDiagnostics diag;
  const HalfEdgeMesh topo = analyse_input_topology(mesh, diag);
  SmoothOptions options;
  options.mode = mode;
  return build_smooth_surface(mesh, topo, options);
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(Smoothing, CubeBecomesSphereWithinThePapersDeviation) {
  // METHOD.md: the 6-quad cube stays within [0.98888, 1.01113] of the corner
  // radius and reaches both ends of that band; that is what 0.3505466 is for.
  LoadedMesh cube = load_obj(test::mesh_path("catmark_cube.obj"));
  SurfaceOptions options;
  options.smooth.mode = SmoothingMode::Bezier;
  options.level = 32;
  MeshDiagnostics diag;
  TriMesh mesh = build_surface(cube.mesh, options, diag);
  const double corner_radius = std::sqrt(3.0);  // corners at (+-sqrt2, 0, +-1) and (0, +-sqrt2, +-1)
  double lo = 1e9, hi = 0.0;
  for (const glm::vec3& p : mesh.positions) {
    const double r = glm::length(glm::dvec3(p)) / corner_radius;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GE(lo, 0.98888 - 1e-5);
  EXPECT_LE(hi, 1.01113 + 1e-5);
  EXPECT_NEAR(lo, 0.98888, 1e-4);
  EXPECT_NEAR(hi, 1.01113, 1e-4);
}

TEST(Smoothing, QuadEdgeHandlesFollowTheTangentScaleRule) {
  // A flat unit square: every blended normal is +z, so the edge handle is
  // exactly one tangent_scale of the edge along it, and the interior points sit
  // tangent_scale * sqrt(2) of the diagonal from their corner (0.496 of a side).
  PolyMesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.add_face(std::vector<std::uint32_t>{0, 1, 2, 3});
  const SmoothSurface s = smooth(square, SmoothingMode::Bezier);
  ASSERT_EQ(s.nets.quads.size(), 1u);
  const QuadPatch& q = s.nets.quads[0];
  const double k = kTangentScale;
  expect_near(q.c[0][0], {0, 0, 0}, 0, "corner 0");
  expect_near(q.c[3][0], {1, 0, 0}, 0, "corner 1");
  expect_near(q.c[3][3], {1, 1, 0}, 0, "corner 2");
  expect_near(q.c[0][3], {0, 1, 0}, 0, "corner 3");
  expect_near(q.c[1][0], {k, 0, 0}, 1e-15, "handle 0->1");
  expect_near(q.c[2][0], {1 - k, 0, 0}, 1e-15, "handle 1->0");
  expect_near(q.c[3][1], {1, k, 0}, 1e-15, "handle 1->2");
  expect_near(q.c[0][2], {0, 1 - k, 0}, 1e-15, "handle 3->0");
  // |diagonal| k sqrt2 = 2k along the unit diagonal (1,1)/sqrt2: sqrt2 k per axis.
  const double d = std::sqrt(2.0) * k;
  expect_near(q.c[1][1], {d, d, 0}, 1e-12, "interior near corner 0");
  expect_near(q.c[2][1], {1 - d, d, 0}, 1e-12, "interior near corner 1");
  expect_near(q.c[2][2], {1 - d, 1 - d, 0}, 1e-12, "interior near corner 2");
  expect_near(q.c[1][2], {d, 1 - d, 0}, 1e-12, "interior near corner 3");
  EXPECT_NEAR(q.c[1][1].x, 0.4957478, 1e-7);  // the 0.496 of METHOD.md: the rule as written
}

TEST(Smoothing, PnControlPointsMatchHandDerivedValues) {
  // One triangle P1=(0,0,0), P2=(1,0,0), P3=(0,1,0) whose vertex normals are
  // set by hand: N1 = (0,0,1), N2 = normalize(1,0,1), N3 = normalize(0,1,1).
  PatchMesh pm;
  pm.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const double s = 1.0 / std::sqrt(2.0);
  pm.normals = {{0, 0, 1}, {s, 0, s}, {0, s, s}};
  pm.face_vertices = {0, 1, 2};
  pm.corner_normals = {0, 1, 2};
  pm.face_offsets = {0, 3};
  pm.source_face = {0};
  HalfEdgeMesh topo = build_half_edge_mesh(pm.face_offsets, pm.face_vertices);
  SmartEdges se = build_smart_edges(pm, topo);
  auto curves = build_edge_curves(pm, topo, se, {}, kTangentScale);
  ControlNets nets = build_control_nets(pm, topo, se, curves, kTangentScale);
  ASSERT_EQ(nets.triangles.size(), 1u);
  const TriPatch& p = nets.triangles[0];
  // w12 = (P2-P1).N1 = 0 -> b210 = (2P1 + P2)/3 = (1/3, 0, 0).
  expect_near(p.b210, {1.0 / 3, 0, 0}, 1e-15, "b210");
  // w21 = (P1-P2).N2 = -s -> b120 = (2P2 + P1 + s N2)/3 = (2/3 + 1/6, 0, 1/6).
  expect_near(p.b120, {2.0 / 3 + 1.0 / 6, 0, 1.0 / 6}, 1e-15, "b120");
  // w23 = (P3-P2).N2 = -s -> b021 = (2P2 + P3 + s N2)/3 = ((2 + 1/2)/3, 1/3, 1/6).
  expect_near(p.b021, {2.5 / 3, 1.0 / 3, 1.0 / 6}, 1e-15, "b021");
  // w32 = (P2-P3).N3 = -s -> b012 = (2P3 + P2 + s N3)/3 = (1/3, 2.5/3, 1/6).
  expect_near(p.b012, {1.0 / 3, 2.5 / 3, 1.0 / 6}, 1e-15, "b012");
  expect_near(p.b102, {0, 2.0 / 3 + 1.0 / 6, 1.0 / 6}, 1e-15, "b102");
  expect_near(p.b201, {0, 1.0 / 3, 0}, 1e-15, "b201");
  // E = mean of the six, V = centroid, b111 = E + (E - V)/2.
  const glm::dvec3 E = (p.b210 + p.b120 + p.b021 + p.b012 + p.b102 + p.b201) / 6.0;
  expect_near(E, {(1.0 / 3 + 5.0 / 6 + 2.5 / 3 + 1.0 / 3) / 6, (1.0 / 3 + 2.5 / 3 + 5.0 / 6 + 1.0 / 3) / 6, 4.0 / 36},
              1e-15, "E");
  expect_near(p.b111, E + (E - glm::dvec3(1.0 / 3, 1.0 / 3, 0)) / 2.0, 1e-15, "b111");
  // v12 = 2 (P2-P1).(N1+N2) / |P2-P1|^2 = 2s; n110 = normalize(N1 + N2 - 2s (1,0,0)).
  expect_near(p.n110, glm::normalize(glm::dvec3(s - 2 * s, 0, 1 + s)), 1e-15, "n110");
}

TEST(Smoothing, EveryPatchCornerInterpolatesItsInputVertexExactly) {
  for (const char* name : {"bunny_hybrid.obj", "catmark_nonquads.obj", "catmark_pawn.obj"}) {
    LoadedMesh m = load_obj(test::mesh_path(name));
    const SmoothSurface s = smooth(m.mesh);
    for (std::size_t f = 0; f < s.patches.patch_count(); ++f) {
      const std::uint32_t* v = s.patches.patch(f);
      const std::uint32_t slot = s.nets.patch_slot[f];
      if (s.patches.patch_size(f) == 4) {
        const QuadPatch& q = s.nets.quads[slot];
        const double st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int c = 0; c < 4; ++c)
          EXPECT_EQ(evaluate_position(q, st[c][0], st[c][1]), s.patches.positions[v[c]])
              << name << " patch " << f << " corner " << c;
      } else {
        const TriPatch& p = s.nets.triangles[slot];
        EXPECT_EQ(evaluate_position(p, 1, 0, 0), s.patches.positions[v[0]]) << name;
        EXPECT_EQ(evaluate_position(p, 0, 1, 0), s.patches.positions[v[1]]) << name;
        EXPECT_EQ(evaluate_position(p, 0, 0, 1), s.patches.positions[v[2]]) << name;
      }
    }
  }
}

TEST(Smoothing, QuadAndTriangleOnOneEdgeShareItsCurve) {
  // catmark_pyramid: a quad base and four triangles. Along every shared edge,
  // both patches evaluate to the same points (METHOD.md, "Mixed meshes").
  LoadedMesh m = load_obj(test::mesh_path("catmark_pyramid.obj"));
  const SmoothSurface s = smooth(m.mesh);
  std::size_t checked = 0;
  for (std::size_t f = 0; f < s.patches.patch_count(); ++f) {
    if (s.patches.patch_size(f) != 3) continue;
    const TriPatch& p = s.nets.triangles[s.nets.patch_slot[f]];
    for (int edge = 0; edge < 3; ++edge) {
      const HalfEdge& he = s.topology.half_edges[s.topology.face_offsets[f] + edge];
      if (he.twin == kNoHalfEdge) continue;
      const std::uint32_t g = s.topology.half_edges[he.twin].face;
      if (s.patches.patch_size(g) != 4) continue;
      const QuadPatch& q = s.nets.quads[s.nets.patch_slot[g]];
      const int qe = int(he.twin - s.topology.face_offsets[g]);  // quad edge qe runs the other way
      for (int i = 1; i < 10; ++i) {
        const double u = i / 10.0;  // along the triangle's edge
        glm::dvec3 bary(0.0);
        bary[edge] = 1 - u;
        bary[(edge + 1) % 3] = u;
        const glm::dvec3 on_tri = evaluate_position(p, bary.x, bary.y, bary.z);
        const double w = 1 - u;  // the same point along the quad's edge
        const double st[4][2] = {{w, 0}, {1, w}, {1 - w, 1}, {0, 1 - w}};
        const glm::dvec3 on_quad = evaluate_position(q, st[qe][0], st[qe][1]);
        expect_near(on_tri, on_quad, 1e-12, "shared edge point");
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4u * 9u);
}

TEST(Tessellation, ClosedInputsGiveWatertightOutputInEveryMode) {
  for (const char* name : {"bunny_hybrid.obj", "bunny_1k_quad.obj", "catmark_pyramid.obj",
                           "bunny_1k_tri.obj", "catmark_torus.obj"}) {
    LoadedMesh m = load_obj(test::mesh_path(name));
    for (SmoothingMode mode : {SmoothingMode::Auto, SmoothingMode::Bezier, SmoothingMode::Pn,
                               SmoothingMode::Flat}) {
      SurfaceOptions options;
      options.smooth.mode = mode;
      options.level = 5;
      MeshDiagnostics diag;
      test::expect_watertight(build_surface(m.mesh, options, diag),
                        std::string(name) + " " + to_string(mode));
    }
  }
}

TEST(Tessellation, TriangleCountsFollowTheSpec) {
  LoadedMesh m = load_obj(test::mesh_path("catmark_nonquads.obj"));
  for (std::uint32_t level : {1u, 2u, 7u}) {
    SurfaceOptions options;
    options.level = level;
    MeshDiagnostics diag;
    TriMesh mesh = build_surface(m.mesh, options, diag);
    // 7 triangles (L^2 each), 7 quads (2 L^2), 3 n-gons fanned into n triangles.
    std::uint64_t expected = 0;
    for (std::size_t f = 0; f < m.mesh.face_count(); ++f) {
      const std::uint32_t n = m.mesh.face_size(f);
      expected += (n == 3 ? 1 : n == 4 ? 2 : n) * level * level;
    }
    EXPECT_EQ(mesh.triangles.size(), expected) << "level " << level;
    EXPECT_EQ(predicted_triangle_count(m.mesh, SmoothingMode::Auto, level), expected);
  }
}

TEST(Tessellation, SharedEdgeVerticesAreWrittenOnce) {
  // A closed quad mesh at level L has V + E (L-1) + F (L-1)^2 vertices.
  LoadedMesh m = load_obj(test::mesh_path("catmark_cube.obj"));
  SurfaceOptions options;
  options.level = 6;
  MeshDiagnostics diag;
  TriMesh mesh = build_surface(m.mesh, options, diag);
  EXPECT_EQ(mesh.positions.size(), 8u + 12u * 5u + 6u * 25u);
}

TEST(Tessellation, ShadingNormalsAreUnitAndAgreeWithTheBlendedNormalAtCorners) {
  LoadedMesh m = load_obj(test::mesh_path("catmark_cube.obj"));
  SurfaceOptions options;
  options.level = 4;
  MeshDiagnostics diag;
  TriMesh mesh = build_surface(m.mesh, options, diag);
  for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  // Corner 0 at (0,-sqrt2,1): its blended normal is the mean of three face
  // normals, which on this cube points straight out along the corner.
  const glm::vec3 expected = glm::normalize(mesh.positions[0]);
  EXPECT_NEAR(glm::dot(mesh.normals[0], expected), 1.0f, 1e-6f);
}

TEST(Smoothing, NonManifoldAndBrokenMeshesSmoothWithoutCrashing) {
  for (const char* name : {"catmark_nonman_edges.obj", "catmark_fan.obj", "catmark_tent.obj",
                           "catmark_xord_interior.obj"}) {
    LoadedMesh m = load_obj(test::mesh_path(name));
    SurfaceOptions options;
    options.level = 4;
    MeshDiagnostics diag;
    TriMesh mesh = build_surface(m.mesh, options, diag);
    EXPECT_GT(mesh.triangles.size(), 0u) << name;
    for (const glm::vec3& p : mesh.positions)
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << name;
  }
}

TEST(Smoothing, NonManifoldEdgesAreCountedAndSplitOff) {
  LoadedMesh m = load_obj(test::mesh_path("catmark_fan.obj"));
  MeshDiagnostics diag = m.diagnostics;
  HalfEdgeMesh topo = analyse_input_topology(m.mesh, diag);
  EXPECT_EQ(diag.nonmanifold_edges, 4u);
  std::size_t twinless = 0;
  for (const HalfEdge& he : topo.half_edges) twinless += he.twin == kNoHalfEdge;
  EXPECT_GT(twinless, diag.boundary_edges);  // the extra faces hang off as boundary
}

}  // namespace
}  // namespace smoothrt
