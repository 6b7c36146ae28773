// Direct ray/patch intersection (issue 13): the kernel compiled as C++ on
// rays with known answers, against the surface evaluated in double.
#include <gtest/gtest.h>

#include <random>

#include "cpu_ref/kernel_prelude.h"
#include "patch/patch_pieces.h"
#include "scene/scene_builder.h"
#include "tessellate/surface_pipeline.h"
#include "test_support.h"

namespace smoothrt {
namespace {

// An object's smooth surface and the packed patch scene of it alone (no
// floor, identity transform), so patch p of the scene is patch p of `surface`.
struct PatchScene {
  SmoothSurface surface;
  PackedScene scene;
};

PatchScene patch_scene_of(const SurfaceResult& result) {
  PatchScene out{*result.surface, {}};
  PatchPieces pieces;
  add_patch_pieces(pieces, out.surface, PatchPlacement{});
  SceneStats stats;
  pack_geometry(out.scene, {}, {}, std::move(pieces), stats);
  out.scene.materials.push_back(gpu::Material{});
  out.scene.samples.push_back({0.5f, 0.5f});
  return out;
}

PatchScene patch_scene_from_obj(const std::string& obj, SmoothingMode mode = SmoothingMode::Auto) {
  SurfaceOptions options;
  options.smooth.mode = mode;
  options.geometry = GeometryKind::Patches;
  return patch_scene_of(build_surface_from_text(obj, "test.obj", options));
}

PatchScene patch_scene_from_file(const std::string& path) {
  SurfaceOptions options;
  options.geometry = GeometryKind::Patches;
  return patch_scene_of(build_surface_from_file(path, options));
}

// The patch surface in double at the parameters of a hit.
glm::dvec3 surface_at(const SmoothSurface& s, std::uint32_t patch, double u, double v) {
  const std::uint32_t slot = s.nets.patch_slot[patch];
  if (s.patches.patch_size(patch) == 4) return evaluate_position(s.nets.quads[slot], u, v);
  return evaluate_position(s.nets.triangles[slot], u, v, 1.0 - u - v);
}

kernel::Hit trace(const PackedScene& scene, const glm::dvec3& origin, const glm::dvec3& dir) {
  const kernel::KernelContext ctx = kernel::kernel_context(scene);
  const glm::vec3 d = kernel::k_normalize(glm::vec3(dir));
  return kernel::trace_closest(ctx, kernel::make_ray(glm::vec3(origin), d), 3e38f);
}

constexpr const char* kUnitQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

TEST(PatchIntersect, FlatQuadHitsItsPlaneAtTheKnownDistanceAndParameters) {
  const PatchScene s = patch_scene_from_obj(kUnitQuad, SmoothingMode::Bezier);
  ASSERT_EQ(s.scene.patches.size(), 1u);
  for (const auto& [x, y] : {std::pair{0.25, 0.5}, {0.5, 0.5}, {0.9, 0.1}, {0.01, 0.99}}) {
    const kernel::Hit h = trace(s.scene, {x, y, 3.0}, {0, 0, -1});
    ASSERT_TRUE(gpu::is_patch_hit(h.prim)) << x << " " << y;
    EXPECT_EQ(gpu::hit_patch(h.prim), 0u);
    EXPECT_NEAR(h.t, 3.0f, 1e-6f);
    // Where the patch's parameters put the hit (the handles are not evenly
    // spaced, so u and v are not x and y): the aimed-at point.
    const glm::dvec3 p = surface_at(s.surface, 0, h.u, h.v);
    EXPECT_NEAR(p.x, x, 1e-6);
    EXPECT_NEAR(p.y, y, 1e-6);
    EXPECT_NEAR(p.z, 0.0, 1e-7);
  }
  EXPECT_EQ(trace(s.scene, {1.2, 0.5, 3.0}, {0, 0, -1}).prim, gpu::kNoPrim);  // beside it
  EXPECT_EQ(trace(s.scene, {0.5, 0.5, 3.0}, {0, 0, 1}).prim, gpu::kNoPrim);   // facing away
}

TEST(PatchIntersect, CubeSphereHitsLieOnTheSurfaceEvaluatedInDouble) {
  const PatchScene s = patch_scene_from_file(test::mesh_path("catmark_cube.obj"));
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int hits = 0;
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const glm::dvec3 origin = 4.0 * glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    const glm::dvec3 target = 0.3 * glm::dvec3(unit(rng), unit(rng), unit(rng));
    const glm::dvec3 dir = glm::normalize(target - origin);
    const kernel::Hit h = trace(s.scene, origin, dir);
    ASSERT_TRUE(gpu::is_patch_hit(h.prim)) << "ray " << k << " aimed inside the closed surface";
    ++hits;
    const glm::dvec3 on_ray = glm::dvec3(glm::vec3(origin)) +
                              double(h.t) * glm::dvec3(kernel::k_normalize(glm::vec3(dir)));
    const glm::dvec3 on_surface = surface_at(s.surface, gpu::hit_patch(h.prim), h.u, h.v);
    worst = std::max(worst, glm::length(on_ray - on_surface));
  }
  EXPECT_EQ(hits, 4000);
  EXPECT_LT(worst, 1e-6) << "farthest hit from the double-precision surface";
}

// Rays at points of the shared edges and corners of a closed mesh, from every
// side: each must hit, and no farther than the aimed-at point (a hole would
// show the surface behind, or nothing).
constexpr double kGrazing = 0.1;  // cosine: about 6 degrees from the tangent plane

// `max_behind`: rays allowed to pass the aimed-at point and hit the surface
// farther on (0 but for the bunny, see its test).
void expect_watertight(const PatchScene& s, int rays_per_point, int max_behind = 0) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Aabb box;
  for (const gpu::PatchGeom& patch : s.scene.patches) box.grow(glm::vec3(patch.points.p[0]));
  const double reach = 3.0 * glm::length(glm::dvec3(box.extent()));
  const glm::dvec3 center(box.centroid());
  int misses = 0, behind = 0, total = 0;
  const PatchMesh& mesh = s.surface.patches;
  for (std::size_t p = 0; p < mesh.patch_count(); ++p) {
    const bool quad = mesh.patch_size(p) == 4;
    // Corner 0, and points along the edges from it (s = 0 or t = 0).
    const std::array<std::pair<double, double>, 5> where = {
        std::pair{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.5}, {0.173, 0.0}, {0.0, 0.711}};
    for (const auto& [u, v] : where) {
      const glm::dvec3 target = surface_at(s.surface, std::uint32_t(p), u, v);
      for (int k = 0; k < rays_per_point; ++k) {
        glm::dvec3 away = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
        if (glm::dot(away, target - center) < 0.0) away = -away;  // from outside, roughly
        // Rays within kGrazing of the tangent plane are silhouette rays,
        // which the hit/miss agreement figures of `bench` count instead.
        const std::uint32_t slot = s.surface.nets.patch_slot[p];
        const glm::dvec3 normal =
            glm::normalize(quad ? evaluate_geometric_normal(s.surface.nets.quads[slot], u, v)
                                : evaluate_geometric_normal(s.surface.nets.triangles[slot], u, v,
                                                            1.0 - u - v));
        if (std::abs(glm::dot(normal, away)) < kGrazing) continue;
        const glm::dvec3 origin = target + reach * away;
        const kernel::Hit h = trace(s.scene, origin, target - origin);
        ++total;
        if (h.prim == gpu::kNoPrim) {
          ++misses;
        } else if (double(h.t) > glm::length(target - origin) * (1.0 + 1e-5)) {
          ++behind;
        }
      }
    }
  }
  EXPECT_EQ(misses, 0) << "of " << total << " rays at edges and corners";
  EXPECT_LE(behind, max_behind) << "of " << total << " rays passed through the surface";
}

TEST(PatchIntersect, ClosedQuadMeshHasNoHolesAtEdgesOrCorners) {
  expect_watertight(patch_scene_from_file(test::mesh_path("catmark_cube.obj")), 40);
}

TEST(PatchIntersect, ClosedTriangleAndMixedMeshesHaveNoHoles) {
  expect_watertight(patch_scene_from_file(test::mesh_path("loop_cube.obj")), 20);
  // One of 5,904 finds the farther crossing of a fold inside one piece (see
  // the quad bunny below).
  expect_watertight(patch_scene_from_file(test::mesh_path("bunny_hybrid.obj")), 2, 1);
}

TEST(PatchIntersect, BunnyHasNoHolesAtEdgesOrCorners) {
  // No ray escapes. Where the surface folds within one piece, two crossings
  // share it and Newton's method finds only one, not always the nearer (a
  // known limit, README "Patches"): at most one in 13,542 here.
  expect_watertight(patch_scene_from_file(test::mesh_path("bunny_1k_quad.obj")), 3, 1);
}

void expect_one_piece_per_leaf(const PatchScene& s) {
  std::vector<int> seen(s.scene.sub_patches.size(), 0);
  for (const gpu::WideNode& n : s.scene.nodes)
    for (std::uint32_t slot = 0; slot < n.child_count; ++slot) {
      const std::uint32_t c = n.child[slot];
      if (!gpu::is_leaf_child(c)) continue;
      ASSERT_TRUE(gpu::is_sub_patch_leaf(c));
      // Each piece has a box of its own rather than a Newton iteration
      // behind its neighbour's box (scene_builder.cpp, gpu::kSubPatchCost).
      EXPECT_EQ(gpu::leaf_count(c), 1u);
      for (std::uint32_t k = gpu::leaf_first(c); k < gpu::leaf_first(c) + gpu::leaf_count(c); ++k)
        ++seen[k];
    }
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 1) << "piece " << k;
}

TEST(PatchIntersect, EveryLeafHoldsOnePieceAndEveryPieceIsInOne) {
  expect_one_piece_per_leaf(patch_scene_from_file(test::mesh_path("catmark_cube.obj")));
  // PN triangles' 1 -> 4 split puts an upside-down piece inside its three
  // neighbours' boxes: an SAH cost of 8 for a piece still left 1,520 of the
  // triangle bunny's 11,141 leaves holding two.
  expect_one_piece_per_leaf(patch_scene_from_file(test::mesh_path("bunny_1k_tri.obj")));
}

TEST(PatchIntersect, PiecesAreSplitByTheChordErrorBoundAndTheNormalCone) {
  // A flat triangle's PN net is evenly spaced: no chord error, one normal,
  // one piece.
  const PatchScene flat =
      patch_scene_from_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", SmoothingMode::Pn);
  ASSERT_EQ(flat.surface.nets.triangles.size(), 1u);
  EXPECT_NEAR(chord_error_bound(flat.surface.nets.triangles[0], 0), 0.0, 1e-12);
  EXPECT_EQ(flat.scene.sub_patches.size(), 1u);
  // The bound quarters with each split (Filip et al.), and each patch of the
  // cube-sphere gets 4^depth pieces, its depth the first at which both
  // criteria hold.
  const PatchScene cube = patch_scene_from_file(test::mesh_path("catmark_cube.obj"));
  const QuadPatch& q = cube.surface.nets.quads[0];
  EXPECT_GT(chord_error_bound(q, 0), 0.0);
  EXPECT_DOUBLE_EQ(chord_error_bound(q, 1), chord_error_bound(q, 0) / 4.0);
  std::size_t expected = 0;
  for (const QuadPatch& patch : cube.surface.nets.quads) {
    const std::uint32_t depth = piece_depth(patch);
    EXPECT_GT(depth, 0u);  // a sixth of a sphere is not flat
    expected += std::size_t(1) << (2 * depth);
  }
  EXPECT_EQ(cube.scene.sub_patches.size(), expected);
}

// What a piece test reads instead of the PatchHeader: the tolerance and the
// kind, in the w lanes of the first two points; every other w is 0.
TEST(PatchIntersect, PatchPointsCarryTheToleranceAndTheKindInTheirW) {
  const PatchScene mixed = patch_scene_from_file(test::mesh_path("bunny_hybrid.obj"));
  std::size_t quads = 0, triangles = 0;
  for (const gpu::PatchGeom& g : mixed.scene.patches) {
    EXPECT_EQ(g.points.p[gpu::kPointsToleranceLane].w, g.header.tolerance);
    EXPECT_GT(g.header.tolerance, 0.0f);
    EXPECT_EQ(g.points.p[gpu::kPointsKindLane].w, float(g.header.kind));
    for (std::size_t k = 2; k < 16; ++k) EXPECT_EQ(g.points.p[k].w, 0.0f);
    (g.header.kind == gpu::kPatchQuad ? quads : triangles) += 1;
  }
  EXPECT_GT(quads, 0u);
  EXPECT_GT(triangles, 0u);
}

}  // namespace
}  // namespace smoothrt
