// Scene files with hundreds of thousands of values: they parse (issue 18
// item 16: 3*10^5 lights took 29 s, quadratic in nlohmann's callback parser),
// and their errors still name the line and the JSON pointer. Speed itself is
// measured by tests/bench/scene_parse_bench.cpp, not here.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "generated_scenes.h"
#include "scene/scene_parser.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

constexpr std::size_t kLightCount = 300000;

const std::string& many_lights() {
  static const std::string text = test::scene_with_point_lights(kLightCount);
  return text;
}

std::string scale_error_of(const std::string& text) {
  try {
    (void)parse_scene(text, "big.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(SceneParserScale, ThreeHundredThousandLightsParse) {
  const SceneDesc scene = parse_scene(many_lights(), "big.json");
  ASSERT_EQ(scene.lights.size(), kLightCount);
  const LightDesc& last = scene.lights.back();
  EXPECT_EQ(last.type, LightDesc::Type::Point);
  EXPECT_FLOAT_EQ(last.position.x, float(kLightCount - 1));
  EXPECT_FLOAT_EQ(last.position.z, -float(kLightCount - 1));
  EXPECT_FLOAT_EQ(last.intensity, float(kLightCount));
}

TEST(SceneParserScale, ErrorInTheLastLightNamesItsLineAndPointer) {
  std::string text = many_lights();
  const std::string last_intensity = "\"intensity\": " + std::to_string(kLightCount) + "}";
  text.replace(text.rfind(last_intensity), last_intensity.size(), "\"intensity\": -1}");
  const std::string message = scale_error_of(text);
  EXPECT_EQ(message.rfind("big.json:" + std::to_string(kLightCount + 2) + ": /lights/" +
                              std::to_string(kLightCount - 1) + "/intensity: must not be negative",
                          0),
            0u)
      << message;
}

TEST(SceneParserScale, HundredThousandMaterialsKeepTheirFileOrder) {
  const std::size_t count = 100000;
  const SceneDesc scene = parse_scene(test::scene_with_materials(count), "big.json");
  ASSERT_EQ(scene.materials.size(), count + 1);  // and the built-in default first
  EXPECT_EQ(scene.materials[1].name, "m0");
  EXPECT_EQ(scene.materials[count].name, "m" + std::to_string(count - 1));
}

// Objects too: looking up each object's line while parsing made this
// quadratic (8,000 objects took 11.5 s); lines are found for errors only.
TEST(SceneParserScale, HundredThousandObjectsParse) {
  constexpr std::size_t kObjects = 100000;
  std::string text = "{\"objects\": [\n";
  for (std::size_t i = 0; i < kObjects; ++i)
    text += std::string(i ? ",\n" : "") + "  {\"mesh\": \"m" + std::to_string(i) + ".obj\", \"level\": 2}";
  text += "\n]}\n";
  const SceneDesc scene = parse_scene(text, "big.json");
  ASSERT_EQ(scene.objects.size(), kObjects);
  EXPECT_NE(scene.objects.back().mesh_path.find("m" + std::to_string(kObjects - 1) + ".obj"),
            std::string::npos);
  // The line of the last object's mesh, looked up afterwards as a mesh error does.
  EXPECT_EQ(scene_line(scene, "/objects/" + std::to_string(kObjects - 1) + "/mesh"), kObjects + 1);
}

TEST(SceneParserScale, DuplicateKeyInALargeObjectNamesTheSecondOne) {
  std::string text = test::scene_with_materials(1000);
  text.replace(text.rfind("]}\n}}"), 5, "]},\n  \"m7\": {}\n}}");
  const std::string message = scale_error_of(text);
  EXPECT_EQ(message.rfind("big.json:1002: /materials/m7: duplicate key 'm7'", 0), 0u) << message;
}

TEST(SceneParserScale, ProgressHearsRisingFractionsOfTheText) {
  std::vector<double> heard;
  (void)parse_scene(many_lights(), "big.json", [&](double f) { heard.push_back(f); });
  // About one call per MiB of the 28 MB text.
  ASSERT_GE(heard.size(), many_lights().size() / (1 << 20) - 1);
  for (std::size_t i = 0; i < heard.size(); ++i) {
    EXPECT_GT(heard[i], i == 0 ? 0.0 : heard[i - 1]);
    EXPECT_LE(heard[i], 1.0);
  }
}

}  // namespace
}  // namespace smoothrt
