// N-gons become triangles inside their outline (issue 18, item 4): the
// centroid fan where it fits, a kernel fan or ear clipping where it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "mesh/obj_loader.h"
#include "mesh/polygon_triangulation.h"
#include "tessellate/obj_writer.h"
#include "tessellate/surface_pipeline.h"
#include "tessellate/tessellator.h"
#include "test_support.h"

namespace smoothrt {
namespace {

using Outline = std::vector<glm::dvec2>;

// An L with arms of length 4 and width 1: its vertex centroid (5/3, 5/3) lies
// outside it, its kernel is the unit square in the corner.
const Outline kL = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
// A U three wide and four high with a notch 1 wide, 3 deep: the vertex
// centroid (1.5, 2.25) lies in the notch and no point sees both arm tips.
const Outline kU = {{0, 0}, {3, 0}, {3, 4}, {2, 4}, {2, 1}, {1, 1}, {1, 4}, {0, 4}};

std::string face_line(std::size_t first, std::size_t n, bool reversed = false) {
  std::string f = "f";
  for (std::size_t i = 0; i < n; ++i)
    f += " " + std::to_string(first + (reversed ? n - 1 - i : i));
  return f + "\n";
}

std::string polygon_obj(const Outline& outline) {
  std::string text;
  for (const glm::dvec2& p : outline)
    text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " 0\n";
  return text + face_line(1, outline.size());
}

// The outline as the top and bottom of a closed prism (height 1) with one
// quad per side: every n-gon edge has a quad neighbour.
std::string prism_obj(const Outline& outline) {
  const std::size_t n = outline.size();
  std::string text;
  for (double z : {0.0, 1.0})
    for (const glm::dvec2& p : outline)
      text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " +
              std::to_string(z) + "\n";
  text += face_line(1, n, /*reversed=*/true);  // bottom, facing -z
  text += face_line(n + 1, n);                 // top
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    text += "f " + std::to_string(i + 1) + " " + std::to_string(j + 1) + " " +
            std::to_string(j + n + 1) + " " + std::to_string(i + n + 1) + "\n";
  }
  return text;
}

// Even-odd point in polygon, points on the outline excluded by the callers'
// choice of samples (triangle centroids lie strictly inside a triangle).
bool inside(const Outline& outline, const glm::dvec2& q) {
  bool in = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const glm::dvec2 &a = outline[i], &b = outline[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y))
      in = !in;
  }
  return in;
}

double outline_area(const Outline& outline) {
  double twice = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const glm::dvec2 &a = outline[i], &b = outline[(i + 1) % outline.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return 0.5 * twice;
}

TriMesh surface_of(const std::string& text, SmoothingMode mode, std::uint32_t level,
                   const std::string& name = "ngon.obj") {
  SurfaceOptions options;
  options.smooth.mode = mode;
  options.level = level;
  return build_surface_from_text(text, name, options).mesh;
}

// Every triangle's centroid inside the outline, and the triangles' areas
// summing to the outline's: inside and without overlap.
void expect_inside(const TriMesh& mesh, const Outline& outline, const std::string& what) {
  double area = 0.0;
  std::size_t outside = 0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const glm::dvec3 centroid = (a + b + c) / 3.0;
    if (!inside(outline, {centroid.x, centroid.y})) ++outside;
    area += 0.5 * glm::cross(b - a, c - a).z;
  }
  EXPECT_EQ(outside, 0u) << what << ": triangles with their centroid outside the outline";
  EXPECT_NEAR(area, outline_area(outline), 1e-4) << what << ": covered area";
}

TEST(ConcaveNgons, FlatTrianglesOfTheLAndTheULieInsideTheirOutlines) {
  expect_inside(surface_of(polygon_obj(kL), SmoothingMode::Flat, 1), kL, "L flat");
  expect_inside(surface_of(polygon_obj(kU), SmoothingMode::Flat, 1), kU, "U flat");
}

TEST(ConcaveNgons, SmoothModesKeepALonePlanarNgonInsideItsOutline) {
  // Alone, every corner's blended normal is the face's: the PN patches are
  // flat, so the tessellation must stay inside the outline too.
  for (SmoothingMode mode : {SmoothingMode::Auto, SmoothingMode::Bezier, SmoothingMode::Pn}) {
    expect_inside(surface_of(polygon_obj(kL), mode, 4), kL, std::string("L ") + to_string(mode));
    expect_inside(surface_of(polygon_obj(kU), mode, 4), kU, std::string("U ") + to_string(mode));
  }
}

TEST(ConcaveNgons, TheLIsFannedFromItsKernelAndTheUEarClipped) {
  LoadedMesh l = parse_obj(polygon_obj(kL), "l.obj");
  const PolygonTriangulation split_l = triangulate_polygon(l.mesh, 0);
  EXPECT_EQ(split_l.method, PolygonTriangulation::Method::KernelFan);
  EXPECT_NEAR(split_l.hub.x, 0.5, 1e-12);  // the centroid of the unit-square kernel
  EXPECT_NEAR(split_l.hub.y, 0.5, 1e-12);
  EXPECT_NEAR(split_l.hub.z, 0.0, 1e-12);
  LoadedMesh u = parse_obj(polygon_obj(kU), "u.obj");
  const PolygonTriangulation split_u = triangulate_polygon(u.mesh, 0);
  EXPECT_EQ(split_u.method, PolygonTriangulation::Method::Ears);
  EXPECT_EQ(split_u.triangle_count(kU.size()), kU.size() - 2);
}

TEST(ConcaveNgons, PrismsOfTheLAndTheUStayWatertightWithTheirQuadNeighbours) {
  for (const auto& [name, outline] : {std::pair{"L", kL}, std::pair{"U", kU}}) {
    const std::string text = prism_obj(outline);
    LoadedMesh loaded = parse_obj(text, "prism.obj");
    for (SmoothingMode mode : {SmoothingMode::Auto, SmoothingMode::Pn, SmoothingMode::Flat}) {
      const std::uint32_t level = 5;
      const TriMesh mesh = surface_of(text, mode, level);
      test::expect_watertight(mesh, std::string(name) + " prism " + to_string(mode));
      EXPECT_EQ(mesh.triangles.size(), predicted_triangle_count(loaded.mesh, mode, level))
          << name << " " << to_string(mode);
    }
  }
}

TEST(ConcaveNgons, EarTrianglesFollowOneAnotherInPlaceOfTheNgon) {
  // A triangle, the U, a triangle: the U's six ears are triangles 1..6, made
  // of its own corners (no hub vertex is added).
  std::string text;
  for (const glm::dvec2& p : kU)
    text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " 0\n";
  text += "v 10 0 0\nv 11 0 0\nv 10 1 0\nv 11 1 0\n";
  text += "f 9 10 11\n" + face_line(1, kU.size()) + "f 10 12 11\n";
  const TriMesh mesh = surface_of(text, SmoothingMode::Flat, 1);
  ASSERT_EQ(mesh.triangles.size(), 1u + 6u + 1u);
  EXPECT_EQ(mesh.positions.size(), 12u);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const bool of_the_u = mesh.triangles[t][c] < 8;
      EXPECT_EQ(of_the_u, t >= 1 && t <= 6) << "triangle " << t;
    }
}

TEST(ConcaveNgons, ANonPlanarLIsTriangulatedInItsBestFitPlane) {
  std::string text;
  for (std::size_t i = 0; i < kL.size(); ++i)
    text += "v " + std::to_string(kL[i].x) + " " + std::to_string(kL[i].y) + " " +
            (i % 2 ? "0.05" : "-0.05") + "\n";
  text += face_line(1, kL.size());
  expect_inside(surface_of(text, SmoothingMode::Flat, 1), kL, "non-planar L");
}

TEST(ConcaveNgons, ASelfIntersectingNgonFallsBackToTheCentroidFanWithAWarning) {
  // A pentagram: every fan around its centre goes round twice.
  const std::string text =
      "v 0 1 0\nv 0.5878 -0.809 0\nv -0.9511 0.309 0\nv 0.9511 0.309 0\nv -0.5878 -0.809 0\n"
      "f 1 2 3 4 5\n";
  LoadedMesh star = parse_obj(text, "star.obj");
  EXPECT_EQ(triangulate_polygon(star.mesh, 0).method,
            PolygonTriangulation::Method::FallbackFan);
  EXPECT_EQ(star.diagnostics.self_intersecting_ngons, 1u);
  bool warned = false;
  for (const std::string& w : star.diagnostics.warnings())
    warned = warned || w.find("self-intersecting n-gon") != std::string::npos;
  EXPECT_TRUE(warned);
  const TriMesh mesh = surface_of(text, SmoothingMode::Flat, 1);
  ASSERT_EQ(mesh.triangles.size(), 5u);
  EXPECT_NEAR(glm::length(mesh.positions[5]), 0.0f, 1e-6f);  // the hub: the centroid
}

// Past kMaxEarClippedCorners corners a polygon the centroid fan does not
// fit is fanned without the quadratic test of whether it is simple: the
// warning says so, rather than calling it self-intersecting.
TEST(ConcaveNgons, AnNgonTooLargeToClipIsWarnedAboutAsSuch) {
  // A 300-degree ring sector, 2600 corners on each arc: simple, and its
  // corners' centroid lies in the ring's hole.
  constexpr int kArc = 2600;
  std::string text;
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < kArc; ++i) {
      const double a = (ring ? kArc - 1 - i : i) * (300.0 / (kArc - 1)) * 3.14159265358979 / 180.0;
      const double r = ring ? 1.0 : 2.0;
      text += "v " + std::to_string(r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " 0\n";
    }
  text += face_line(1, 2 * kArc);
  const LoadedMesh ring = parse_obj(text, "ring.obj");
  EXPECT_EQ(ring.diagnostics.oversized_ngons, 1u);
  EXPECT_EQ(ring.diagnostics.self_intersecting_ngons, 0u);
  bool warned = false;
  for (const std::string& w : ring.diagnostics.warnings()) {
    EXPECT_EQ(w.find("self-intersecting"), std::string::npos) << w;
    warned = warned || w.find("1 n-gon(s) of more than 4096 corners") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

// Signed area of every flat triangle in the outline's plane (z = 0 here):
// all positive and summing to the outline's area means they tile it.
void expect_tiles(const TriMesh& mesh, const Outline& outline, const std::string& what) {
  double area = 0.0;
  std::size_t inverted = 0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const double twice = glm::cross(b - a, c - a).z;
    if (!(twice > 0.0)) ++inverted;
    area += 0.5 * twice;
  }
  EXPECT_EQ(inverted, 0u) << what;
  EXPECT_NEAR(area, outline_area(outline), 1e-6 * outline_area(outline)) << what;
}

TEST(ConcaveNgons, RandomCombsAndStarsAreTiledWithoutOverlap) {
  // Combs with teeth up and down (no point sees every tip: ear clipping) and
  // stars with random radii round the origin (the origin is in the kernel).
  std::uint32_t state = 12345;
  auto random = [&] {  // a fixed LCG: the same polygons everywhere
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24);
  };
  std::map<PolygonTriangulation::Method, int> methods;
  for (int round = 0; round < 200; ++round) {
    Outline outline;
    const int teeth = 2 + round % 7;
    if (round % 2 == 0) {
      for (int i = 0; i <= teeth; ++i) outline.push_back({2.0 * i, -1.0 - 3.0 * random()});
      for (int i = teeth; i >= 0; --i) outline.push_back({2.0 * i + 1.0, 1.0 + 3.0 * random()});
      // Make the outline a comb: every tooth is a spike between two bases.
      Outline comb;
      for (int i = 0; i <= teeth; ++i) {
        comb.push_back({2.0 * i, -0.5});
        comb.push_back(outline[i]);
        comb.push_back({2.0 * i + 1.0, -0.5});
      }
      for (int i = teeth; i >= 0; --i) {
        comb.push_back({2.0 * i + 1.0, 0.5});
        comb.push_back(outline[std::size_t(2 * teeth + 1 - i)]);
        comb.push_back({2.0 * i, 0.5});
      }
      outline = comb;
    } else {
      const int n = 5 + 3 * teeth;
      for (int i = 0; i < n; ++i) {
        const double angle = 2.0 * 3.14159265358979 * (i + 0.8 * random()) / n;
        const double radius = 0.2 + 3.0 * random();
        outline.push_back({radius * std::cos(angle), radius * std::sin(angle)});
      }
    }
    const std::string what = "round " + std::to_string(round);
    expect_tiles(surface_of(polygon_obj(outline), SmoothingMode::Flat, 1), outline, what);
    ++methods[triangulate_polygon(parse_obj(polygon_obj(outline), "r.obj").mesh, 0).method];
  }
  using Method = PolygonTriangulation::Method;
  EXPECT_EQ(methods[Method::Ears], 100) << "every comb is ear-clipped";
  EXPECT_GT(methods[Method::KernelFan], 30) << "stars whose centroid falls outside the kernel";
  EXPECT_EQ(methods[Method::FallbackFan], 0);
}

// FNV-1a of an OBJ without its comment line.
std::uint64_t body_hash(const TriMesh& mesh) {
  const std::string text = format_obj(mesh, "x");
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = text.find('\n') + 1; i < text.size(); ++i)
    h = (h ^ static_cast<unsigned char>(text[i])) * 0x100000001b3ull;
  return h;
}

TEST(ConvexNgons, KeepTheCentroidFanByteForByte) {
  // Hashes of `smoothrt tessellate --level 3` of these inputs at commit
  // 148820c, before concave n-gons were treated apart: an irregular convex
  // hexagonal prism plus a slightly non-planar convex pentagon, and
  // OpenSubdiv's catmark_nonquads (a pentagon and two hexagons).
  const std::string convex =
      "v 1.0 0.0 0\nv 0.6 0.9 0\nv -0.45 0.8 0\nv -1.1 0.05 0\nv -0.5 -0.85 0\n"
      "v 0.55 -0.75 0\nv 1.0 0.0 1.3\nv 0.6 0.9 1.3\nv -0.45 0.8 1.3\nv -1.1 0.05 1.3\n"
      "v -0.5 -0.85 1.3\nv 0.55 -0.75 1.3\nv 3 0 0\nv 3.8 0.4 0.05\nv 3.7 1.3 -0.04\n"
      "v 2.9 1.6 0.02\nv 2.4 0.7 0\nf 6 5 4 3 2 1\nf 7 8 9 10 11 12\nf 1 2 8 7\n"
      "f 2 3 9 8\nf 3 4 10 9\nf 4 5 11 10\nf 5 6 12 11\nf 6 1 7 12\nf 13 14 15 16 17\n";
  const std::map<SmoothingMode, std::uint64_t> convex_hashes = {
      {SmoothingMode::Flat, 0x78902368295902b3ull},
      {SmoothingMode::Auto, 0x0777b89a854756f0ull},
      {SmoothingMode::Bezier, 0x0777b89a854756f0ull},
      {SmoothingMode::Pn, 0x526bfcfa5bfb940bull}};
  const std::map<SmoothingMode, std::uint64_t> nonquads_hashes = {
      {SmoothingMode::Flat, 0xc6f2d757f5a5857aull},
      {SmoothingMode::Auto, 0x00592a60af41f075ull},
      {SmoothingMode::Bezier, 0x00592a60af41f075ull},
      {SmoothingMode::Pn, 0x77e3a643393d2f3dull}};
  SurfaceOptions options;
  options.level = 3;
  for (const auto& [mode, hash] : convex_hashes) {
    options.smooth.mode = mode;
    EXPECT_EQ(body_hash(build_surface_from_text(convex, "convex.obj", options).mesh), hash)
        << "convex " << to_string(mode);
  }
  for (const auto& [mode, hash] : nonquads_hashes) {
    options.smooth.mode = mode;
    EXPECT_EQ(body_hash(build_surface_from_file(
                            test::mesh_path("catmark_nonquads.obj"),
                            options)
                            .mesh),
              hash)
        << "catmark_nonquads " << to_string(mode);
  }
}

}  // namespace
}  // namespace smoothrt
