// Self-shadow blotches (issue 14, part 1): on the lit side of a smooth
// object, how many pixels does the renderer put in shadow where nothing but
// the surface's own local wrinkles is in the way?
//
// For every pixel whose shading normal faces the light (n . l > 0.3) the
// render (CPU reference, one directional light, no ambient, pure diffuse, so
// a shadowed pixel is black) is compared with an independent shadow test
// against a much finer tessellation of the same surface, which ignores
// occluders nearer than 2 % of the object's size (the wrinkles of the coarse
// tessellation and the gap between the two tessellations):
//  - blotch: rendered in shadow, no occluder beyond 2 %;
//  - real shadow kept: of the pixels with an occluder beyond 2 %, the share
//    rendered in shadow.
// The figures of every model and light are printed; the test fails past the
// thresholds below.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cpu_ref/cpu_backend.h"
#include "reference_occlusion.h"
#include "scene/scene_builder.h"
#include "tessellate/surface_pipeline.h"
#include "test_support.h"

namespace smoothrt {
namespace {

// ---------------------------------------------------------------------------
// THRESHOLDS: the targets. Hanika's lift alone measured up to 1.4 %
// (the pyramid, light from the side); with the shadow-ray skip of
// scene_builder.cpp every model and light here measures 0.
constexpr double kMaxBlotchFraction = 0.0005;
constexpr double kMinRealShadowsKept = 0.90;
// ---------------------------------------------------------------------------

constexpr std::uint32_t kWidth = 160, kHeight = 120;
constexpr std::uint32_t kRenderLevel = 8;      // the default
constexpr std::uint32_t kReferenceLevel = 32;  // the independent surface
constexpr double kNearFraction = 0.02;         // of the object's bounding-box diagonal
constexpr double kLitFacing = 0.3;

struct ShadowFigures {
  std::size_t lit_facing = 0, blotches = 0, real = 0, real_kept = 0;
};

struct Light {
  const char* name;
  glm::dvec3 travel;  // the way the light travels, in the camera's axes (right, up, forward)
};
// From in front (above the camera's left shoulder) and from the side (grazing
// the silhouette's right half).
constexpr Light kLights[] = {{"front", {0.35, -0.5, 1.0}}, {"side", {-1.0, -0.35, 0.25}}};

// The independent surface of one model, built once for both lights.
struct Reference {
  explicit Reference(const std::string& mesh_file)
      : mesh(build_surface_from_file(mesh_file, fine_options()).mesh), occlusion(mesh) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, glm::dvec3(p));
      hi = glm::max(hi, glm::dvec3(p));
    }
    near = kNearFraction * glm::length(hi - lo);
  }
  static SurfaceOptions fine_options() {
    SurfaceOptions fine;
    fine.level = kReferenceLevel;
    return fine;
  }
  TriMesh mesh;
  test::ReferenceOcclusion occlusion;
  double near = 0.0;
};

// The render's base scene: one white diffuse material, no ambient, no bounce.
SceneDesc shadow_scene(const std::string& mesh_file) {
  SceneDesc desc = default_scene_for_mesh(mesh_file);
  desc.image = {kWidth, kHeight, 1};
  desc.ambient = glm::vec3(0.0f);
  desc.max_bounces = 0;
  desc.materials[0].diffuse = glm::vec3(1.0f);
  desc.materials[0].specular = glm::vec3(0.0f);
  return desc;
}

// `camera`: the auto-framed camera of the scene without lights, which the
// light is placed against.
ShadowFigures measure(SceneDesc desc, const gpu::FrameParams& camera, const Light& light_dir,
                      const SceneOverrides& overrides, const Reference& reference) {
  const glm::dvec3 f(camera.cam_forward), r(camera.cam_right), u(camera.cam_up);
  const glm::dvec3 travel = glm::normalize(light_dir.travel.x * r + light_dir.travel.y * u +
                                           light_dir.travel.z * f);
  LightDesc light;
  light.type = LightDesc::Type::Directional;
  light.direction = glm::vec3(travel);
  desc.lights = {light};
  SceneStats stats;
  const PackedScene scene = build_scene(desc, overrides, stats);
  const TraceResult image = CpuBackend().trace(scene, {});
  const gpu::FrameParams& frame = scene.frame;

  const glm::dvec3 to_light = -travel, eye(frame.cam_eye);
  const double tan_half = frame.tan_half_vfov, aspect = frame.aspect;
  ShadowFigures out;
  for (std::uint32_t y = 0; y < kHeight; ++y)
    for (std::uint32_t x = 0; x < kWidth; ++x) {
      const gpu::PixelOut& p = image.pixels[std::size_t(y) * kWidth + x];
      if (p.primid == gpu::kNoPrim) continue;
      if (glm::dot(glm::dvec3(p.normal), to_light) <= kLitFacing) continue;
      const double a = (2.0 * (x + 0.5) / kWidth - 1.0) * tan_half * aspect;
      const double b = (1.0 - 2.0 * (y + 0.5) / kHeight) * tan_half;
      const glm::dvec3 dir = glm::normalize(f + a * r + b * u);
      const glm::dvec3 hit = eye + double(p.depth) * dir;
      const bool rendered_dark = p.color.x < 0.05f;
      const bool really_occluded = reference.occlusion.occluded(hit, to_light, reference.near);
      ++out.lit_facing;
      out.blotches += rendered_dark && !really_occluded;
      out.real += really_occluded;
      out.real_kept += rendered_dark && really_occluded;
    }
  return out;
}

// Measures, prints and checks every model under both lights at `level`.
void check_models(const std::vector<const char*>& models, std::uint32_t level) {
  std::printf("level %u\n%-26s %-6s %10s %9s %8s %10s\n", level, "model", "light", "lit-facing",
              "blotches", "blotch%", "real kept");
  SceneOverrides overrides;
  overrides.level = level;
  for (const char* model : models) {
    const std::string mesh_file = test::mesh_path(model);
    const Reference reference(mesh_file);
    const SceneDesc desc = shadow_scene(mesh_file);
    SceneStats stats;
    const gpu::FrameParams camera = build_scene(desc, overrides, stats).frame;
    for (const Light& light : kLights) {
      const ShadowFigures s = measure(desc, camera, light, overrides, reference);
      ASSERT_GT(s.lit_facing, 500u) << model << " " << light.name;
      const double blotch = double(s.blotches) / double(s.lit_facing);
      const double kept = s.real ? double(s.real_kept) / double(s.real) : 1.0;
      std::printf("%-26s %-6s %10zu %9zu %7.3f%% %4zu/%-4zu\n", model, light.name, s.lit_facing,
                  s.blotches, 100.0 * blotch, s.real_kept, s.real);
      EXPECT_LE(blotch, kMaxBlotchFraction) << model << ", light from the " << light.name;
      if (s.real >= 20) {
        EXPECT_GE(kept, kMinRealShadowsKept) << model << ", light from the " << light.name;
      }
    }
  }
}

TEST(SelfShadow, LitFacingPixelsAreShadowedOnlyByRealOccluders) {
  // The demo and hard-case bunnies, the mixed bunny and the closed OpenSubdiv shapes.
  check_models({"catmark_pawn_creased.obj", "bunny_1k_quad.obj", "bunny_hybrid.obj",
                "catmark_pawn.obj", "catmark_torus.obj", "catmark_cube.obj",
                "catmark_pyramid.obj", "catmark_smoothtris0.obj"},
               kRenderLevel);
}

// The wrinkles belong to the patch: a finer level halves the triangles but
// not the wrinkles. A skip sized by the triangle alone let the 1k-quad bunny's
// blotches back at level 16 (0.03 % front, 0.14 % side).
TEST(SelfShadow, AFinerTessellationKeepsTheBlotchesAway) {
  check_models({"bunny_1k_quad.obj", "catmark_pyramid.obj"}, 2 * kRenderLevel);
}

}  // namespace
}  // namespace smoothrt
