// The shared kernel compiled as C++, on single rays with hand-computed answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cpu_ref/kernel_prelude.h"
#include "bvh/bvh_flatten.h"
#include "scene/scene_builder.h"

namespace smoothrt {
namespace {

using Tri = std::array<glm::vec3, 3>;

PackedScene scene_of(const std::vector<Tri>& tris) {
  std::vector<gpu::TriGeom> geom;
  std::vector<gpu::TriShade> shade;
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    const Tri& t = tris[i];
    gpu::TriGeom g{};
    g.v0 = t[0];
    g.v1 = t[1];
    g.v2 = t[2];
    g.prim_id = i;
    geom.push_back(g);
    const glm::vec3 n = glm::normalize(glm::cross(g.v1 - g.v0, g.v2 - g.v0));
    gpu::TriShade s{};
    s.n0 = s.n1 = s.n2 = n;
    shade.push_back(s);
  }
  PackedScene scene;
  SceneStats stats;
  pack_geometry(scene, geom, shade, stats);
  scene.materials.push_back(gpu::Material{});
  scene.samples.push_back({0.5f, 0.5f});
  return scene;
}

kernel::KernelContext context_of(const PackedScene& s) {
  return kernel::kernel_context(s);
}

kernel::Hit closest(const PackedScene& s, glm::vec3 origin, glm::vec3 dir) {
  const auto ctx = context_of(s);
  return kernel::trace_closest(ctx, kernel::make_ray(origin, kernel::k_normalize(dir)), 3e38f);
}

std::uint32_t hit_prim(const PackedScene& s, const kernel::Hit& h) {
  return h.prim == gpu::kNoPrim ? gpu::kNoPrim : s.tri_geom[h.prim].prim_id;
}

TEST(Kernel, RayAtAUnitTriangleHitsAtTheHandComputedDistance) {
  const PackedScene s = scene_of({Tri{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}});
  const kernel::Hit h = closest(s, {0.25f, 0.25f, 2.0f}, {0, 0, -1});
  ASSERT_NE(h.prim, gpu::kNoPrim);
  EXPECT_FLOAT_EQ(h.t, 2.0f);
  EXPECT_FLOAT_EQ(h.u, 0.25f);
  EXPECT_FLOAT_EQ(h.v, 0.25f);
  // Slanted: from (0.25,0.25,2) towards (0.5,0.25,0): t = |(0.25, 0, -2)|.
  const kernel::Hit slant = closest(s, {0.25f, 0.25f, 2.0f}, {0.25f, 0.0f, -2.0f});
  EXPECT_NEAR(slant.t, std::sqrt(0.0625f + 4.0f), 1e-6f);
  EXPECT_NEAR(slant.u, 0.5f, 1e-6f);
  EXPECT_EQ(closest(s, {0.75f, 0.75f, 2.0f}, {0, 0, -1}).prim, gpu::kNoPrim);  // beyond the hypotenuse
  EXPECT_EQ(closest(s, {0.25f, 0.25f, 2.0f}, {0, 0, 1}).prim, gpu::kNoPrim);   // pointing away
}

TEST(Kernel, AQuadSplitInTwoIsHitOnTheRightHalf) {
  const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(2, 2, 0), d(0, 2, 0);
  const PackedScene s = scene_of({Tri{a, b, c}, Tri{a, c, d}});
  EXPECT_EQ(hit_prim(s, closest(s, {1.5f, 0.5f, 1.0f}, {0, 0, -1})), 0u);
  EXPECT_EQ(hit_prim(s, closest(s, {0.5f, 1.5f, 1.0f}, {0, 0, -1})), 1u);
  // Exactly on the shared diagonal: one of the two, never a miss.
  EXPECT_NE(closest(s, {1.0f, 1.0f, 1.0f}, {0, 0, -1}).prim, gpu::kNoPrim);
}

TEST(Kernel, RaysThroughSharedEdgesNeverLeak) {
  // A fan of triangles around the origin; rays aimed at the shared spokes.
  std::vector<Tri> fan;
  const int n = 7;
  for (int i = 0; i < n; ++i) {
    const float a0 = 6.2831853f * i / n, a1 = 6.2831853f * (i + 1) / n;
    fan.push_back(Tri{glm::vec3(0), glm::vec3(std::cos(a0), std::sin(a0), 0.1f * i),
                      glm::vec3(std::cos(a1), std::sin(a1), 0.1f * (i + 1))});
  }
  fan.back()[2].z = 0.0f;  // close the fan
  const PackedScene s = scene_of(fan);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> r01(0.05f, 0.95f);
  for (int k = 0; k < 2000; ++k) {
    const int i = k % n;
    const Tri& t = fan[i];
    const glm::vec3 on_spoke = t[1] * r01(rng);  // the edge shared with the previous triangle
    const glm::vec3 origin = on_spoke + glm::vec3(0.013f, -0.021f, 3.0f);
    EXPECT_NE(closest(s, origin, on_spoke - origin).prim, gpu::kNoPrim) << "ray " << k;
  }
}

TEST(Kernel, AGrazingRayAlongAnEdgeGivesNoNaN) {
  const PackedScene s = scene_of({Tri{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}});
  // In the triangle's plane, along its edge: parallel, so det == 0 -> miss.
  const kernel::Hit h = closest(s, {-1.0f, 0.0f, 0.0f}, {1, 0, 0});
  EXPECT_EQ(h.prim, gpu::kNoPrim);
  EXPECT_FALSE(std::isnan(h.t));
  // Axis-aligned directions (zero components) hit as expected.
  EXPECT_FLOAT_EQ(closest(s, {0.1f, 0.1f, -3.0f}, {0, 0, 1}).t, 3.0f);
}

TEST(Kernel, ARayFromInsideABoxHitsTheNearestWall) {
  // An axis-aligned box [-1,1]^3 as 12 triangles; from (0.5, 0, 0) looking +x
  // the wall at x = 1 is 0.5 away, looking -x the other is 1.5 away.
  std::vector<Tri> box;
  const glm::vec3 c[8] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int q[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                       {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
  for (const auto& f : q) {
    box.push_back(Tri{c[f[0]], c[f[1]], c[f[2]]});
    box.push_back(Tri{c[f[0]], c[f[2]], c[f[3]]});
  }
  const PackedScene s = scene_of(box);
  EXPECT_FLOAT_EQ(closest(s, {0.5f, 0.0f, 0.1f}, {1, 0, 0}).t, 0.5f);
  EXPECT_FLOAT_EQ(closest(s, {0.5f, 0.0f, 0.1f}, {-1, 0, 0}).t, 1.5f);
  EXPECT_FLOAT_EQ(closest(s, {0.5f, 0.3f, 0.1f}, {0, 0, 1}).t, 0.9f);
  const auto ctx = context_of(s);
  EXPECT_TRUE(kernel::trace_any(ctx, kernel::make_ray({0, 0, 0}, {0, 1, 0}), 3e38f));
  EXPECT_FALSE(kernel::trace_any(ctx, kernel::make_ray({0, 0, 0}, {0, 1, 0}), 0.5f));
}

TEST(Kernel, ClosestHitAgreesWithBruteForceOnRandomRays) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Tri> soup;
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 p(u(rng) * 3, u(rng) * 3, u(rng) * 3);
    soup.push_back(Tri{p, p + 0.4f * glm::vec3(u(rng), u(rng), u(rng)),
                       p + 0.4f * glm::vec3(u(rng), u(rng), u(rng))});
  }
  const PackedScene s = scene_of(soup);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const glm::vec3 o(u(rng) * 5, u(rng) * 5, u(rng) * 5);
    const glm::vec3 d = kernel::k_normalize(glm::vec3(u(rng), u(rng), u(rng)));
    const kernel::Ray ray = kernel::make_ray(o, d);
    kernel::Hit brute = kernel::no_hit(3e38f);
    for (std::uint32_t t = 0; t < s.tri_geom.size(); ++t)
      kernel::intersect_triangle(ray, s.tri_geom[t], t, brute);
    const kernel::Hit fast = kernel::trace_closest(context_of(s), ray, 3e38f);
    ASSERT_EQ(fast.prim, brute.prim) << "ray " << k;
    if (fast.prim != gpu::kNoPrim) {
      EXPECT_EQ(fast.t, brute.t);
      ++hits;
    }
  }
  EXPECT_GT(hits, 100);
}

// A strip of n triangles and, by hand, the deepest 4-wide tree over them: a
// chain where node i holds triangle i in slot 0 and node i + 1 in slot 1, n - 1
// levels, far more than the 32 WalkState::done_above remembers.
PackedScene chain_scene(std::uint32_t n) {
  std::vector<Tri> strip;
  for (std::uint32_t k = 0; k < n; ++k) {
    const float x = float(k);
    strip.push_back(Tri{glm::vec3(x, 0, -1), glm::vec3(x + 0.9f, 0, -1), glm::vec3(x, 0, 1)});
  }
  PackedScene s = scene_of(strip);
  // scene_of's builder may reorder the triangles: the chain takes them in the
  // packed (BVH) order, triangle i being s.tri_geom[i].
  std::vector<Aabb> boxes;
  for (const gpu::TriGeom& g : s.tri_geom) {
    Aabb b;
    for (const glm::vec3& v : {g.v0, g.v1, g.v2}) b.grow(v);
    boxes.push_back(b);
  }
  s.nodes.assign(n - 1, gpu::WideNode{});
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    gpu::WideNode& node = s.nodes[i];
    for (std::uint32_t slot = 2; slot < 4; ++slot) clear_child(node, slot);
    set_child_box(node, 0, boxes[i]);
    Aabb rest;
    for (std::uint32_t k = i + 1; k < n; ++k) rest.grow(boxes[k]);
    set_child_box(node, 1, rest);
    node.child = glm::uvec4(gpu::leaf_child(i, 1),
                            i + 2 < n ? i + 1 : gpu::leaf_child(i + 1, 1), 0, 0);
    node.child_count = 2;
    node.up = i == 0 ? gpu::kNoParent : ((i - 1) << gpu::kUpParentShift | 1u);
    const std::uint64_t orders = octant_orders(node);
    node.order_lo = std::uint32_t(orders);
    node.order_hi = std::uint32_t(orders >> 32);
  }
  s.frame.node_count = std::uint32_t(s.nodes.size());
  return s;
}

TEST(Kernel, AWalkThroughATreeDeeperThanItsAncestorBitsFindsEveryHit) {
  const std::uint32_t n = 80;
  const PackedScene s = chain_scene(n);
  const auto ctx = context_of(s);
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int hits = 0;
  for (std::uint32_t k = 0; k < n; ++k) {
    // Straight down onto triangle k, and slanted rays from above it: each
    // walk goes down the chain and back up through all of it.
    const float x = float(k) + 0.2f;
    for (const glm::vec3 dir : {glm::vec3(0, -1, 0), glm::vec3(u(rng), -1.0f, u(rng)),
                                glm::vec3(8.0f * u(rng), -1.0f, u(rng))}) {
      const kernel::Ray ray = kernel::make_ray(glm::vec3(x, 1, -0.5f), kernel::k_normalize(dir));
      kernel::Hit brute = kernel::no_hit(3e38f);
      for (std::uint32_t t = 0; t < s.tri_geom.size(); ++t)
        kernel::intersect_triangle(ray, s.tri_geom[t], t, brute);
      const kernel::Hit whole = kernel::trace_closest(ctx, ray, 3e38f);
      ASSERT_EQ(whole.prim, brute.prim) << "ray above triangle " << k;
      EXPECT_EQ(whole.t, brute.t) << "ray above triangle " << k;
      hits += whole.prim != gpu::kNoPrim;
      // One budget unit at a time, stopped and resumed from the WalkState alone.
      gpu::WalkState w = kernel::begin_walk(ray.origin, ray.dir, 3e38f);
      for (int calls = 0; !kernel::walk_over(w) && calls < 100000; ++calls) {
        int budget = 1;
        kernel::walk_bvh(ctx, w, false, budget);
      }
      EXPECT_TRUE(kernel::walk_over(w));
      EXPECT_EQ(w.hit_prim, whole.prim) << "ray above triangle " << k;
      EXPECT_EQ(w.hit_t, whole.t) << "ray above triangle " << k;
    }
  }
  EXPECT_GT(hits, int(n));
  // The straight-down ray onto the deepest triangle meets it at distance 1.
  const kernel::Hit last = closest(s, {float(n - 1) + 0.2f, 1, -0.5f}, {0, -1, 0});
  EXPECT_EQ(hit_prim(s, last), n - 1);
  EXPECT_EQ(last.t, 1.0f);
}

TEST(Kernel, CameraFollowsTheSpecFormula) {
  PackedScene s = scene_of({});
  s.frame.width = 4;
  s.frame.height = 2;
  s.frame.cam_eye = {0, 0, 0};
  s.frame.cam_forward = {0, 0, -1};
  s.frame.cam_right = {1, 0, 0};
  s.frame.cam_up = {0, 1, 0};
  s.frame.tan_half_vfov = 1.0f;  // vfov 90
  s.frame.aspect = 2.0f;
  // Pixel (0,0) centre: a = (2*0.5/4 - 1) * 1 * 2 = -1.5, b = (1 - 2*0.5/2) * 1 = 0.5.
  const kernel::Ray r = kernel::camera_ray(s.frame, 0.5f, 0.5f);
  const glm::vec3 expected = glm::normalize(glm::vec3(-1.5f, 0.5f, -1.0f));
  EXPECT_NEAR(r.dir.x, expected.x, 1e-7f);
  EXPECT_NEAR(r.dir.y, expected.y, 1e-7f);
  EXPECT_NEAR(r.dir.z, expected.z, 1e-7f);
}

TEST(Kernel, OctantIsTheSignsOfTheDirectionZerosCountingAsPositive) {
  auto octant = [](glm::vec3 dir) {
    return kernel::ray_octant(kernel::make_box_lanes(kernel::make_ray(glm::vec3(0), dir)));
  };
  EXPECT_EQ(octant(glm::vec3(1, 1, 1)), 0u);
  EXPECT_EQ(octant(glm::vec3(-1, 1, 1)), 1u);
  EXPECT_EQ(octant(glm::vec3(1, -1, 1)), 2u);
  EXPECT_EQ(octant(glm::vec3(1, 1, -1)), 4u);
  EXPECT_EQ(octant(glm::vec3(-0.0f, 0, -1)), 4u);
}

TEST(Kernel, ThePreludesNodeReadsAreTheKernelsOwn) {
  // The C++ prelude reads a node's octant order as one byte and a plane at a
  // per-ray offset (K_OCTANT_ORDER, K_NODE_PLANE); GLSL reads the fields.
  gpu::WideNode node{};
  node.order_lo = 0x44332211u;
  node.order_hi = 0x88776655u;
  node.lo_x = glm::vec4(1, 2, 3, 4);
  node.hi_x = glm::vec4(5, 6, 7, 8);
  node.lo_z = glm::vec4(-1, -2, -3, -4);
  node.hi_z = glm::vec4(-5, -6, -7, -8);
  for (std::uint32_t octant = 0; octant < 8; ++octant) {
    EXPECT_EQ(kernel::octant_order_byte(node, octant), kernel::octant_order(node, octant));
    EXPECT_EQ(kernel::octant_order_byte(node, octant), 0x11u * (octant + 1));
  }
  EXPECT_EQ(kernel::node_plane(node, offsetof(gpu::WideNode, lo_x), 0), node.lo_x);
  EXPECT_EQ(kernel::node_plane(node, offsetof(gpu::WideNode, lo_x), 1), node.hi_x);
  EXPECT_EQ(kernel::node_plane(node, offsetof(gpu::WideNode, lo_z), 1), node.hi_z);
}

TEST(Kernel, PositionsAfterASlotFollowTheOrder) {
  const std::uint32_t order = 2u | 0u << 2 | 3u << 4 | 1u << 6;  // slots 2, 0, 3, 1
  EXPECT_EQ(kernel::positions_after(order, 2u), 0b1110u);
  EXPECT_EQ(kernel::positions_after(order, 0u), 0b1100u);
  EXPECT_EQ(kernel::positions_after(order, 3u), 0b1000u);
  EXPECT_EQ(kernel::positions_after(order, 1u), 0u);
  // Slot hits 0 and 1 are positions 1 and 3 of that order.
  EXPECT_EQ(kernel::ordered_hits(0b0011u, order), 0b1010u);
}

TEST(Kernel, IntegerPowerIsExactForSmallCases) {
  EXPECT_EQ(kernel::k_pow_int(0.5f, 0u), 1.0f);
  EXPECT_EQ(kernel::k_pow_int(0.5f, 5u), 0.03125f);
  EXPECT_EQ(kernel::k_pow_int(2.0f, 10u), 1024.0f);
}

}  // namespace
}  // namespace smoothrt
