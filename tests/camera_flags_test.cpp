// Camera flags for bare meshes (issue 15, SPEC section 8): --up, --view,
// --vfov and --frames turntables with %d frame names.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "scene/camera_setup.h"
#include "test_support.h"
#include "util/frame_pattern.h"

namespace smoothrt {
namespace {

namespace fs = std::filesystem;

constexpr UpAxis kAxes[] = {UpAxis::PosX, UpAxis::NegX, UpAxis::PosY,
                            UpAxis::NegY, UpAxis::PosZ, UpAxis::NegZ};

using test::contains;

Aabb box(glm::vec3 lo, glm::vec3 hi) {
  Aabb b;
  b.grow(lo);
  b.grow(hi);
  return b;
}

TEST(CameraFlags, EveryUpAxisHasARightHandedBasisWithUpAlongIt) {
  const char* names[] = {"x", "-x", "y", "-y", "z", "-z"};
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(parse_up_axis(names[i]), kAxes[i]) << names[i];
    const ViewBasis b = view_basis(kAxes[i]);
    glm::dvec3 axis(0.0);
    axis[i / 2] = i % 2 ? -1.0 : 1.0;
    EXPECT_EQ(b.up, axis) << names[i];
    EXPECT_EQ(glm::dot(b.right, b.up), 0.0) << names[i];
    EXPECT_EQ(b.front, glm::cross(b.right, b.up)) << names[i];
  }
  EXPECT_FALSE(parse_up_axis("w"));
  // Z-up is seen as Blender's front view: from -y, x to the right.
  EXPECT_EQ(view_basis(UpAxis::PosZ).front, glm::dvec3(0, -1, 0));
}

TEST(CameraFlags, TheDefaultOrbitIsExactlyTheFramingSmoothrtAlwaysHad) {
  const Aabb b = box({-1.0f, 0.5f, -3.0f}, {2.0f, 4.0f, 1.0f});
  const float aspect = 4.0f / 3.0f;
  // The formula of camera_setup.cpp before the flags.
  const glm::dvec3 center(b.centroid());
  const double radius = 0.5 * glm::length(glm::dvec3(b.extent()));
  const double half_v = glm::radians(40.0) / 2.0;
  const double half_h = std::atan(std::tan(half_v) * double(aspect));
  const double distance = radius / std::sin(std::min(half_v, half_h)) * 1.02;
  const glm::vec3 eye(center + glm::normalize(glm::dvec3(0.25, 0.3, 1.0)) * distance);
  const CameraDesc camera = auto_frame_camera(b, aspect);
  EXPECT_EQ(camera.eye, eye);
  EXPECT_EQ(camera.target, glm::vec3(center));
  EXPECT_EQ(camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_NEAR(default_azimuth_degrees(), 14.036, 1e-3);
  EXPECT_NEAR(default_elevation_degrees(), 16.228, 1e-3);
  // The same direction given as --view angles.
  OrbitView view;
  view.azimuth_degrees = default_azimuth_degrees();
  view.elevation_degrees = default_elevation_degrees();
  const CameraDesc same = orbit_camera(b, aspect, view);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(same.eye[k], eye[k], 1e-5f * float(distance));
}

// Where a world point lands in the image, by SPEC section 4 run backwards:
// false when it is behind the camera.
bool project(const gpu::FrameParams& f, const glm::dvec3& p, double& px, double& py) {
  const glm::dvec3 d = p - glm::dvec3(f.cam_eye);
  const double z = glm::dot(d, glm::dvec3(f.cam_forward));
  if (z <= 0.0) return false;
  const double a = glm::dot(d, glm::dvec3(f.cam_right)) / z;
  const double b = glm::dot(d, glm::dvec3(f.cam_up)) / z;
  const double t = double(f.tan_half_vfov);
  px = (a / (t * double(f.aspect)) + 1.0) / 2.0 * f.width;
  py = (1.0 - b / t) / 2.0 * f.height;
  return true;
}

TEST(CameraFlags, AtEveryTurntableAngleTheBoundingSphereStaysInTheImage) {
  const Aabb b = box({-3.0f, -0.5f, 10.0f}, {1.0f, 0.5f, 12.0f});  // flat and off-centre
  const glm::dvec3 center(b.centroid());
  const double radius = 0.5 * glm::length(glm::dvec3(b.extent()));
  const std::pair<std::uint32_t, std::uint32_t> sizes[] = {{640, 480}, {300, 600}, {256, 256}};
  const std::optional<glm::dvec2> views[] = {std::nullopt, glm::dvec2(30, 20), glm::dvec2(0, 90),
                                             glm::dvec2(-45, -60)};
  constexpr std::uint32_t kFrames = 12;
  for (UpAxis up : kAxes)
    for (const auto& [w, h] : sizes)
      for (const auto& v : views)
        for (float vfov : {40.0f, 15.0f, 100.0f}) {
          OrbitView view;
          view.up = up;
          view.vfov_degrees = vfov;
          if (v) view.azimuth_degrees = v->x, view.elevation_degrees = v->y;
          glm::dvec3 first_eye(0.0);
          for (std::uint32_t k = 0; k < kFrames; ++k) {
            view.turn_degrees = turntable_degrees(k, kFrames);
            gpu::FrameParams frame{};
            frame.width = w;
            frame.height = h;
            set_camera(frame, orbit_camera(b, float(w) / float(h), view));
            const std::string where = "up " + std::to_string(int(up)) + ", " + std::to_string(w) +
                                      "x" + std::to_string(h) + ", vfov " + std::to_string(vfov) +
                                      ", frame " + std::to_string(k);
            ASSERT_TRUE(std::isfinite(frame.cam_right.x) && std::isfinite(frame.cam_up.x)) << where;
            // Points all over the sphere (a Fibonacci spiral).
            for (int i = 0; i < 400; ++i) {
              const double zz = 1.0 - (i + 0.5) / 200.0, r = std::sqrt(1.0 - zz * zz);
              const double phi = i * 2.39996322972865332;
              const glm::dvec3 p =
                  center + radius * glm::dvec3(r * std::cos(phi), r * std::sin(phi), zz);
              double px = 0.0, py = 0.0;
              ASSERT_TRUE(project(frame, p, px, py)) << where;
              ASSERT_TRUE(px >= 0.0 && px <= w && py >= 0.0 && py <= h)
                  << where << ": a point of the sphere lands at " << px << ", " << py;
            }
            if (k == 0) first_eye = glm::dvec3(frame.cam_eye);
            if (k > 0 && (!v || std::abs(v->y) < 90.0)) {  // at the pole the eye stays put
              EXPECT_GT(glm::length(glm::dvec3(frame.cam_eye) - first_eye), 1e-3 * radius) << where;
            }
          }
        }
}

TEST(CameraFlags, TurnsGoAboutTheUpAxisAndKeepTheDistance) {
  const Aabb b = box({-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f});
  for (UpAxis up : kAxes) {
    OrbitView view;
    view.up = up;
    const glm::dvec3 axis = view_basis(up).up;
    const CameraDesc c0 = orbit_camera(b, 1.0f, view);
    view.turn_degrees = 90.0;
    const CameraDesc c1 = orbit_camera(b, 1.0f, view);
    const glm::dvec3 e0(c0.eye), e1(c1.eye);
    EXPECT_NEAR(glm::dot(e0, axis), glm::dot(e1, axis), 1e-5);  // same height
    EXPECT_NEAR(glm::length(e0), glm::length(e1), 1e-5);
    const glm::dvec3 h0 = e0 - axis * glm::dot(e0, axis), h1 = e1 - axis * glm::dot(e1, axis);
    EXPECT_NEAR(glm::dot(h0, h1), 0.0, 1e-5);  // a quarter turn
    // Counter-clockwise seen from above: from front toward right.
    EXPECT_GT(glm::dot(glm::cross(h0, h1), axis), 0.0);
  }
  CameraDesc scene;
  scene.eye = {0.0f, 2.0f, 5.0f};
  EXPECT_EQ(turn_camera(scene, 0.0).eye, scene.eye);
  const CameraDesc half = turn_camera(scene, 180.0);
  EXPECT_NEAR(half.eye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(half.eye.y, 2.0f, 1e-5f);
  EXPECT_NEAR(half.eye.z, -5.0f, 1e-5f);
}

TEST(CameraFlags, TheDefaultKeyLightTurnsWithTheView) {
  LightDesc key;
  key.direction = glm::normalize(glm::vec3(0.5f, -1.0f, -0.7f));
  OrbitView view;
  EXPECT_EQ(orbit_light(key, view).direction, key.direction);  // unchanged by default
  view.up = UpAxis::PosZ;
  const glm::vec3 d = key.direction, z = orbit_light(key, view).direction;
  EXPECT_EQ(z, glm::vec3(d.x, -d.z, d.y));  // the same light, for a Z-up mesh
  view.up = UpAxis::PosY;
  view.turn_degrees = 180.0;
  const glm::vec3 back = orbit_light(key, view).direction;
  EXPECT_NEAR(back.x, -d.x, 1e-6f);
  EXPECT_NEAR(back.z, -d.z, 1e-6f);
}

TEST(CameraFlags, FramePatternsTakeOnePrintfInteger) {
  EXPECT_EQ(FramePattern("frame%04d.png").name(7), "frame0007.png");
  EXPECT_EQ(FramePattern("f%d.exr").name(123), "f123.exr");
  EXPECT_EQ(FramePattern("100%%_%3d.png").name(5), "100%_  5.png");
  EXPECT_EQ(FramePattern("%-3d|.png").name(5), "5  |.png");
  EXPECT_EQ(FramePattern("%02d.png").name(123), "123.png");
  for (const char* bad : {"frame.png", "%d%d.png", "%s.png", "f%.png", "%5x.png", "%099d.png"})
    EXPECT_THROW(FramePattern{bad}, InputError) << bad;
}

constexpr const char* kSmall = " --backend cpu --width 48 --height 36 --level 2";

TEST(CameraFlags, ATurntableWritesEveryFrameUnderItsNumberAndTheFramesDiffer) {
  test::TempDir dir("turntable");
  const std::string mesh = test::mesh_path("bunny_1k_quad.obj");
  auto r = test::run_smoothrt("render " + mesh + " --frames 3 -o " + dir.file("frame%02d.png") +
                              kSmall + " --stats " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "3 frames of 48x36")) << r.output;
  std::string frames[3];
  for (int k = 0; k < 3; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame%02d.png", k);
    ASSERT_TRUE(fs::exists(dir.file(name))) << name;
    frames[k] = test::read_file(dir.file(name));
  }
  EXPECT_FALSE(fs::exists(dir.file("frame03.png")));
  EXPECT_NE(frames[0], frames[1]);
  EXPECT_NE(frames[1], frames[2]);
  EXPECT_NE(frames[0], frames[2]);
  const auto stats = nlohmann::json::parse(test::read_file(dir.file("s.json")));
  EXPECT_EQ(stats["frames"].get<int>(), 3);
  EXPECT_EQ(stats["primary_rays"].get<int>(), 3 * 48 * 36);
  // Frame 0 is the still render, byte for byte.
  auto still = test::run_smoothrt("render " + mesh + " -o " + dir.file("still.png") + kSmall);
  ASSERT_EQ(still.exit_code, 0) << still.output;
  EXPECT_EQ(test::read_file(dir.file("still.png")), frames[0]);
}

TEST(CameraFlags, ASceneCameraTurnsAboutItsTargetForFrames) {
  test::TempDir dir("turntable_scene");
  const std::string scene = dir.write(
      "s.json", R"({"camera": {"eye": [0, 2, 6], "target": [0, 0, 0], "up": [0, 1, 0], "vfov": 35},
                    "objects": [{"mesh": ")" +
                    test::mesh_path("catmark_pyramid.obj") + R"("}]})");
  auto r = test::run_smoothrt("render " + scene + " --frames 2 --vfov 50 -o " +
                              dir.file("f%d.png") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(test::read_file(dir.file("f0.png")), test::read_file(dir.file("f1.png")));
  for (const char* flag : {"--up z", "--view 10,10"}) {
    auto bad =
        test::run_smoothrt("render " + scene + " " + flag + " -o " + dir.file("x.png") + kSmall);
    EXPECT_EQ(bad.exit_code, 2) << flag << ": " << bad.output;
    EXPECT_TRUE(contains(bad.output, scene)) << bad.output;
    EXPECT_TRUE(contains(bad.output, "its own camera")) << bad.output;
    EXPECT_FALSE(fs::exists(dir.file("x.png")));
  }
}

// A Z-up copy of the bunny rendered with --up z is the Y-up bunny's picture:
// the same view, the same light, up to float rounding along edges.
TEST(CameraFlags, UpZShowsAZUpMeshAsTheYUpOneIsShown) {
  test::TempDir dir("up_z");
  const std::string mesh = test::mesh_path("bunny_1k_quad.obj");
  const PolyMesh m = parse_obj(test::read_file(mesh), mesh, ObjLoadOptions{false, true}).mesh;
  std::string obj;
  char line[128];
  for (const glm::vec3& p : m.positions) {  // (x, y, z) -> (x, -z, y): y up becomes z up
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(p.x), double(-p.z), double(p.y));
    obj += line;
  }
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    obj += "f";
    for (std::uint32_t v : m.face(f)) obj += " " + std::to_string(v + 1);
    obj += "\n";
  }
  const std::string z_up = dir.write("bunny_z.obj", obj);
  const std::string args = " --backend cpu --width 64 --height 48 --level 3";
  ASSERT_EQ(test::run_smoothrt("render " + mesh + " -o " + dir.file("y.pfm") + args).exit_code, 0);
  auto r = test::run_smoothrt("render " + z_up + " --up z -o " + dir.file("z.pfm") + args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto seen_from_above = test::run_smoothrt("render " + z_up + " -o " + dir.file("top.pfm") + args);
  ASSERT_EQ(seen_from_above.exit_code, 0);
  const PfmImage y = decode_pfm(test::read_file(dir.file("y.pfm")));
  const PfmImage z = decode_pfm(test::read_file(dir.file("z.pfm")));
  const PfmImage top = decode_pfm(test::read_file(dir.file("top.pfm")));
  auto differing = [&](const PfmImage& a) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < y.values.size(); i += 3)
      n += std::abs(a.values[i] - y.values[i]) + std::abs(a.values[i + 1] - y.values[i + 1]) +
               std::abs(a.values[i + 2] - y.values[i + 2]) >
           0.03f;
    return n;
  };
  const std::size_t pixels = y.values.size() / 3;
  EXPECT_LT(differing(z), pixels / 100) << "--up z differs from the Y-up render";
  EXPECT_GT(differing(top), pixels / 10) << "without --up z the view should differ";
}

TEST(CameraFlags, BadCameraFlagsAreRefusedBeforeAnyWork) {
  test::TempDir dir("camera_bad");
  const std::string mesh = test::mesh_path("catmark_cube.obj"), out = dir.file("o.png");
  const std::pair<const char*, const char*> cases[] = {
      {"--frames 2 -o OUT", "no %d"},
      {"--frames 2 -o DIR/f%d%d.png", "more than one %d"},
      {"--frames 0 -o DIR/f%d.png", "--frames"},
      {"--view 10 -o OUT", "AZIMUTH,ELEVATION"},
      {"--view 10,91 -o OUT", "between -90 and 90"},
      {"--view a,b -o OUT", "AZIMUTH,ELEVATION"},
      {"--vfov 0 -o OUT", "between 0 and 180"},
      {"--vfov 180 -o OUT", "between 0 and 180"},
      {"--up w -o OUT", "--up"},
  };
  for (const auto& [flags, says] : cases) {
    std::string f = flags;
    if (auto at = f.find("OUT"); at != std::string::npos) f.replace(at, 3, out);
    if (auto at = f.find("DIR"); at != std::string::npos) f.replace(at, 3, dir.file(""));
    auto r = test::run_smoothrt("render " + mesh + " " + f + kSmall);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.output;
    EXPECT_TRUE(contains(r.output, says)) << flags << ": " << r.output;
    EXPECT_TRUE(dir.empty()) << flags;
  }
}

// The fraction of a primid image's pixels that hit something.
double hit_fraction(const std::string& pfm) {
  const PfmImage p = decode_pfm(test::read_file(pfm));
  std::size_t hits = 0;
  for (float v : p.values) hits += v >= 0.0f;
  return double(hits) / double(std::max<std::size_t>(p.values.size(), 1));
}

// A field of view so narrow that a pixel is a few float steps of the
// distance: the auto-framed eye went 1e7 units off, the cube broke into
// blocks at 1e-5 degrees and vanished at 1e-6, all with exit 0.
TEST(CameraFlags, AFieldOfViewTooNarrowForFloatIsRefusedWithTheLeastThatWorks) {
  test::TempDir dir("camera_narrow");
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  const std::string size = " --backend cpu --quiet --level 1 --width 64 --height 64";
  for (const char* vfov : {"1e-3", "1e-5", "1e-7"}) {
    auto r = test::run_smoothrt("render " + mesh + " --vfov " + vfov + " -o " + dir.file("n.png") + size);
    EXPECT_EQ(r.exit_code, 2) << vfov << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "at 64 rows")) << r.output;
    EXPECT_TRUE(contains(r.output, "use a vfov of at least 0.0018 degrees")) << r.output;
  }
  const std::string scene = dir.write(
      "s.json", "{\"camera\": {\"eye\": [0, 0, 1e8], \"target\": [0, 0, 0], \"vfov\": 1e-6},"
                " \"objects\": [{\"mesh\": \"" + mesh + "\"}]}");
  auto from_scene = test::run_smoothrt("render " + scene + " -o " + dir.file("s.png") + size);
  EXPECT_EQ(from_scene.exit_code, 2) << from_scene.output;
  EXPECT_TRUE(contains(from_scene.output, scene + ":1: /camera/vfov: vfov 1e-06 degrees"))
      << from_scene.output;
  EXPECT_TRUE(dir.count() == 1u);  // the scene file only
  // --vfov replaces the scene's own, so the scene's is not the one judged.
  EXPECT_EQ(test::run_smoothrt("render " + scene + " --vfov 40 -o " + dir.file("s.png") + size)
                .exit_code,
            0);
  // The least that works, as the message gives it, works.
  EXPECT_EQ(test::run_smoothrt("render " + mesh + " --vfov 0.0018 -o " + dir.file("l.png") + size)
                .exit_code,
            0);
  // The least that works is a picture: the cube, as at a usual field of view.
  auto r = test::run_smoothrt("render " + mesh + " --vfov 2e-3 --aov primid -o " +
                              dir.file("p.pfm") + size);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(hit_fraction(dir.file("p.pfm")), 0.1);
}

TEST(CameraFlags, LookingStraightDownIsAPictureNotNaN) {
  test::TempDir dir("camera_pole");
  const std::string mesh = test::mesh_path("catmark_cube.obj");
  auto r = test::run_smoothrt("render " + mesh + " --view 0,90 --aov primid -o " +
                              dir.file("p.pfm") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(hit_fraction(dir.file("p.pfm")), 0.1);
}

}  // namespace
}  // namespace smoothrt
