// Where the floor goes (issue 18 item 11): under every object by default,
// where `center` says, and a warning when a given size leaves objects off it.
#include <gtest/gtest.h>

#include <string>

#include "image/image_io.h"
#include "scene/floor_placement.h"
#include "scene/scene_builder.h"
#include "scene/scene_parser.h"
#include "test_support.h"

namespace smoothrt {
namespace {

// Two flat cubes at x = -40 and x = 460, z = 3 (catmark_cube.obj is turned
// 45 degrees about z: x and y in [-sqrt 2, sqrt 2], z in [-1, 1]).
SceneDesc two_far_cubes() {
  SceneDesc desc;
  desc.source = "two.json";
  for (float x : {-40.0f, 460.0f}) {
    ObjectDesc object;
    object.mesh_path = test::mesh_path("catmark_cube.obj");
    object.smoothing = SmoothingMode::Flat;
    object.transform = glm::mat4(1.0f);
    object.transform[3] = glm::vec4(x, 0.0f, 3.0f, 1.0f);
    desc.objects.push_back(object);
  }
  desc.floor = FloorDesc{};
  return desc;
}

struct BuiltFloor {
  Aabb bounds;  // of the floor's two triangles
  std::vector<std::string> warnings;
};

BuiltFloor build_floor(const SceneDesc& desc) {
  SceneStats stats;
  const PackedScene scene = build_scene(desc, {}, stats);
  BuiltFloor floor;
  for (const gpu::TriGeom& g : scene.tri_geom) {
    if (g.object != desc.objects.size()) continue;
    floor.bounds.grow(g.v0);
    floor.bounds.grow(g.v1);
    floor.bounds.grow(g.v2);
  }
  floor.warnings = stats.warnings;
  return floor;
}

// Whether a ray straight down from above the cube centred at (x, 0, 3) meets
// the floor's square.
bool floor_under(const Aabb& floor, float x) {
  return floor.lo.x <= x - 1.5f && x + 1.5f <= floor.hi.x && floor.lo.z <= 2.0f &&
         4.0f <= floor.hi.z;
}

TEST(FloorPlacement, DefaultFloorLiesUnderTwoFarApartObjects) {
  const BuiltFloor floor = build_floor(two_far_cubes());
  EXPECT_TRUE(floor_under(floor.bounds, -40.0f));
  EXPECT_TRUE(floor_under(floor.bounds, 460.0f));
  EXPECT_NEAR(floor.bounds.lo.y, -1.414214f, 1e-6f);  // at the lowest point of the objects
  EXPECT_EQ(floor.bounds.hi.y, floor.bounds.lo.y);
  EXPECT_TRUE(floor.warnings.empty());
}

TEST(FloorPlacement, CenterMovesAFloorOfAGivenSize) {
  SceneDesc desc = two_far_cubes();
  desc.floor->size = 10.0f;
  desc.floor->center = glm::vec2(460.0f, -7.0f);
  const BuiltFloor floor = build_floor(desc);
  EXPECT_FLOAT_EQ(floor.bounds.lo.x, 455.0f);
  EXPECT_FLOAT_EQ(floor.bounds.hi.x, 465.0f);
  EXPECT_FLOAT_EQ(floor.bounds.lo.z, -12.0f);
  EXPECT_FLOAT_EQ(floor.bounds.hi.z, -2.0f);
}

TEST(FloorPlacement, DefaultSizeAroundAGivenCenterStillReachesEveryObject) {
  SceneDesc desc = two_far_cubes();
  desc.floor->center = glm::vec2(2000.0f, 0.0f);
  const BuiltFloor floor = build_floor(desc);
  EXPECT_FLOAT_EQ(0.5f * (floor.bounds.lo.x + floor.bounds.hi.x), 2000.0f);
  EXPECT_TRUE(floor_under(floor.bounds, -40.0f));
  EXPECT_TRUE(floor_under(floor.bounds, 460.0f));
  EXPECT_TRUE(floor.warnings.empty());
}

TEST(FloorPlacement, SizeTooSmallForTheObjectsIsWarnedAbout) {
  SceneDesc desc = two_far_cubes();
  desc.floor->size = 60.0f;  // centred between the cubes, under neither
  const BuiltFloor floor = build_floor(desc);
  EXPECT_FALSE(floor_under(floor.bounds, -40.0f));
  ASSERT_EQ(floor.warnings.size(), 1u);
  EXPECT_NE(floor.warnings[0].find("two.json: /floor: the floor (x 180 to 240"), std::string::npos)
      << floor.warnings[0];
  EXPECT_NE(floor.warnings[0].find("does not reach under every object (x -41.4142 to 461.414, z 2 to 4)"),
            std::string::npos)
      << floor.warnings[0];
}

// A hit's distance on a triangle 1e7 times the objects' size is off by a
// tenth of it near the camera: the floor speckled and lost its shadows. So a
// floor reaching more than 1e5 times their size (which looks unbounded
// already) is refused, with the key and line to change.
TEST(FloorPlacement, AFloorTooLargeToTraceIsRefusedNamingTheKey) {
  test::TempDir dir("floor_reach");
  const std::string cube = test::mesh_path("catmark_cube.obj");
  auto scene = [&](const std::string& floor) {
    return parse_scene("{\"objects\": [{\"mesh\": \"" + cube + "\", \"smoothing\": \"flat\"}],\n" +
                           "\"floor\": " + floor + "}",
                       dir.file("s.json"));
  };
  // catmark_cube.obj is 2 sqrt 2 across, so 1e5 E is about 2.8e5.
  EXPECT_NO_THROW(build_floor(scene(R"({"size": 5e5})")));
  for (const auto& [floor, pointer] :
       {std::pair{R"({"size": 1e9})", "/floor/size"}, std::pair{R"({"size": 6e5})", "/floor/size"},
        std::pair{R"({"center": [1e6, 0]})", "/floor/center"}}) {
    try {
      (void)build_floor(scene(floor));
      ADD_FAILURE() << floor << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(dir.file("s.json") + ":2: " + pointer + ": the floor reaches"),
                std::string::npos)
          << what;
      EXPECT_NE(what.find("at most 100000 times"), std::string::npos) << what;
    }
  }
}

TEST(FloorPlacement, WithoutObjectsTheFloorIsTenUnitsAtTheOrigin) {
  const FloorSquare square = place_floor(FloorDesc{}, Aabb());
  EXPECT_EQ(square.center, glm::vec2(0.0f));
  EXPECT_FLOAT_EQ(square.half_size, 5.0f);
  EXPECT_FLOAT_EQ(square.y, 0.0f);
}

// With nothing but the floor, the auto camera frames the floor: the default
// camera at (0, 0, 5) looked along the plane y = 0, edge on, and every
// pixel was background.
TEST(FloorPlacement, AFloorAloneIsFramedAndSeen) {
  test::TempDir dir("floor_alone");
  const std::string scene = dir.write("s.json", R"({"objects": [], "floor": {}})");
  auto r = test::run_smoothrt("render " + scene + " --backend cpu --quiet --width 64 --height 48 "
                              "--aov objid -o " + dir.file("o.pfm"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const PfmImage ids = decode_pfm(test::read_file(dir.file("o.pfm")));
  std::size_t floor = 0;
  for (float id : ids.values) floor += id == 0.0f;  // the floor's objid: the object count
  EXPECT_GT(floor, ids.values.size() / 20) << floor << " of " << ids.values.size();  // none before
}

TEST(FloorPlacement, SceneFileCenterIsTwoNumbers) {
  const SceneDesc scene =
      parse_scene(R"({"objects": [], "floor": {"center": [1.5, -2]}})", "s.json");
  ASSERT_TRUE(scene.floor && scene.floor->center);
  EXPECT_EQ(*scene.floor->center, glm::vec2(1.5f, -2.0f));
  try {
    (void)parse_scene(R"({"objects": [], "floor": {"center": [1, 2, 3]}})", "s.json");
    ADD_FAILURE() << "a 3-number center was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.json:1: /floor/center: expected 2 numbers, got 3");
  }
}

}  // namespace
}  // namespace smoothrt
