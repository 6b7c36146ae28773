// `render --overlay`: segments land on the pixels the SPEC camera puts them
// on, hidden lines stay hidden, the lines come out of the scene builder in
// world space, and the pass gives the same image for either backend's trace.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "cpu_ref/cpu_backend.h"
#include "render/overlay.h"
#include "scene/camera_setup.h"
#include "scene/scene_builder.h"
#include "test_support.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt {
namespace {

using glm::vec3;
using Pixel = std::pair<std::uint32_t, std::uint32_t>;  // (x, y)

// Eye at the origin looking down -z, tan(vfov/2) = 1: the point (x, y, -z)
// lands on continuous pixel ((x/z + 1) W/2, (1 - y/z) H/2).
gpu::FrameParams looking_down_minus_z(std::uint32_t w, std::uint32_t h) {
  gpu::FrameParams frame{};
  frame.width = w;
  frame.height = h;
  CameraDesc camera;
  camera.eye = vec3(0.0f);
  camera.target = vec3(0.0f, 0.0f, -1.0f);
  camera.vfov_degrees = 90.0f;
  set_camera(frame, camera);
  return frame;
}

// An image of misses, or of hits at one depth everywhere.
TraceResult flat_image(std::uint32_t w, std::uint32_t h, float depth) {
  TraceResult image;
  image.width = w;
  image.height = h;
  gpu::PixelOut pixel{};
  pixel.color = vec3(0.25f);
  pixel.primid = std::isinf(depth) ? gpu::kNoPrim : 0u;
  pixel.depth = depth;
  image.pixels.assign(std::size_t(w) * h, pixel);
  return image;
}

// The pixels whose colour the overlay changed.
std::set<Pixel> drawn(const std::vector<vec3>& colors, const TraceResult& before,
                      std::uint32_t w) {
  std::set<Pixel> out;
  for (std::size_t i = 0; i < colors.size(); ++i)
    if (colors[i] != before.pixels[i].color)
      out.insert({std::uint32_t(i % w), std::uint32_t(i / w)});
  return out;
}

TEST(Overlay, AHorizontalSegmentCoversThePixelCentresItCrosses) {
  const gpu::FrameParams frame = looking_down_minus_z(10, 10);
  const TraceResult image = flat_image(10, 10, std::numeric_limits<float>::infinity());
  // x from -0.45 to 0.45 at z = 1: columns 2.75 .. 7.25, so centres 3.5 .. 6.5;
  // y = 0.1: row 4.5, pixel row 4.
  const std::vector<Segment> lines = {{vec3(-0.45f, 0.1f, -1.0f), vec3(0.45f, 0.1f, -1.0f)}};
  const OverlayStyle style = default_overlay_style(OverlayKind::Control);
  const auto colors = draw_overlay(image, frame, lines, style);
  EXPECT_EQ(drawn(colors, image, 10), (std::set<Pixel>{{3, 4}, {4, 4}, {5, 4}, {6, 4}}));
  EXPECT_EQ(colors[4 * 10 + 3], style.color);
}

TEST(Overlay, ASegmentGoingAwayProjectsWithPerspective) {
  const gpu::FrameParams frame = looking_down_minus_z(10, 10);
  const TraceResult image = flat_image(10, 10, std::numeric_limits<float>::infinity());
  // (-0.45, 0.1, -1) and (0.9, 0.2, -2) both sit on row 4.5: the same pixels.
  const std::vector<Segment> lines = {{vec3(-0.45f, 0.1f, -1.0f), vec3(0.9f, 0.2f, -2.0f)}};
  const auto colors = draw_overlay(image, frame, lines, OverlayStyle{});
  EXPECT_EQ(drawn(colors, image, 10), (std::set<Pixel>{{3, 4}, {4, 4}, {5, 4}, {6, 4}}));
}

TEST(Overlay, AVerticalSegmentStepsAlongRows) {
  const gpu::FrameParams frame = looking_down_minus_z(8, 12);  // aspect 2/3
  const TraceResult image = flat_image(8, 12, std::numeric_limits<float>::infinity());
  // x / z = 0.05 * aspect: column (0.05 + 1) * 4 = 4.2; y from 0.5 to -0.5:
  // rows 3 .. 9, so centres 3.5 .. 8.5.
  const float x = 0.05f * (8.0f / 12.0f);
  const std::vector<Segment> lines = {{vec3(x, 0.5f, -1.0f), vec3(x, -0.5f, -1.0f)}};
  const auto colors = draw_overlay(image, frame, lines, OverlayStyle{});
  std::set<Pixel> expected;
  for (std::uint32_t y = 3; y <= 8; ++y) expected.insert({4, y});
  EXPECT_EQ(drawn(colors, image, 8), expected);
}

// A tight depth tolerance: the default one grows with the pixel footprint,
// which a 10-pixel, 90-degree image makes huge.
OverlayStyle tight() {
  OverlayStyle style;
  style.depth_tolerance = 1e-3f;
  return style;
}

TEST(Overlay, ASegmentBehindTheSurfaceIsHiddenAndOneInFrontShows) {
  const gpu::FrameParams frame = looking_down_minus_z(10, 10);
  const TraceResult image = flat_image(10, 10, 1.5f);  // every pixel a hit at distance 1.5
  const Segment behind = {vec3(-0.9f, 0.1f, -2.0f), vec3(0.9f, 0.1f, -2.0f)};
  const Segment in_front = {vec3(-0.45f, 0.1f, -1.0f), vec3(0.45f, 0.1f, -1.0f)};
  EXPECT_TRUE(drawn(draw_overlay(image, frame, std::vector{behind}, tight()), image, 10)
                  .empty());
  EXPECT_EQ(drawn(draw_overlay(image, frame, std::vector{in_front}, tight()), image, 10)
                .size(),
            4u);
  // A segment crossing the wall shows only in front of it: from z = 1 (x = -0.45,
  // column 2.75) to z = 3 (x = 1.35, column 7.25), the distance passes 1.5
  // about a third of the way along the screen.
  const Segment crossing = {vec3(-0.45f, 0.1f, -1.0f), vec3(1.35f, 0.3f, -3.0f)};
  const auto shown = drawn(draw_overlay(image, frame, std::vector{crossing}, tight()),
                           image, 10);
  EXPECT_EQ(shown, (std::set<Pixel>{{3, 4}, {4, 4}}));
}

TEST(Overlay, SegmentsBehindTheEyeOrOffScreenDrawNothing) {
  const gpu::FrameParams frame = looking_down_minus_z(10, 10);
  const TraceResult image = flat_image(10, 10, std::numeric_limits<float>::infinity());
  const std::vector<Segment> lines = {{vec3(-1.0f, 0.1f, 1.0f), vec3(1.0f, 0.1f, 2.0f)},
                                      {vec3(5.0f, 0.1f, -1.0f), vec3(9.0f, 0.1f, -1.0f)}};
  EXPECT_TRUE(drawn(draw_overlay(image, frame, lines, OverlayStyle{}), image, 10).empty());
  // One that starts behind the eye is clipped, not mirrored: in front, it
  // runs from row 4.8 up and out of the image; behind, it would come back in
  // from below.
  const std::vector<Segment> through = {{vec3(0.0f, 0.04f, 1.0f), vec3(0.0f, 0.04f, -1.0f)}};
  const auto shown = drawn(draw_overlay(image, frame, through, OverlayStyle{}), image, 10);
  std::set<Pixel> expected;
  for (std::uint32_t y = 0; y <= 4; ++y) expected.insert({5, y});
  EXPECT_EQ(shown, expected);
}

TEST(Overlay, ControlNetsHaveTheirLatticeLines) {
  ControlNets nets;
  nets.quads.resize(2);
  nets.triangles.resize(3);
  EXPECT_EQ(control_net_lines(nets).size(), 2u * 24 + 3u * 18);
}

SceneDesc cube_scene(SmoothingMode mode) {
  SceneDesc desc = default_scene_for_mesh(test::mesh_path("catmark_cube.obj"));
  desc.image = {48, 36, 1};
  desc.objects[0].smoothing = mode;
  desc.objects[0].level = 4;
  desc.objects[0].transform = glm::mat4(1.0f);
  desc.objects[0].transform[3] = glm::vec4(10.0f, 0.0f, 0.0f, 1.0f);  // translate x by 10
  return desc;
}

TEST(Overlay, TheSceneBuilderReturnsWorldSpaceLinesOnlyWhenAsked) {
  SceneStats plain;
  build_scene(cube_scene(SmoothingMode::Flat), {}, plain);
  EXPECT_TRUE(plain.overlay_lines.empty());

  SceneOverrides edges;
  edges.overlay = OverlayKind::Edges;
  SceneStats flat;
  build_scene(cube_scene(SmoothingMode::Flat), edges, flat);
  ASSERT_EQ(flat.overlay_lines.size(), 12u);  // the cube's 12 edges, straight
  float lo = 1e9f, hi = -1e9f;  // the cube's x spans +-1.414214 before the move
  for (const Segment& s : flat.overlay_lines)
    for (const vec3& p : s) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  EXPECT_NEAR(lo, 10.0f - 1.414214f, 1e-5f);
  EXPECT_NEAR(hi, 10.0f + 1.414214f, 1e-5f);

  SceneStats curved;
  build_scene(cube_scene(SmoothingMode::Bezier), edges, curved);
  EXPECT_EQ(curved.overlay_lines.size(), 12u * 4);  // each edge curve at level 4

  SceneOverrides control;
  control.overlay = OverlayKind::Control;
  SceneStats nets;
  build_scene(cube_scene(SmoothingMode::Bezier), control, nets);
  EXPECT_EQ(nets.overlay_lines.size(), 6u * 24);
  SceneStats pn;
  build_scene(cube_scene(SmoothingMode::Pn), control, pn);
  EXPECT_EQ(pn.overlay_lines.size(), 12u * 18);
  SceneStats pn_edges;  // the split diagonals are not input edges
  build_scene(cube_scene(SmoothingMode::Pn), edges, pn_edges);
  EXPECT_EQ(pn_edges.overlay_lines.size(), 12u * 4);
}

TEST(Overlay, EdgeCurvesFacingTheCameraShowAndThoseBehindAreHidden) {
  // Every edge sample is a vertex of the tessellation, so the curves of the
  // smoothed cube's front face (z = +1) pass the depth test everywhere, and
  // those of its back face (z = -1) are hidden behind the surface.
  SceneDesc desc = cube_scene(SmoothingMode::Bezier);
  desc.image = {96, 72, 1};
  desc.objects[0].transform = glm::mat4(1.0f);
  CameraDesc camera;
  camera.eye = {0.0f, 0.0f, 6.0f};
  desc.camera = camera;
  SceneOverrides edges;
  edges.overlay = OverlayKind::Edges;
  SceneStats stats;
  const PackedScene scene = build_scene(desc, edges, stats);
  std::vector<Segment> front, back;
  for (const Segment& s : stats.overlay_lines) {
    if (s[0].z > 0.99f && s[1].z > 0.99f) front.push_back(s);
    if (s[0].z < -0.99f && s[1].z < -0.99f) back.push_back(s);
  }
  ASSERT_EQ(front.size(), 4u * 4);
  ASSERT_EQ(back.size(), 4u * 4);
  const TraceResult image = CpuBackend().trace(scene, {});
  const OverlayStyle style = default_overlay_style(OverlayKind::Edges);
  OverlayStyle xray = style;
  xray.depth_tolerance = std::numeric_limits<float>::infinity();
  const auto front_shown = drawn(draw_overlay(image, scene.frame, front, style), image, 96);
  EXPECT_GT(front_shown.size(), 100u);
  EXPECT_EQ(front_shown, drawn(draw_overlay(image, scene.frame, front, xray), image, 96));
  EXPECT_FALSE(drawn(draw_overlay(image, scene.frame, back, xray), image, 96).empty());
  EXPECT_TRUE(drawn(draw_overlay(image, scene.frame, back, style), image, 96).empty());
}

TEST(Overlay, TheSameTraceGivesTheSameOverlayWhicheverBackendMadeIt) {
  SceneDesc desc = cube_scene(SmoothingMode::Bezier);
  SceneOverrides control;
  control.overlay = OverlayKind::Control;
  SceneStats stats;
  const PackedScene scene = build_scene(desc, control, stats);
  const OverlayStyle style = default_overlay_style(OverlayKind::Control);
  const TraceResult cpu = CpuBackend().trace(scene, {});
  // What differs between backends besides the pixels: timings.
  TraceResult as_if_vulkan = cpu;
  as_if_vulkan.upload_ms = 3.0;
  as_if_vulkan.trace_ms = cpu.trace_ms + 7.0;
  const auto a = draw_overlay(cpu, scene.frame, stats.overlay_lines, style);
  const auto b = draw_overlay(as_if_vulkan, scene.frame, stats.overlay_lines, style);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(drawn(a, cpu, cpu.width).empty());
#ifdef SMOOTHRT_HAVE_VULKAN
  std::unique_ptr<TraceBackend> vulkan;
  try {
    vulkan = create_vulkan_backend(std::nullopt);
  } catch (const VulkanUnavailable& e) {
    GTEST_SKIP() << "no Vulkan device: " << e.what();
  }
  const TraceResult gpu_trace = vulkan->trace(scene, {});
  EXPECT_EQ(draw_overlay(gpu_trace, scene.frame, stats.overlay_lines, style), a);
#endif
}

}  // namespace
}  // namespace smoothrt
