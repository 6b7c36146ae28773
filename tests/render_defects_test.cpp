// Regression tests for shading and intersection defects found from outside
// (issue 18): each scene below rendered wrong before its fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "cpu_ref/cpu_backend.h"
#include "cpu_ref/kernel_prelude.h"
#include "image/image_io.h"
#include "scene/scene_builder.h"
#include "test_support.h"

namespace smoothrt {
namespace {

TraceResult trace_on_cpu(const SceneDesc& desc, const SceneOverrides& overrides = {}) {
  SceneStats stats;
  const PackedScene scene = build_scene(desc, overrides, stats);
  TraceOptions options;
  options.threads = 2;
  return CpuBackend().trace(scene, options);
}

// Pixels whose 8-bit sRGB colour differs by more than `tolerance` in a channel.
std::size_t pixels_differing(const TraceResult& a, const TraceResult& b, int tolerance) {
  EXPECT_EQ(a.pixels.size(), b.pixels.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(linear_to_srgb8(a.pixels[i].color[c])) -
                   int(linear_to_srgb8(b.pixels[i].color[c]))) > tolerance) {
        ++n;
        break;
      }
  return n;
}

CameraDesc look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up = {0.0f, 1.0f, 0.0f},
                   float vfov_degrees = 40.0f) {
  CameraDesc camera;
  camera.eye = eye;
  camera.target = target;
  camera.up = up;
  camera.vfov_degrees = vfov_degrees;
  return camera;
}

ObjectDesc inline_object(const std::string& name, const std::string& obj) {
  ObjectDesc object;
  object.mesh_path = name;
  object.mesh_text = obj;
  return object;
}

// The unit cube, faces wound outwards; `reversed` faces wound inwards.
std::string cube_obj(std::initializer_list<int> reversed = {}) {
  const char* faces[6] = {"1 2 3 4", "5 8 7 6", "1 5 6 2", "2 6 7 3", "3 7 8 4", "5 1 4 8"};
  const char* flipped[6] = {"4 3 2 1", "6 7 8 5", "2 6 5 1", "3 7 6 2", "4 8 7 3", "8 4 1 5"};
  std::string obj =
      "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
      "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n";
  for (int f = 0; f < 6; ++f) {
    bool flip = false;
    for (int r : reversed) flip = flip || r == f;
    obj += std::string("f ") + (flip ? flipped[f] : faces[f]) + "\n";
  }
  return obj;
}

// A lit cube on a floor with two point lights, all moved by `offset`.
SceneDesc cube_scene(const std::string& obj, glm::vec3 offset) {
  SceneDesc desc;
  desc.source = "cube scene";
  desc.image = {96, 72, 1};
  desc.max_bounces = 1;
  ObjectDesc cube = inline_object("cube.obj", obj);
  cube.transform = glm::translate(glm::mat4(1.0f), offset);
  desc.objects.push_back(cube);
  desc.floor = FloorDesc{offset.y - 0.5f, 6.0f, 1, std::nullopt};
  MaterialDesc floor;
  floor.mirror = 0.3f;
  desc.materials.push_back(floor);
  desc.camera = look_at(offset + glm::vec3(2.0f, 1.5f, 3.0f), offset);
  for (glm::vec3 p : {glm::vec3(-2.0f, 3.0f, 1.0f), glm::vec3(1.5f, 2.5f, -2.0f)}) {
    LightDesc light;
    light.type = LightDesc::Type::Point;
    light.position = offset + p;
    light.intensity = 8.0f;
    desc.lights.push_back(light);
  }
  return desc;
}

// Rays once started 2e-5 x the scene's coordinates off the surface: 2.8
// units for a unit cube at 1e5, which lost its shadow and its lit faces.
// The offset now follows the hit point's own rounding (a few ulps), so the
// picture holds as far out as the coordinates resolve the cube.
TEST(RenderDefects, ACubeFarFromTheOriginLooksAsAtTheOrigin) {
  SceneOverrides flat;
  flat.smoothing = SmoothingMode::Flat;
  const TraceResult home = trace_on_cpu(cube_scene(cube_obj(), glm::vec3(0.0f)), flat);
  for (float at : {1.0e4f, 1.0e5f}) {
    const TraceResult far = trace_on_cpu(cube_scene(cube_obj(), glm::vec3(at, 0.0f, -at)), flat);
    // At 1e5 a float step is 1/128 of the cube: edges move by a pixel here
    // and there, nothing more.
    EXPECT_LT(pixels_differing(home, far, 16), home.pixels.size() / 50) << "offset " << at;
  }
}

// The vertex normals were flipped by the geometric side before the
// terminator lift, so faces wound against their neighbours pushed shadow
// rays into the surface: acne over both reversed faces.
TEST(RenderDefects, FacesWoundAgainstTheirNeighboursShadeLikeThePlainCube) {
  SceneOverrides smooth;
  smooth.level = 8;
  const TraceResult plain = trace_on_cpu(cube_scene(cube_obj(), glm::vec3(0.0f)), smooth);
  const TraceResult reversed = trace_on_cpu(cube_scene(cube_obj({0, 3}), glm::vec3(0.0f)), smooth);
  EXPECT_LE(pixels_differing(plain, reversed, 2), plain.pixels.size() / 1000);
}

std::string mirrored_in_x(const std::string& obj) {
  std::istringstream in(obj);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) {
      float x = 0, y = 0, z = 0;
      std::sscanf(line.c_str(), "v %f %f %f", &x, &y, &z);
      char buffer[96];
      std::snprintf(buffer, sizeof buffer, "v %.9g %.9g %.9g", -double(x), double(y), double(z));
      line = buffer;
    }
    out += line + "\n";
  }
  return out;
}

// A mirroring transform flips the winding but not the vertex normals: the
// same fault as above covered the object in self-shadow specks. It must
// render as the same mesh mirrored in the file (the case: the
// 1k-triangle bunny, bezier level 3, a floor and two lights).
TEST(RenderDefects, ANegativeScaleRendersAsTheMeshMirroredInTheFile) {
  const std::string bunny = test::read_file(test::mesh_path("bunny_1k_tri.obj"));
  SceneDesc by_transform;
  by_transform.source = "mirrored bunny";
  by_transform.image = {240, 180, 1};
  by_transform.objects.push_back(inline_object("bunny.obj", bunny));
  by_transform.objects[0].transform = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
  by_transform.floor = FloorDesc{};
  for (glm::vec3 d : {glm::vec3(0.5f, -1.0f, -0.7f), glm::vec3(-0.8f, -0.6f, -0.3f)}) {
    LightDesc light;
    light.direction = glm::normalize(d);
    by_transform.lights.push_back(light);
  }
  SceneDesc in_file = by_transform;
  in_file.objects[0] = inline_object("mirrored.obj", mirrored_in_x(bunny));
  SceneOverrides bezier;
  bezier.smoothing = SmoothingMode::Bezier;
  bezier.level = 3;
  const TraceResult a = trace_on_cpu(by_transform, bezier);
  const TraceResult b = trace_on_cpu(in_file, bezier);
  EXPECT_LE(pixels_differing(a, b, 40), a.pixels.size() / 2000);
}

// A 2x2 quad under a point light 0.25 above its centre: the centre pixel
// sees intensity / 0.25^2 = 16 exactly below the light, however large the
// rest of the scene (a far triangle once made it 26 % brighter by growing
// the shadow-ray offset the falloff was measured from).
TEST(RenderDefects, PointLightFallsOffFromTheHitPoint) {
  for (bool far_triangle : {false, true}) {
    SceneDesc desc;
    desc.source = "falloff";
    desc.image = {33, 33, 1};
    desc.ambient = glm::vec3(0.0f);
    desc.background = glm::vec3(0.0f);
    desc.materials[0].diffuse = glm::vec3(1.0f);
    desc.materials[0].specular = glm::vec3(0.0f);
    std::string obj = "v -1 0 -1\nv -1 0 1\nv 1 0 1\nv 1 0 -1\nf 1 2 3 4\n";
    if (far_triangle) obj += "v 1000 0 -1000\nv 1000.01 0 -1000\nv 1000 0.01 -1000\nf 5 6 7\n";
    desc.objects.push_back(inline_object("quad.obj", obj));
    desc.camera = look_at({0.0f, 3.0f, 0.0f}, glm::vec3(0.0f), {0.0f, 0.0f, -1.0f});
    LightDesc light;
    light.type = LightDesc::Type::Point;
    light.position = {0.0f, 0.25f, 0.0f};
    desc.lights.push_back(light);
    SceneOverrides flat;
    flat.smoothing = SmoothingMode::Flat;
    const TraceResult r = trace_on_cpu(desc, flat);
    const gpu::PixelOut& centre = r.pixels[16 * 33 + 16];
    ASSERT_NE(centre.primid, gpu::kNoPrim);
    EXPECT_NEAR(centre.color.x, 16.0f, 16.0f * 1e-5f) << "far triangle: " << far_triangle;
  }
}

// A point light exactly on the point a ray hits has no direction from it
// (0 / 0): the shadow ray's NaN direction walked for ever on both backends.
// It now lights nothing there, and a light so near that 1 / d^2 overflows
// gives the brightest finite radiance: every pixel finite.
TEST(RenderDefects, APointLightOnTheHitPointLightsNothingThere) {
  SceneDesc desc;
  desc.source = "light_on_surface";
  desc.image = {3, 3, 1};
  // The centre ray meets the flat cube's front face (z = 1, a diamond)
  // exactly at its centre, where the light is.
  ObjectDesc cube;
  cube.mesh_path = test::mesh_path("catmark_cube.obj");
  desc.objects.push_back(cube);
  desc.camera = look_at({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 1.0f});
  for (const glm::vec3& at : {glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0000001f)}) {
    LightDesc light;
    light.type = LightDesc::Type::Point;
    light.position = at;
    light.intensity = 1e30f;  // 1 / d^2 of the second overflows
    // Two such lights, two samples and a perfect mirror: each sum of light
    // would overflow, and inf times the mirror's 1 - m = 0 was NaN.
    desc.lights = {light, light};
    desc.image.spp = 2;
    desc.materials[0].mirror = at.z > 1.0f ? 1.0f : 0.0f;
    SceneOverrides flat;
    flat.smoothing = SmoothingMode::Flat;
    const TraceResult r = trace_on_cpu(desc, flat);
    for (const gpu::PixelOut& p : r.pixels)
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(p.color[c])) << at.z;
    ASSERT_NE(r.pixels[4].primid, gpu::kNoPrim);
  }
}

// Reflectance m blends: (1 - m) x the surface's own shading + m x the
// reflection, so a perfect mirror facing the sky shows exactly the sky.
TEST(RenderDefects, APerfectMirrorShowsExactlyWhatItReflects) {
  SceneDesc desc;
  desc.source = "mirror";
  desc.image = {16, 16, 1};
  desc.background = {0.2f, 0.4f, 0.8f};
  desc.ambient = glm::vec3(0.1f);
  desc.materials[0].diffuse = glm::vec3(0.5f);
  desc.materials[0].mirror = 1.0f;
  desc.objects.push_back(
      inline_object("quad.obj", "v -4 0 -4\nv -4 0 4\nv 4 0 4\nv 4 0 -4\nf 1 2 3 4\n"));
  desc.camera = look_at({0.0f, 1.0f, 2.0f}, glm::vec3(0.0f), {0.0f, 1.0f, 0.0f}, 20.0f);
  SceneOverrides flat;
  flat.smoothing = SmoothingMode::Flat;
  const TraceResult r = trace_on_cpu(desc, flat);
  const gpu::PixelOut& centre = r.pixels[8 * 16 + 8];
  ASSERT_NE(centre.primid, gpu::kNoPrim);
  EXPECT_EQ(centre.color, desc.background);
}

// Appends the OBJ vertices of n points on the unit circle in the plane y = 0
// and returns them as the floats the file holds.
std::vector<glm::vec3> add_unit_ring(std::string& obj, int n) {
  std::vector<glm::vec3> ring(n);
  char line[96];
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    ring[i] = glm::vec3(float(std::cos(a)), 0.0f, float(std::sin(a)));
    std::snprintf(line, sizeof line, "v %.9g 0 %.9g\n", double(ring[i].x), double(ring[i].z));
    obj += line;
  }
  return ring;
}

// A closed cone whose side is one fan of 30,000 slivers around the apex,
// smoothed (auto, level 2) and framed as a bare mesh: no ray inside its
// outline may miss. The cone is convex, so a pixel between two hit pixels
// of its row is inside. (The issue saw 9 such holes at 256x256 with
// Moller-Trumbore's slack; the spoke test below hits the cause directly:
// 1,618 misses of 20,000 rays before, none now.)
TEST(RenderDefects, NoRaySlipsThroughAFanOfThirtyThousandSlivers) {
  constexpr int kRing = 30000;
  std::string obj = "v 0 1 0\nv 0 0 0\n";  // apex 1, base centre 2
  add_unit_ring(obj, kRing);
  char line[96];
  for (int i = 0; i < kRing; ++i) {
    const int r0 = 3 + i, r1 = 3 + (i + 1) % kRing;
    std::snprintf(line, sizeof line, "f 1 %d %d\nf 2 %d %d\n", r1, r0, r0, r1);
    obj += line;
  }
  SceneDesc desc;
  desc.source = "cone";
  desc.image = {256, 256, 1};
  desc.objects.push_back(inline_object("cone.obj", obj));
  SceneOverrides overrides;
  overrides.level = 2;
  overrides.primary_only = true;
  const TraceResult r = trace_on_cpu(desc, overrides);
  std::size_t hits = 0, holes = 0;
  for (std::uint32_t y = 0; y < r.height; ++y) {
    const gpu::PixelOut* row = &r.pixels[std::size_t(y) * r.width];
    std::uint32_t first = r.width, last = 0;
    for (std::uint32_t x = 0; x < r.width; ++x)
      if (row[x].primid != gpu::kNoPrim) {
        first = std::min(first, x);
        last = x;
        ++hits;
      }
    for (std::uint32_t x = first; x < last; ++x)
      if (row[x].primid == gpu::kNoPrim) ++holes;
  }
  EXPECT_GT(hits, 10000u);
  EXPECT_EQ(holes, 0u);
}

// The same at the level of single rays: 20,000 rays from random points above
// a flat fan of 30,000 slivers, each aimed at a random point of a spoke (the
// edge two slivers share), where rounding alone decides. Every one must hit.
TEST(RenderDefects, RaysAimedAtTheSpokesOfAHighValenceFanAllHit) {
  constexpr int kRing = 30000;
  std::string obj = "v 0 0 0\n";
  const std::vector<glm::vec3> ring = add_unit_ring(obj, kRing);
  char line[96];
  for (int i = 0; i < kRing; ++i) {
    std::snprintf(line, sizeof line, "f 1 %d %d\n", 2 + (i + 1) % kRing, 2 + i);
    obj += line;
  }
  SceneDesc desc;
  desc.source = "fan";
  desc.image = {1, 1, 1};
  desc.objects.push_back(inline_object("fan.obj", obj));
  SceneOverrides flat;
  flat.smoothing = SmoothingMode::Flat;
  SceneStats stats;
  const PackedScene scene = build_scene(desc, flat, stats);
  const kernel::KernelContext ctx = kernel::kernel_context(scene);
  std::mt19937 rng(18);
  std::uniform_real_distribution<float> along(0.02f, 0.98f), side(-0.7f, 0.7f), up(0.5f, 4.0f);
  std::uniform_int_distribution<int> spoke(0, kRing - 1);
  int misses = 0;
  for (int k = 0; k < 20000; ++k) {
    const glm::vec3 target = ring[spoke(rng)] * along(rng);
    const glm::vec3 origin = target + glm::vec3(side(rng), up(rng), side(rng));
    const kernel::Ray ray = kernel::make_ray(origin, kernel::k_normalize(target - origin));
    if (kernel::trace_closest(ctx, ray, 3e38f).prim == gpu::kNoPrim) ++misses;
  }
  EXPECT_EQ(misses, 0);
}

}  // namespace
}  // namespace smoothrt
