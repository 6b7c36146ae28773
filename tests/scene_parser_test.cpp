#include "scene/scene_parser.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "util/errors.h"

namespace smoothrt {
namespace {

namespace fs = std::filesystem;

const char* const kScenePath = "scenes/demo/test_scene.json";

// The message of the InputError that parsing `text` throws, or "" (and a
// failure) if it throws none.
std::string error_of(const std::string& text, const std::string& path = kScenePath) {
  try {
    (void)parse_scene(text, path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

// A scene with one object whose members are `members`.
std::string one_object(const std::string& members) { return R"({"objects": [{)" + members + "}]}"; }

void expect_near(const glm::vec4& actual, const glm::vec4& expected) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

void expect_vec3(const glm::vec3& actual, const glm::vec3& expected) {
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(actual[i], expected[i]) << "component " << i;
}

// ---------------------------------------------------------------------------
// Valid scenes

TEST(SceneParser, FullSceneParsesToTheWrittenValues) {
  const std::string text = R"({
    "camera": {"eye": [0, 1, 6], "target": [0, 0.5, 0], "up": [0, 1, 0], "vfov": 35},
    "image": {"width": 320, "height": 200, "spp": 4},
    "background": [0.1, 0.2, 0.3], "ambient": [0.05, 0.05, 0.05], "max_bounces": 3,
    "materials": {
      "gold": {"diffuse": [0.8, 0.6, 0.2], "specular": [0.9, 0.8, 0.5], "exponent": 64,
               "mirror": 0.25, "checker": {"color": [0.1, 0.1, 0.0], "scale": 0.5}},
      "matte": {"diffuse": [0.5, 0.5, 0.5]}
    },
    "objects": [
      {"mesh": "meshes/bunny.obj", "smoothing": "bezier", "level": 12, "material": "gold",
       "weld": false,
       "transform": {"translate": [1, 2, 3], "rotate": {"axis": [0, 0, 2], "degrees": 90},
                     "scale": 2}},
      {"mesh": "meshes/cube.obj", "smoothing": "pn", "material": "matte",
       "transform": {"rotate": {"axis": [1, 0, 0], "degrees": 90}, "scale": [1, 2, 3]}}
    ],
    "lights": [
      {"type": "point", "position": [2, 4, 2], "color": [1, 0.9, 0.8], "intensity": 50},
      {"type": "directional", "direction": [0, -2, 0], "intensity": 0.5}
    ],
    "floor": {"height": -1.0, "size": 20, "material": "matte"}
  })";
  SceneDesc scene = parse_scene(text, kScenePath);

  EXPECT_EQ(scene.source, kScenePath);
  ASSERT_TRUE(scene.camera.has_value());
  expect_vec3(scene.camera->eye, {0, 1, 6});
  expect_vec3(scene.camera->target, {0, 0.5f, 0});
  expect_vec3(scene.camera->up, {0, 1, 0});
  EXPECT_FLOAT_EQ(scene.camera->vfov_degrees, 35.0f);
  EXPECT_EQ(scene.image.width, 320u);
  EXPECT_EQ(scene.image.height, 200u);
  EXPECT_EQ(scene.image.spp, 4u);
  expect_vec3(scene.background, {0.1f, 0.2f, 0.3f});
  expect_vec3(scene.ambient, glm::vec3(0.05f));
  EXPECT_EQ(scene.max_bounces, 3u);

  ASSERT_EQ(scene.materials.size(), 3u);
  EXPECT_EQ(scene.materials[0].name, "default");
  const MaterialDesc& gold = scene.materials[1];
  EXPECT_EQ(gold.name, "gold");
  expect_vec3(gold.diffuse, {0.8f, 0.6f, 0.2f});
  expect_vec3(gold.specular, {0.9f, 0.8f, 0.5f});
  EXPECT_EQ(gold.exponent, 64u);
  EXPECT_FLOAT_EQ(gold.mirror, 0.25f);
  expect_vec3(gold.checker_color, {0.1f, 0.1f, 0.0f});
  EXPECT_FLOAT_EQ(gold.checker_scale, 0.5f);
  EXPECT_EQ(scene.materials[2].name, "matte");
  EXPECT_FLOAT_EQ(scene.materials[2].checker_scale, 0.0f) << "no checker unless asked for";

  ASSERT_EQ(scene.objects.size(), 2u);
  const ObjectDesc& bunny = scene.objects[0];
  EXPECT_EQ(bunny.mesh_path, "scenes/demo/meshes/bunny.obj");
  EXPECT_EQ(bunny.smoothing, SmoothingMode::Bezier);
  EXPECT_EQ(bunny.level, 12u);
  EXPECT_EQ(bunny.material, 1u);
  EXPECT_FALSE(bunny.weld);
  // (1,0,0) scaled by 2 -> (2,0,0), turned 90 degrees about z -> (0,2,0),
  // moved by (1,2,3) -> (1,4,3).
  expect_near(bunny.transform * glm::vec4(1, 0, 0, 1), {1, 4, 3, 1});
  expect_near(bunny.transform * glm::vec4(0, 0, 1, 1), {1, 2, 5, 1});
  const ObjectDesc& cube = scene.objects[1];
  EXPECT_EQ(cube.smoothing, SmoothingMode::Pn);
  EXPECT_FALSE(cube.level.has_value());
  EXPECT_EQ(cube.material, 2u);
  EXPECT_TRUE(cube.weld);
  // (0,1,0) -> (0,2,0) -> 90 degrees about x -> (0,0,2); (0,0,1) -> (0,0,3) -> (0,-3,0).
  expect_near(cube.transform * glm::vec4(0, 1, 0, 1), {0, 0, 2, 1});
  expect_near(cube.transform * glm::vec4(0, 0, 1, 1), {0, -3, 0, 1});

  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].type, LightDesc::Type::Point);
  expect_vec3(scene.lights[0].position, {2, 4, 2});
  expect_vec3(scene.lights[0].color, {1, 0.9f, 0.8f});
  EXPECT_FLOAT_EQ(scene.lights[0].intensity, 50.0f);
  EXPECT_EQ(scene.lights[1].type, LightDesc::Type::Directional);
  expect_vec3(scene.lights[1].direction, {0, -1, 0});  // normalised
  expect_vec3(scene.lights[1].color, {1, 1, 1});
  EXPECT_FLOAT_EQ(scene.lights[1].intensity, 0.5f);

  ASSERT_TRUE(scene.floor.has_value());
  ASSERT_TRUE(scene.floor->height.has_value());
  EXPECT_FLOAT_EQ(*scene.floor->height, -1.0f);
  EXPECT_FLOAT_EQ(scene.floor->size, 20.0f);
  EXPECT_EQ(scene.floor->material, 2u);
}

TEST(SceneParser, MinimalSceneGetsTheDefaults) {
  SceneDesc scene = parse_scene(R"({"objects": []})", kScenePath);
  const SceneDesc defaults;
  EXPECT_FALSE(scene.camera.has_value());
  EXPECT_EQ(scene.image.width, 640u);
  EXPECT_EQ(scene.image.height, 480u);
  EXPECT_EQ(scene.image.spp, 1u);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "default");
  expect_vec3(scene.materials[0].diffuse, defaults.materials[0].diffuse);
  EXPECT_TRUE(scene.objects.empty());
  EXPECT_TRUE(scene.lights.empty());
  expect_vec3(scene.background, defaults.background);
  expect_vec3(scene.ambient, defaults.ambient);
  EXPECT_EQ(scene.max_bounces, defaults.max_bounces);
  EXPECT_FALSE(scene.floor.has_value());
}

TEST(SceneParser, ObjectWithOnlyAMeshGetsTheDefaults) {
  SceneDesc scene = parse_scene(one_object(R"("mesh": "a.obj")"), kScenePath);
  ASSERT_EQ(scene.objects.size(), 1u);
  const ObjectDesc& object = scene.objects[0];
  EXPECT_FALSE(object.smoothing.has_value());
  EXPECT_FALSE(object.level.has_value());
  EXPECT_EQ(object.material, 0u);
  EXPECT_TRUE(object.weld);
  EXPECT_EQ(object.transform, glm::mat4(1.0f));
}

TEST(SceneParser, CameraUpAndVfovHaveDefaults) {
  SceneDesc scene = parse_scene(
      R"({"camera": {"eye": [1, 2, 3], "target": [0, 0, 0]}, "objects": []})", kScenePath);
  ASSERT_TRUE(scene.camera.has_value());
  expect_vec3(scene.camera->up, {0, 1, 0});
  EXPECT_FLOAT_EQ(scene.camera->vfov_degrees, 40.0f);
}

TEST(SceneParser, IntegralFloatsCountAsIntegers) {
  SceneDesc scene = parse_scene(one_object(R"("mesh": "a.obj", "level": 8.0)"), kScenePath);
  EXPECT_EQ(scene.objects[0].level, 8u);
}

TEST(SceneParser, MeshPathsAreResolvedAgainstTheSceneFolder) {
  auto mesh_of = [](const std::string& mesh, const std::string& scene_path) {
    return parse_scene(one_object(R"("mesh": ")" + mesh + "\""), scene_path).objects[0].mesh_path;
  };
  EXPECT_EQ(mesh_of("meshes/b.obj", "scenes/demo/scene.json"), "scenes/demo/meshes/b.obj");
  EXPECT_EQ(mesh_of("../shared/b.obj", "scenes/demo/scene.json"), "scenes/demo/../shared/b.obj");
  EXPECT_EQ(mesh_of("meshes/b.obj", "scene.json"), "meshes/b.obj");
  EXPECT_EQ(mesh_of("/data/b.obj", "scenes/demo/scene.json"), "/data/b.obj");
  EXPECT_EQ(mesh_of("b.obj", "/abs/dir/scene.json"), "/abs/dir/b.obj");
}

TEST(SceneParser, UserMaterialsFollowTheDefaultInFileOrder) {
  SceneDesc scene = parse_scene(R"({"materials": {"zinc": {}, "gold": {}, "amber": {}},
      "objects": [{"mesh": "a.obj", "material": "gold"}, {"mesh": "b.obj", "material": "default"}]})",
                                kScenePath);
  ASSERT_EQ(scene.materials.size(), 4u);
  EXPECT_EQ(scene.materials[0].name, "default");
  EXPECT_EQ(scene.materials[1].name, "zinc");
  EXPECT_EQ(scene.materials[2].name, "gold");
  EXPECT_EQ(scene.materials[3].name, "amber");
  EXPECT_EQ(scene.objects[0].material, 2u);
  EXPECT_EQ(scene.objects[1].material, 0u);
}

TEST(SceneParser, MaterialNamedDefaultRestylesTheBuiltInOne) {
  SceneDesc scene = parse_scene(
      R"({"materials": {"default": {"diffuse": [1, 0, 0]}}, "objects": [{"mesh": "a.obj"}]})",
      kScenePath);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "default");
  expect_vec3(scene.materials[0].diffuse, {1, 0, 0});
  EXPECT_EQ(scene.objects[0].material, 0u);
}

TEST(SceneParser, FloorWithoutMaterialGetsTheBuiltInChecker) {
  SceneDesc scene = parse_scene(R"({"objects": [], "floor": {}})", kScenePath);
  ASSERT_TRUE(scene.floor.has_value());
  EXPECT_FALSE(scene.floor->height.has_value());
  EXPECT_FLOAT_EQ(scene.floor->size, 0.0f);
  ASSERT_EQ(scene.materials.size(), 2u);
  ASSERT_EQ(scene.floor->material, 1u);
  EXPECT_EQ(scene.materials[1].name, kFloorMaterialName);
  EXPECT_FLOAT_EQ(scene.materials[1].checker_scale, 1.0f);
}

TEST(SceneParser, CheckerWithoutScaleHasCellsOfOneUnit) {
  SceneDesc scene =
      parse_scene(R"({"materials": {"c": {"checker": {}}}, "objects": []})", kScenePath);
  EXPECT_FLOAT_EQ(scene.materials[1].checker_scale, 1.0f);
}

TEST(SceneParser, BracketsInsideStringsDoNotCountAsNesting) {
  std::string mesh(1000, '[');
  SceneDesc scene = parse_scene(one_object(R"("mesh": ")" + mesh + "\""), "s.json");
  EXPECT_EQ(scene.objects[0].mesh_path, mesh);
}

TEST(SceneParser, UnicodeByteOrderMarkIsAccepted) {
  SceneDesc scene = parse_scene("\xEF\xBB\xBF{\"objects\": [], \"max_bounces\": 1}", "s.json");
  EXPECT_EQ(scene.max_bounces, 1u);
}

// ---------------------------------------------------------------------------
// Errors: file name, JSON pointer, and what is wrong

struct ErrorCase {
  const char* name;
  std::string text;
  const char* pointer;
  const char* what;
};

TEST(SceneParserErrors, EachProblemNamesTheFileThePointerAndTheFault) {
  const std::string mesh = R"("mesh": "a.obj", )";
  const std::vector<ErrorCase> cases = {
      {"top level is an array", "[]", "top level", "expected an object, got an array"},
      {"unknown top-level key", R"({"objects": [], "lihgts": []})", "/lihgts",
       "unknown key 'lihgts'"},
      {"unknown key with a slash", R"({"objects": [], "a/b": 1})", "/a~1b", "unknown key 'a/b'"},
      {"objects missing", "{}", "top level", "missing required key 'objects'"},
      {"objects not an array", R"({"objects": {}})", "/objects",
       "expected an array, got an object"},
      {"object not an object", R"({"objects": [3]})", "/objects/0", "expected an object"},
      {"mesh missing", R"({"objects": [{}]})", "/objects/0", "missing required key 'mesh'"},
      {"mesh not a string", one_object(R"("mesh": 3)"), "/objects/0/mesh",
       "expected a string, got a number"},
      {"mesh empty", one_object(R"("mesh": "")"), "/objects/0/mesh", "non-empty"},
      {"unknown object key", one_object(mesh + R"("levle": 3)"), "/objects/0/levle",
       "unknown key 'levle'"},
      {"level 0", one_object(mesh + R"("level": 0)"), "/objects/0/level",
       "must be an integer in [1, 256], got 0"},
      {"level 300", one_object(mesh + R"("level": 300)"), "/objects/0/level",
       "must be an integer in [1, 256], got 300"},
      {"level negative", one_object(mesh + R"("level": -1)"), "/objects/0/level", "[1, 256]"},
      {"level huge", one_object(mesh + R"("level": 99999999999999999999)"), "/objects/0/level",
       "[1, 256]"},
      {"level fractional", one_object(mesh + R"("level": 2.5)"), "/objects/0/level",
       "expected an integer"},
      {"level a string", one_object(mesh + R"("level": "8")"), "/objects/0/level",
       "expected an integer, got a string"},
      {"bad smoothing name", one_object(mesh + R"("smoothing": "cubic")"), "/objects/0/smoothing",
       "unknown smoothing mode 'cubic'"},
      {"smoothing not a string", one_object(mesh + R"("smoothing": 1)"), "/objects/0/smoothing",
       "expected a string"},
      {"unknown material", one_object(mesh + R"("material": "silver")"), "/objects/0/material",
       "unknown material 'silver'"},
      {"weld not a boolean", one_object(mesh + R"("weld": "yes")"), "/objects/0/weld",
       "expected true or false"},
      {"keep_duplicates not a boolean", one_object(mesh + R"("keep_duplicates": 1)"),
       "/objects/0/keep_duplicates", "expected true or false"},
      {"unknown transform key", one_object(mesh + R"("transform": {"rotation": 1})"),
       "/objects/0/transform/rotation", "unknown key 'rotation'"},
      {"rotate axis zero",
       one_object(mesh + R"("transform": {"rotate": {"axis": [0, 0, 0], "degrees": 9}})"),
       "/objects/0/transform/rotate/axis", "non-zero"},
      {"rotate without degrees",
       one_object(mesh + R"("transform": {"rotate": {"axis": [0, 1, 0]}})"),
       "/objects/0/transform/rotate", "missing required key 'degrees'"},
      {"scale zero", one_object(mesh + R"("transform": {"scale": 0})"),
       "/objects/0/transform/scale", "must not be zero"},
      {"scale component zero", one_object(mesh + R"("transform": {"scale": [1, 0, 1]})"),
       "/objects/0/transform/scale/1", "must not be zero"},
      {"scale a string", one_object(mesh + R"("transform": {"scale": "big"})"),
       "/objects/0/transform/scale", "expected a number or an array of 3 numbers"},
      {"translate too short", one_object(mesh + R"("transform": {"translate": [1, 2]})"),
       "/objects/0/transform/translate", "expected 3 numbers, got 2"},
      {"translate element a string",
       one_object(mesh + R"("transform": {"translate": [1, "2", 3]})"),
       "/objects/0/transform/translate/1", "expected a number, got a string"},
      {"camera without eye", R"({"camera": {"target": [0, 0, 0]}, "objects": []})", "/camera",
       "missing required key 'eye'"},
      {"camera unknown key", R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 30},
         "objects": []})",
       "/camera/fov", "unknown key 'fov'"},
      {"vfov 0", R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "vfov": 0}, "objects": []})",
       "/camera/vfov", "between 0 and 180"},
      {"vfov 180",
       R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "vfov": 180}, "objects": []})",
       "/camera/vfov", "between 0 and 180"},
      {"vfov too large for a float",
       R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "vfov": 1e39}, "objects": []})",
       "/camera/vfov", "too large for single precision"},
      {"eye equals target", R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}, "objects": []})",
       "/camera/target", "different point from eye"},
      // Apart, but the squared distance overflows or underflows float.
      {"eye too far from target",
       R"({"camera": {"eye": [0, 0, 1e20], "target": [0, 0, 0]}, "objects": []})",
       "/camera/target", "is 1e+20 units from eye, too far"},
      {"eye too close to target",
       R"({"camera": {"eye": [0, 0, 1e-30], "target": [0, 0, 0]}, "objects": []})",
       "/camera/target", "is 1e-30 units from eye, too close"},
      {"up parallel to view",
       R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}, "objects": []})", "/camera/up",
       "parallel to the view direction"},
      {"up zero",
       R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 0, 0]}, "objects": []})",
       "/camera/up", "non-zero"},
      {"width 0", R"({"image": {"width": 0}, "objects": []})", "/image/width", "[1, 16384]"},
      {"width 20000", R"({"image": {"width": 20000}, "objects": []})", "/image/width",
       "[1, 16384]"},
      {"height 0", R"({"image": {"height": 0}, "objects": []})", "/image/height", "[1, 16384]"},
      {"spp 0", R"({"image": {"spp": 0}, "objects": []})", "/image/spp", "[1, 1024]"},
      {"spp 2000", R"({"image": {"spp": 2000}, "objects": []})", "/image/spp", "[1, 1024]"},
      {"image unknown key", R"({"image": {"samples": 4}, "objects": []})", "/image/samples",
       "unknown key 'samples'"},
      {"negative colour", R"({"background": [0, -0.5, 0], "objects": []})", "/background/1",
       "must not be negative"},
      {"colour too short", R"({"background": [1, 1], "objects": []})", "/background",
       "expected 3 numbers, got 2"},
      {"colour a string", R"({"ambient": "grey", "objects": []})", "/ambient",
       "expected an array of 3 numbers, got a string"},
      {"max_bounces 100", R"({"max_bounces": 100, "objects": []})", "/max_bounces", "[0, 64]"},
      {"materials not an object", R"({"materials": [], "objects": []})", "/materials",
       "expected an object, got an array"},
      {"material with empty name", R"({"materials": {"": {}}, "objects": []})", "/materials/",
       "non-empty name"},
      {"mirror 1.5", R"({"materials": {"gold": {"mirror": 1.5}}, "objects": []})",
       "/materials/gold/mirror", "[0, 1]"},
      {"exponent -1", R"({"materials": {"gold": {"exponent": -1}}, "objects": []})",
       "/materials/gold/exponent", "[0, 10000]"},
      {"exponent 20000", R"({"materials": {"gold": {"exponent": 20000}}, "objects": []})",
       "/materials/gold/exponent", "[0, 10000]"},
      {"checker scale 0", R"({"materials": {"gold": {"checker": {"scale": 0}}}, "objects": []})",
       "/materials/gold/checker/scale", "greater than 0"},
      {"unknown material key", R"({"materials": {"gold": {"roughness": 0.5}}, "objects": []})",
       "/materials/gold/roughness", "unknown key 'roughness'"},
      {"lights not an array", R"({"lights": {}, "objects": []})", "/lights", "expected an array"},
      {"light without type", R"({"lights": [{"position": [0, 1, 0]}], "objects": []})", "/lights/0",
       "missing required key 'type'"},
      {"light of unknown type", R"({"lights": [{"type": "spot"}], "objects": []})",
       "/lights/0/type", "unknown light type 'spot'"},
      {"point light without position", R"({"lights": [{"type": "point"}], "objects": []})",
       "/lights/0", "missing required key 'position'"},
      {"point light with a direction",
       R"({"lights": [{"type": "point", "position": [0, 1, 0], "direction": [0, -1, 0]}],
         "objects": []})",
       "/lights/0/direction", "unknown key 'direction'"},
      {"directional light without direction",
       R"({"lights": [{"type": "directional"}], "objects": []})", "/lights/0",
       "missing required key 'direction'"},
      {"directional light with zero direction",
       R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}], "objects": []})",
       "/lights/0/direction", "non-zero"},
      {"negative intensity",
       R"({"lights": [{"type": "point", "position": [0, 1, 0], "intensity": -1}],
         "objects": []})",
       "/lights/0/intensity", "must not be negative"},
      // color * intensity is what the kernel gets; inf there made inf * 0 = NaN pixels.
      {"radiance past float",
       R"({"lights": [{"type": "directional", "direction": [0, 0, -1], "color": [1e30, 1, 1],
         "intensity": 1e30}], "objects": []})",
       "/lights/0/intensity", "times intensity 1e+30 is past single precision"},
      {"floor size 0", R"({"floor": {"size": 0}, "objects": []})", "/floor/size", "greater than 0"},
      {"floor of unknown material", R"({"floor": {"material": "marble"}, "objects": []})",
       "/floor/material", "unknown material 'marble'"},
      {"duplicate key", one_object(mesh + R"("level": 2, "level": 3)"), "/objects/0/level",
       "duplicate key 'level'"},
  };
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.name);
    std::string message = error_of(c.text);
    EXPECT_NE(message.find(kScenePath), std::string::npos) << message;
    EXPECT_NE(message.find(std::string(c.pointer) + ": "), std::string::npos) << message;
    EXPECT_NE(message.find(c.what), std::string::npos) << message;
  }
}

TEST(SceneParserErrors, UnknownMaterialListsTheDefinedOnes) {
  std::string message = error_of(R"({"materials": {"gold": {}},
      "objects": [{"mesh": "a.obj", "material": "silver"}]})");
  EXPECT_NE(message.find("unknown material 'silver' (defined: default, gold)"), std::string::npos)
      << message;
}

TEST(SceneParserErrors, SyntaxErrorsNameTheLine) {
  struct SyntaxCase {
    const char* name;
    std::string text;
    int line;
  };
  const std::vector<SyntaxCase> cases = {
      {"trailing comma", "{\n  \"objects\": [\n    {\"mesh\": \"a.obj\",}\n  ]\n}", 3},
      {"missing comma", "{\n  \"objects\": []\n  \"floor\": {}\n}", 3},
      {"empty text", "", 1},
      {"unexpected end", "{\n  \"objects\": [\n", 3},
      {"garbage after blank lines", "\n\n\n   nope", 4},
      {"raw newline inside a string", "{\"objects\": [], \"x\n\": 1}", 1},
      {"comment", "{\n  // no comments in JSON\n  \"objects\": []\n}", 2},
  };
  for (const SyntaxCase& c : cases) {
    SCOPED_TRACE(c.name);
    std::string message = error_of(c.text);
    std::string where = std::string(kScenePath) + ":" + std::to_string(c.line) + ": invalid JSON";
    EXPECT_EQ(message.rfind(where, 0), 0u) << message;
  }
}

TEST(SceneParserErrors, SchemaErrorsNameTheLineOfTheValue) {
  const std::string text =
      "{\n"
      "  \"objects\": [\n"
      "    {\"mesh\": \"a.obj\",\n"
      "     \"level\": 300},\n"
      "    {\"smoothing\": \"pn\"}\n"
      "  ]\n"
      "}\n";
  std::string message = error_of(text);
  EXPECT_EQ(message.rfind(std::string(kScenePath) + ":4: /objects/0/level: ", 0), 0u) << message;

  std::string fixed_level = text;
  fixed_level.replace(fixed_level.find("300"), 3, "3");
  message = error_of(fixed_level);
  EXPECT_EQ(
      message.rfind(std::string(kScenePath) + ":5: /objects/1: missing required key 'mesh'", 0), 0u)
      << message;

  // Unknown keys of an object are reported before its values are checked.
  std::string with_colour = text;
  with_colour.replace(with_colour.find("  ]\n"), 4, "  ],\n\n  \"colour\": [1, 1, 1]\n");
  message = error_of(with_colour);
  EXPECT_EQ(message.rfind(std::string(kScenePath) + ":8: /colour: unknown key 'colour'", 0), 0u)
      << message;
}

TEST(SceneParserErrors, DuplicateKeyNamesTheLineOfTheSecondOne) {
  std::string message = error_of("{\"objects\": [],\n\"max_bounces\": 1,\n\"max_bounces\": 2}");
  EXPECT_EQ(message.rfind(std::string(kScenePath) + ":3: /max_bounces: duplicate key", 0), 0u)
      << message;
}

TEST(SceneParserErrors, NumberTooLargeForADoubleNamesItsLine) {
  std::string message = error_of("{\"objects\": [],\n\n\"max_bounces\": 1e400}");
  EXPECT_EQ(message.rfind(std::string(kScenePath) + ":3: ", 0), 0u) << message;
  EXPECT_NE(message.find("1e400 is too large"), std::string::npos) << message;
}

TEST(SceneParserErrors, HundredThousandDeepNestingIsRejectedCleanly) {
  const std::size_t depth = 100000;
  std::string text = "{\"objects\": " + std::string(depth, '[') + std::string(depth, ']') + "}";
  std::string message = error_of(text);
  EXPECT_EQ(message.rfind(std::string(kScenePath) + ":1: ", 0), 0u) << message;
  EXPECT_NE(message.find("nested deeper than 64 levels"), std::string::npos) << message;

  // The same without a closing bracket, spread over lines: the line of the
  // first bracket too deep is reported.
  std::string lines;
  for (std::size_t i = 0; i < depth; ++i) lines += "[\n";
  message = error_of(lines);
  EXPECT_EQ(message.rfind(std::string(kScenePath) + ":65: ", 0), 0u) << message;
}

TEST(SceneParserErrors, NestingLimitIsExactlySixtyFourLevels) {
  // The top-level object and "objects" are two levels; 62 more make 64.
  auto nested = [](int inner) {
    return "{\"objects\": [" + std::string(static_cast<std::size_t>(inner), '[') +
           std::string(static_cast<std::size_t>(inner), ']') + "]}";
  };
  std::string at_limit = error_of(nested(62));
  EXPECT_NE(at_limit.find("/objects/0: expected an object"), std::string::npos) << at_limit;
  std::string over_limit = error_of(nested(63));
  EXPECT_NE(over_limit.find("nested deeper than 64"), std::string::npos) << over_limit;
}

// ---------------------------------------------------------------------------
// Files

class SceneFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("smoothrt_scene_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ / "sub" / "locked.json", fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) {
    fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  fs::path dir_;
};

TEST_F(SceneFile, LoadsAndResolvesMeshesWithoutOpeningThem) {
  std::string path = write("sub/scene.json", one_object(R"("mesh": "missing.obj")"));
  SceneDesc scene = load_scene_file(path);
  EXPECT_EQ(scene.source, path);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].mesh_path, (dir_ / "sub" / "missing.obj").string());
}

TEST_F(SceneFile, MissingFileIsAnInputErrorNamingIt) {
  std::string path = (dir_ / "nope.json").string();
  try {
    (void)load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": no such file"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFile, DirectoryIsAnInputErrorNamingIt) {
  std::string path = (dir_ / "sub").string();
  try {
    (void)load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not a regular file"), std::string::npos)
        << e.what();
  }
}

TEST_F(SceneFile, UnreadableFileIsAnInputErrorNamingIt) {
  std::string path = write("sub/locked.json", R"({"objects": []})");
  fs::permissions(path, fs::perms::none);
  if (std::ifstream(path).good()) GTEST_SKIP() << "running with permission to read anything";
  try {
    (void)load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cannot open"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFile, SyntaxErrorInAFileNamesFileAndLine) {
  std::string path = write("broken.json", "{\n  \"objects\": [\n  }\n");
  try {
    (void)load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3: invalid JSON", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace smoothrt
