// The Vulkan backend against the CPU reference on small hand-made scenes:
// the same PackedScene must give bit-identical pixels and the same ray
// counts. Skipped where no Vulkan device is available; with
// SMOOTHRT_VALIDATION=1 every test also requires the validation layer to
// have stayed silent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "bvh/bvh_collapse.h"
#include "bvh/bvh_flatten.h"
#include "cpu_ref/cpu_backend.h"
#include "cpu_ref/kernel_prelude.h"
#include "scene/scene_builder.h"
#include "test_support.h"
#include "vulkan/vulkan_backend.h"

namespace smoothrt {
namespace {

using glm::vec3;

struct Triangle {
  vec3 a, b, c;
};

// Sets an environment variable (or removes it, for nullptr) for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

struct SceneSpec {
  std::vector<Triangle> triangles;
  std::uint32_t leaf_size = 2;
  std::uint32_t bvh_width = gpu::kBvhWidth;
  std::uint32_t width = 64, height = 48, spp = 1;
  vec3 eye{0.3f, 1.6f, 4.0f}, target{0.0f, 0.4f, 0.0f}, up{0.0f, 1.0f, 0.0f};
  float vfov_degrees = 45.0f;
  std::uint32_t mode = gpu::kModeColor;
  bool point_light = false;
};

// The ground (two triangles) and one triangle floating above it.
std::vector<Triangle> three_triangles() {
  return {{{-2, 0, -2}, {-2, 0, 2}, {2, 0, 2}},
          {{-2, 0, -2}, {2, 0, 2}, {2, 0, -2}},
          {{-0.6f, 0.3f, 0.2f}, {0.6f, 0.3f, 0.0f}, {0.0f, 1.3f, -0.4f}}};
}

// The three above plus a fan of nine small triangles.
std::vector<Triangle> twelve_triangles() {
  std::vector<Triangle> triangles = three_triangles();
  for (int i = 0; i < 9; ++i) {
    const float x = -1.2f + 0.3f * float(i);
    const float y = 0.2f + 0.05f * float(i % 3);
    triangles.push_back({{x, y, 0.8f}, {x + 0.25f, y, 0.9f}, {x + 0.1f, y + 0.35f, 0.6f}});
  }
  return triangles;
}

// A real BVH over the scene's triangles as they are ordered: split at the
// middle of the index range down to leaves of `leaf_size`, collapsed to
// `width` children per node and flattened by the product's own code, the
// triangle arrays put in its leaf order.
void attach_middle_split_bvh(PackedScene& scene, std::uint32_t leaf_size, std::uint32_t width) {
  BvhTree tree;
  tree.prim_order.resize(scene.tri_geom.size());
  for (std::uint32_t k = 0; k < tree.prim_order.size(); ++k) tree.prim_order[k] = k;
  auto build = [&](auto&& self, std::uint32_t first, std::uint32_t count) -> std::uint32_t {
    const auto index = std::uint32_t(tree.nodes.size());
    tree.nodes.emplace_back();
    Aabb box;
    for (std::uint32_t k = first; k < first + count; ++k) {
      box.grow(scene.tri_geom[k].v0);
      box.grow(scene.tri_geom[k].v1);
      box.grow(scene.tri_geom[k].v2);
    }
    tree.nodes[index].bounds = box;
    if (count <= leaf_size) {
      tree.nodes[index].first = first;
      tree.nodes[index].count = count;
    } else {
      const std::uint32_t left = self(self, first, count / 2);
      const std::uint32_t right = self(self, first + count / 2, count - count / 2);
      tree.nodes[index].left = left;
      tree.nodes[index].right = right;
    }
    return index;
  };
  if (!scene.tri_geom.empty()) build(build, 0, std::uint32_t(scene.tri_geom.size()));
  FlatBvh flat = flatten_wide(collapse_bvh(tree, width));
  const std::vector<gpu::TriGeom> geom = scene.tri_geom;
  const std::vector<gpu::TriShade> shade = scene.tri_shade;
  for (std::size_t k = 0; k < flat.prim_order.size(); ++k) {
    scene.tri_geom[k] = geom[flat.prim_order[k]];
    scene.tri_shade[k] = shade[flat.prim_order[k]];
  }
  scene.nodes = std::move(flat.nodes);
  scene.frame.node_count = std::uint32_t(scene.nodes.size());
  scene.frame.bvh_width = width;
  scene.frame.tri_count = std::uint32_t(scene.tri_geom.size());
}

// A PackedScene by hand: the triangles, a BVH with leaves of `leaf_size`
// consecutive triangles and nodes of up to `bvh_width` children, one
// checkered, slightly mirroring material, a directional light (and a point
// light on request), and the SPEC section 4 camera.
PackedScene make_scene(const SceneSpec& spec) {
  PackedScene scene;
  const std::size_t count = spec.triangles.size();

  for (std::size_t i = 0; i < count; ++i) {
    const Triangle& t = spec.triangles[i];
    gpu::TriGeom g{};
    g.v0 = t.a;
    g.v1 = t.b;
    g.v2 = t.c;
    g.prim_id = std::uint32_t(i);
    g.material = 0;
    g.object = 0;
    scene.tri_geom.push_back(g);
    // Vertex normals tilted away from the face normal, so that shading
    // interpolates something and the terminator offset moves points.
    const vec3 n = glm::normalize(glm::cross(g.v1 - g.v0, g.v2 - g.v0));
    const vec3 centre = (t.a + t.b + t.c) / 3.0f;
    gpu::TriShade s{};
    s.n0 = glm::normalize(n + 0.3f * (t.a - centre));
    s.n1 = glm::normalize(n + 0.3f * (t.b - centre));
    s.n2 = glm::normalize(n + 0.3f * (t.c - centre));
    scene.tri_shade.push_back(s);
  }
  attach_middle_split_bvh(scene, spec.leaf_size, spec.bvh_width);

  gpu::Material m{};
  m.diffuse = vec3(0.7f, 0.5f, 0.3f);
  m.specular_exponent = 24;
  m.specular = vec3(0.3f);
  m.mirror = 0.25f;
  m.checker_color = vec3(0.2f, 0.3f, 0.6f);
  m.checker_scale = 0.5f;
  scene.materials.push_back(m);

  gpu::Light sun{};
  sun.type = gpu::kLightDirectional;
  sun.position = vec3(-0.4f, -1.0f, -0.6f);  // the direction the light travels
  sun.radiance = vec3(1.0f, 0.95f, 0.9f);
  scene.lights.push_back(sun);
  if (spec.point_light) {
    gpu::Light lamp{};
    lamp.type = gpu::kLightPoint;
    lamp.position = vec3(1.0f, 2.0f, 1.5f);
    lamp.radiance = vec3(3.0f, 2.0f, 1.0f);
    scene.lights.push_back(lamp);
  }

  if (spec.spp == 1) {
    scene.samples = {{0.5f, 0.5f}};
  } else {
    for (std::uint32_t s = 0; s < spec.spp; ++s)  // a fixed grid for the test
      scene.samples.push_back({(float(s % 2) + 0.5f) * 0.5f, (float(s / 2 % 2) + 0.5f) * 0.5f});
  }

  gpu::FrameParams& f = scene.frame;
  const vec3 forward = glm::normalize(spec.target - spec.eye);
  const vec3 right = glm::normalize(glm::cross(forward, spec.up));
  f.cam_eye = spec.eye;
  f.cam_forward = forward;
  f.cam_right = right;
  f.cam_up = glm::cross(right, forward);
  f.width = spec.width;
  f.height = spec.height;
  f.spp = spec.spp;
  f.max_bounces = 1;
  f.background = vec3(0.1f, 0.2f, 0.35f);
  f.light_count = std::uint32_t(scene.lights.size());
  f.ambient = vec3(0.05f);
  f.mode = spec.mode;
  f.tan_half_vfov = std::tan(glm::radians(spec.vfov_degrees) * 0.5f);
  f.aspect = float(spec.width) / float(spec.height);
  f.tri_count = std::uint32_t(scene.tri_geom.size());
  return scene;
}

// A wavy heightfield of 2 * side * side triangles with a real BVH: cells in
// Morton order, split at the middle of the index range down to leaves of
// four triangles, so that even millions of triangles trace quickly.
PackedScene make_heightfield_scene(std::uint32_t side) {
  SceneSpec spec;
  spec.eye = vec3(0.0f, 2.5f, 3.0f);
  spec.target = vec3(0.0f, 0.0f, 0.0f);
  spec.triangles = three_triangles();
  PackedScene scene = make_scene(spec);  // materials, lights, samples, camera
  scene.nodes.clear();
  scene.tri_geom.clear();
  scene.tri_shade.clear();

  auto height = [&](std::uint32_t i, std::uint32_t j) {
    const float x = -2.0f + 4.0f * float(i) / float(side), z = -2.0f + 4.0f * float(j) / float(side);
    return vec3(x, 0.15f * std::sin(5.0f * x) * std::cos(4.0f * z), z);
  };
  std::uint32_t bits = 0;
  while ((1u << bits) < side) ++bits;
  scene.tri_geom.reserve(std::size_t(2) * side * side);
  for (std::uint64_t code = 0; code < (std::uint64_t(1) << (2 * bits)); ++code) {
    std::uint32_t i = 0, j = 0;
    for (std::uint32_t b = 0; b < bits; ++b) {
      i |= std::uint32_t((code >> (2 * b)) & 1u) << b;
      j |= std::uint32_t((code >> (2 * b + 1)) & 1u) << b;
    }
    if (i >= side || j >= side) continue;
    const vec3 p00 = height(i, j), p10 = height(i + 1, j), p01 = height(i, j + 1),
               p11 = height(i + 1, j + 1);
    for (const Triangle& t : {Triangle{p00, p01, p11}, Triangle{p00, p11, p10}}) {
      gpu::TriGeom g{};
      g.v0 = t.a;
      g.v1 = t.b;
      g.v2 = t.c;
      g.prim_id = std::uint32_t(scene.tri_geom.size());
      scene.tri_geom.push_back(g);
      gpu::TriShade sh{};
      sh.n0 = sh.n1 = sh.n2 = glm::normalize(glm::cross(g.v1 - g.v0, g.v2 - g.v0));
      scene.tri_shade.push_back(sh);
    }
  }

  attach_middle_split_bvh(scene, 4, gpu::kBvhWidth);
  return scene;
}

std::string describe(const gpu::PixelOut& p) {
  char text[200];
  std::snprintf(text, sizeof text, "color (%.9g %.9g %.9g) primid %u normal (%.9g %.9g %.9g) depth %.9g",
                double(p.color.x), double(p.color.y), double(p.color.z), p.primid,
                double(p.normal.x), double(p.normal.y), double(p.normal.z), double(p.depth));
  return text;
}

// Bit-identical pixels, equal ray counts, and a picture with hits and misses.
void expect_identical(const TraceResult& cpu, const TraceResult& gpu) {
  ASSERT_EQ(gpu.width, cpu.width);
  ASSERT_EQ(gpu.height, cpu.height);
  ASSERT_EQ(gpu.pixels.size(), cpu.pixels.size());
  std::size_t differing = 0, hits = 0;
  std::string first;
  for (std::size_t i = 0; i < cpu.pixels.size(); ++i) {
    if (cpu.pixels[i].primid != gpu::kNoPrim) ++hits;
    if (std::memcmp(&cpu.pixels[i], &gpu.pixels[i], sizeof(gpu::PixelOut)) == 0) continue;
    if (differing++ == 0)
      first = "pixel (" + std::to_string(i % cpu.width) + ", " + std::to_string(i / cpu.width) +
              "): cpu " + describe(cpu.pixels[i]) + "; vulkan " + describe(gpu.pixels[i]);
  }
  EXPECT_EQ(differing, 0u) << "first difference at " << first;
  EXPECT_EQ(gpu.rays, cpu.rays);
  EXPECT_EQ(gpu.primary_rays, cpu.primary_rays);
  EXPECT_GT(hits, 0u) << "the test scene should be visible";
  EXPECT_LT(hits, cpu.pixels.size()) << "the test scene should leave some background";
}

TraceResult trace_cpu(const PackedScene& scene) {
  CpuBackend cpu;
  TraceOptions options;
  options.threads = 2;
  return cpu.trace(scene, options);
}

class VulkanBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    validation_messages_ = vulkan_validation_message_count();
    backend_ = make({});
  }
  void TearDown() override {
    if (vulkan_validation_requested()) {
      EXPECT_EQ(vulkan_validation_message_count(), validation_messages_)
          << "the validation layer reported problems (see stderr)";
    }
  }

  // A backend, or a skipped test where there is no Vulkan.
  std::unique_ptr<TraceBackend> make(const VulkanBackendOptions& options) {
    try {
      return create_vulkan_backend(std::nullopt, options);
    } catch (const VulkanUnavailable& e) {
      skip_reason_ = e.what();
      return nullptr;
    }
  }

  void expect_matches_cpu(TraceBackend& backend, const PackedScene& scene) {
    const TraceResult gpu = backend.trace(scene, {});
    expect_identical(trace_cpu(scene), gpu);
  }

  std::unique_ptr<TraceBackend> backend_;
  std::string skip_reason_;
  std::uint64_t validation_messages_ = 0;
};

#define SKIP_WITHOUT_VULKAN() \
  if (!backend_) GTEST_SKIP() << "no Vulkan device: " << skip_reason_

TEST_F(VulkanBackendTest, MatchesCpuAtOneSample) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec spec;
  spec.triangles = three_triangles();
  expect_matches_cpu(*backend_, make_scene(spec));
}

TEST_F(VulkanBackendTest, MatchesCpuAtFourSamples) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec spec;
  spec.triangles = three_triangles();
  spec.spp = 4;
  expect_matches_cpu(*backend_, make_scene(spec));
}

TEST_F(VulkanBackendTest, MatchesCpuInPrimaryMode) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec spec;
  spec.triangles = three_triangles();
  spec.spp = 4;
  spec.mode = gpu::kModePrimary;
  expect_matches_cpu(*backend_, make_scene(spec));
}

TEST_F(VulkanBackendTest, MatchesCpuWithPointLightAndMoreTriangles) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec spec;
  spec.triangles = twelve_triangles();
  spec.point_light = true;
  spec.spp = 4;
  expect_matches_cpu(*backend_, make_scene(spec));
}

// An odd image size puts the centre column and row exactly on the camera
// axes: direction components of exactly zero go through the slab test.
TEST_F(VulkanBackendTest, MatchesCpuWithAxisAlignedRays) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec spec;
  spec.triangles = three_triangles();
  spec.width = 65;
  spec.height = 49;
  spec.eye = vec3(0.0f, 0.6f, 4.0f);
  spec.target = vec3(0.0f, 0.6f, 0.0f);
  expect_matches_cpu(*backend_, make_scene(spec));
}

TEST_F(VulkanBackendTest, MatchesCpuWithChunksOfTwoElements) {
  SKIP_WITHOUT_VULKAN();
  VulkanBackendOptions options;
  options.chunk_shift = 1;
  const auto backend = make(options);
  SceneSpec spec;
  spec.bvh_width = 2;
  spec.triangles = three_triangles();  // 1 binary node and 3 triangles: 2 chunks of triangles
  expect_matches_cpu(*backend, make_scene(spec));
  spec.triangles = twelve_triangles();  // 5 binary nodes: 3 chunks; 12 triangles: 6 chunks
  spec.point_light = true;
  expect_matches_cpu(*backend, make_scene(spec));
}

TEST_F(VulkanBackendTest, MatchesCpuWithChunksOfOneElement) {
  SKIP_WITHOUT_VULKAN();
  VulkanBackendOptions options;
  options.chunk_shift = 0;
  const auto backend = make(options);
  SceneSpec spec;
  spec.triangles = three_triangles();  // every node and triangle in its own buffer
  spec.leaf_size = 1;                  // 2 binary nodes
  spec.bvh_width = 2;
  expect_matches_cpu(*backend, make_scene(spec));
}

TEST_F(VulkanBackendTest, ChunkShiftComesFromTheEnvironment) {
  SKIP_WITHOUT_VULKAN();
  const ScopedEnv env("SMOOTHRT_VK_CHUNK_SHIFT", "0");
  const auto backend = make({});
  SceneSpec spec;
  spec.triangles = twelve_triangles();  // 12 triangles > 8 chunks of 1
  EXPECT_THROW(backend->trace(make_scene(spec), {}), RuntimeError);
}

TEST_F(VulkanBackendTest, RefusesSceneLargerThanItsChunksWithAnEstimate) {
  SKIP_WITHOUT_VULKAN();
  VulkanBackendOptions options;
  options.chunk_shift = 0;
  const auto backend = make(options);
  SceneSpec spec;
  spec.triangles = twelve_triangles();
  try {
    backend->trace(make_scene(spec), {});
    FAIL() << "expected a RuntimeError";
  } catch (const VulkanUnavailable& e) {
    FAIL() << "not a fallback case: " << e.what();
  } catch (const RuntimeError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("does not fit"), std::string::npos) << message;
    EXPECT_NE(message.find("12 triangles"), std::string::npos) << message;
    EXPECT_NE(message.find("KiB"), std::string::npos) << message;
  }
}

TEST_F(VulkanBackendTest, MatchesCpuWithSmallTilesAndBatches) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec spec;
  spec.triangles = twelve_triangles();
  spec.point_light = true;
  for (const std::uint32_t tile : {24u, 5u}) {  // partial tiles; slots not a multiple of 16 bytes
    VulkanBackendOptions options;
    options.tile_size = tile;
    options.max_tiles_per_batch = 3;
    const auto backend = make(options);
    SCOPED_TRACE("tile size " + std::to_string(tile));
    expect_matches_cpu(*backend, make_scene(spec));
  }
}

// 5.1 million triangles (245 MB of TriGeom) in chunks of 2^21 elements:
// several chunks per array, so the pipeline specialised for that chunk count
// runs on a real split. Then a one-chunk scene on the same
// backend: it must switch back to the one-chunk pipeline.
TEST_F(VulkanBackendTest, MatchesCpuOnFiveMillionTrianglesInSeveralChunks) {
  SKIP_WITHOUT_VULKAN();
  VulkanBackendOptions options;
  options.chunk_shift = 21;
  const auto backend = make(options);
  const PackedScene scene = make_heightfield_scene(1600);
  ASSERT_GT(scene.tri_geom.size(), std::size_t(2) << 21);
  expect_matches_cpu(*backend, scene);
  SceneSpec small;
  small.triangles = twelve_triangles();
  expect_matches_cpu(*backend, make_scene(small));
}

TEST_F(VulkanBackendTest, ReusesBuffersAcrossScenesOfDifferentSizes) {
  SKIP_WITHOUT_VULKAN();
  SceneSpec small, large;
  small.triangles = three_triangles();
  large.triangles = twelve_triangles();
  large.point_light = true;
  large.spp = 4;
  large.width = 80;
  expect_matches_cpu(*backend_, make_scene(small));
  expect_matches_cpu(*backend_, make_scene(large));
  expect_matches_cpu(*backend_, make_scene(small));
}

TEST_F(VulkanBackendTest, ReportsProgressUpToOne) {
  SKIP_WITHOUT_VULKAN();
  VulkanBackendOptions options;
  options.tile_size = 8;
  const auto backend = make(options);
  SceneSpec spec;
  spec.triangles = three_triangles();
  std::vector<double> reported;
  TraceOptions trace_options;
  trace_options.progress = [&](double fraction) { reported.push_back(fraction); };
  const TraceResult result = backend->trace(make_scene(spec), trace_options);
  ASSERT_FALSE(reported.empty());
  EXPECT_EQ(reported.back(), 1.0);
  for (std::size_t i = 1; i < reported.size(); ++i) EXPECT_LE(reported[i - 1], reported[i]);
  EXPECT_GT(result.trace_ms, 0.0);
  EXPECT_GT(result.upload_ms, 0.0);
}

// The bunny at 16x12 with 1024 samples, a point light and a mirror floor:
// far more loop iterations per pixel than llvmpipe allows one invocation
// (65535 for all its loops), which once came out at 30-50 % brightness.
PackedScene heavy_pixel_scene(std::uint32_t spp, std::uint32_t lights, std::uint32_t bounces,
                              GeometryKind geometry = GeometryKind::Triangles) {
  SceneDesc desc = default_scene_for_mesh(test::mesh_path("bunny_1k_quad.obj"));
  desc.image = {16, 12, spp};
  desc.max_bounces = bounces;
  MaterialDesc mirror;
  mirror.mirror = 0.5f;
  desc.materials.push_back(mirror);
  desc.floor = FloorDesc{};
  desc.floor->material = 1;
  for (std::uint32_t i = 0; i < lights; ++i) {
    LightDesc light;
    light.type = LightDesc::Type::Point;
    light.position = {-3.0f + 0.05f * float(i), 6.0f, 4.0f};
    light.intensity = 20.0f / float(lights);
    desc.lights.push_back(light);
  }
  SceneOverrides overrides;
  overrides.level = 4;
  overrides.geometry = geometry;
  SceneStats stats;
  return build_scene(desc, overrides, stats);
}

TEST_F(VulkanBackendTest, MatchesCpuOnPixelsOfAThousandSamples) {
  SKIP_WITHOUT_VULKAN();
  const PackedScene scene = heavy_pixel_scene(1024, 1, 1);
  const TraceResult gpu = backend_->trace(scene, {});
  expect_identical(trace_cpu(scene), gpu);
  // The pixels needed several dispatches on llvmpipe; one anywhere else.
  if (backend_->device_name().find("llvmpipe") != std::string::npos) {
    EXPECT_GT(gpu.dispatch_rounds, 1u);
  }
}

TEST_F(VulkanBackendTest, MatchesCpuWithTwoHundredLightsAndFourBounces) {
  SKIP_WITHOUT_VULKAN();
  expect_matches_cpu(*backend_, heavy_pixel_scene(1, 200, 4));
}

TEST_F(VulkanBackendTest, MatchesCpuWhenEveryPixelStopsAfterEachFewNodes) {
  SKIP_WITHOUT_VULKAN();
  const PackedScene scene = heavy_pixel_scene(2, 2, 2);
  TraceOptions options;
  options.loop_budget = 3;
  const TraceResult gpu = backend_->trace(scene, options);
  expect_identical(trace_cpu(scene), gpu);
  EXPECT_GT(gpu.dispatch_rounds, 50u);
}

// The same with the bunny as patches over the triangle floor: walks that
// stop inside a leaf of pieces and resume, in the pipeline of both leaf kinds.
TEST_F(VulkanBackendTest, MatchesCpuWhenPatchWalksStopAfterEachFewNodes) {
  SKIP_WITHOUT_VULKAN();
  const PackedScene scene = heavy_pixel_scene(1, 2, 2, GeometryKind::Patches);
  ASSERT_FALSE(scene.sub_patches.empty());
  ASSERT_FALSE(scene.tri_geom.empty());
  TraceOptions options;
  options.loop_budget = 3 * gpu::kSubPatchCost;
  const TraceResult gpu = backend_->trace(scene, options);
  expect_identical(trace_cpu(scene), gpu);
  EXPECT_GT(gpu.dispatch_rounds, 10u);  // 19 on lavapipe
}

// With a budget past llvmpipe's limit the driver cuts the loops short: the
// backend must say so, not return a wrong image.
TEST_F(VulkanBackendTest, RefusesToReturnAnImageTheDriverCutShort) {
  SKIP_WITHOUT_VULKAN();
  if (backend_->device_name().find("llvmpipe") == std::string::npos)
    GTEST_SKIP() << "only llvmpipe has the loop limit";
  const PackedScene scene = heavy_pixel_scene(1024, 1, 1);
  TraceOptions options;
  options.loop_budget = 1 << 24;
  EXPECT_THROW(backend_->trace(scene, options), RuntimeError);
}

TEST_F(VulkanBackendTest, NamesItsDevice) {
  SKIP_WITHOUT_VULKAN();
  EXPECT_EQ(backend_->name(), "vulkan");
  EXPECT_FALSE(backend_->device_name().empty());
}

TEST_F(VulkanBackendTest, RejectsDeviceIndexOutOfRange) {
  SKIP_WITHOUT_VULKAN();
  EXPECT_THROW(create_vulkan_backend(std::uint32_t(1000)), InputError);
}

TEST_F(VulkanBackendTest, EnumeratesTheDeviceItPicks) {
  SKIP_WITHOUT_VULKAN();
  const std::vector<VulkanDeviceInfo> devices = enumerate_vulkan_devices();
  ASSERT_FALSE(devices.empty());
  for (std::uint32_t i = 0; i < devices.size(); ++i) {
    EXPECT_EQ(devices[i].index, i);
    EXPECT_FALSE(devices[i].name.empty());
    EXPECT_FALSE(devices[i].api_version.empty());
    EXPECT_NE(std::string("discrete integrated virtual cpu other").find(devices[i].type),
              std::string::npos);
  }
  const std::optional<std::uint32_t> best = pick_best_device(devices);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(devices[*best].name, backend_->device_name());
  EXPECT_TRUE(create_vulkan_backend(*best) != nullptr);
}

// The loader rescans drivers for every instance, so pointing it at no driver
// makes this process's next instance fail the way a machine without Vulkan does.
// Validation is off here: the loader's "Found no drivers!" is expected, and
// would otherwise reach stderr as a debug-utils error.
TEST(VulkanFallback, NoDriverMeansVulkanUnavailable) {
  const ScopedEnv validation("SMOOTHRT_VALIDATION", nullptr);
  const ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent");
  const ScopedEnv drivers("VK_DRIVER_FILES", "/nonexistent");
  const ScopedEnv added("VK_ADD_DRIVER_FILES", nullptr);
  EXPECT_THROW(create_vulkan_backend(std::nullopt), VulkanUnavailable);
  EXPECT_THROW(enumerate_vulkan_devices(), VulkanUnavailable);
}

}  // namespace
}  // namespace smoothrt
