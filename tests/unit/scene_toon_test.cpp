// A scene file's toon keys beyond the paper (shade colour, ramp, X-Toon) and the material's
// "shade": the values read, the lookups put into the Scene, and one-line errors with key paths.
#include <gtest/gtest.h>

#include "engine/io/image_file.h"
#include "engine/io/scene_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::ScratchDir;

SceneDescription parseIn(const std::filesystem::path& folder, const std::string& rest) {
  return parseSceneJson(R"({"models": [{"source": "builtin:cube"}])" + rest + "}", folder,
                        "test.json");
}

std::string toonErrorIn(const std::string& rest) {
  return errorOf([&] { parseIn(std::filesystem::temp_directory_path(), rest); });
}

TEST(SceneToon, ShadeRampAndXToonAreRead) {
  ScratchDir scratch;
  RgbaImage image{.width = 2, .height = 2, .pixels = std::vector<std::uint8_t>(16, 51)};
  writePng(scratch.path() / "map.png", image);
  const SceneDescription description = parseIn(scratch.path(), R"(, "toon": {
      "shade": {"color": [0.2, 0.1, 0.3], "override": true},
      "ramp": [{"at": 0, "color": [0.1, 0.1, 0.2]}, {"at": 0.5, "color": [1, 1, 1]}],
      "xtoon": {"image": "map.png", "axis": "n-dot-v", "power": 2}})");
  ASSERT_TRUE(description.toon);
  const ToonSettings& toon = *description.toon;
  EXPECT_TRUE(toon.shade.enabled);
  EXPECT_TRUE(toon.shade.override);
  EXPECT_EQ(toon.shade.color, glm::vec3(0.2f, 0.1f, 0.3f));
  EXPECT_TRUE(toon.ramp);
  EXPECT_EQ(rampTexel(description.scene.toonRamp, 0.25f), glm::vec4(0.1f, 0.1f, 0.2f, 1));
  EXPECT_EQ(rampTexel(description.scene.toonRamp, 0.75f), glm::vec4(1, 1, 1, 1));
  EXPECT_TRUE(toon.xtoon.enabled);
  EXPECT_EQ(toon.xtoon.axis, XToonAxis::NDotV);
  EXPECT_EQ(toon.xtoon.power, 2.0f);
  EXPECT_EQ(description.scene.xtoonMap, lookupFromImage(image));
  EXPECT_EQ(toonFeatures(toon), TOON_SHADE | TOON_RAMP | TOON_XTOON);

  const SceneDescription depth = parseIn(scratch.path(), R"(, "toon": {
      "ramp": "map.png", "xtoon": {"near": 1, "far": 8, "enabled": false}})");
  EXPECT_TRUE(depth.toon->ramp);
  EXPECT_EQ(depth.scene.toonRamp, rampFromImage(image));
  EXPECT_FALSE(depth.toon->xtoon.enabled);
  EXPECT_EQ(depth.toon->xtoon.nearDistance, 1.0f);
  EXPECT_EQ(depth.toon->xtoon.farDistance, 8.0f);
  EXPECT_TRUE(depth.scene.xtoonMap.empty()) << "no image: the built-in map";
}

TEST(SceneToon, MaterialShadeColour) {
  const SceneDescription description = parseIn(std::filesystem::temp_directory_path(), "");
  EXPECT_FALSE(description.scene.materials[0].shadeColor);
  const SceneDescription shaded = parseSceneJson(
      R"({"models": [{"source": "builtin:cube", "material": {"shade": [0.5, 0.2, 0.1]}}]})",
      std::filesystem::temp_directory_path(), "test.json");
  ASSERT_TRUE(shaded.scene.materials[0].shadeColor);
  EXPECT_EQ(*shaded.scene.materials[0].shadeColor, glm::vec3(0.5f, 0.2f, 0.1f));
  EXPECT_TRUE(hasShadeColors(shaded.scene));
}

TEST(SceneToon, ErrorsNameTheKeyPath) {
  const std::pair<std::string, std::string> cases[] = {
      {R"(, "toon": {"ramp": []})",
       "test.json: toon.ramp: expected an image file name or an array"},
      {R"(, "toon": {"ramp": 3})", "test.json: toon.ramp: expected an image file name or an array"},
      {R"(, "toon": {"ramp": [{"at": 0.5, "color": [1, 1, 1]}, {"at": 0.2, "color": [0, 0, 0]}]})",
       "test.json: toon.ramp[1].at: must be greater than the previous stop's 0.5 (stops are "
       "sorted by at)"},
      {R"(, "toon": {"ramp": [{"at": 1.5, "color": [1, 1, 1]}]})",
       "test.json: toon.ramp[0].at: expected a number from 0 to 1"},
      {R"(, "toon": {"ramp": [{"at": 0}]})",
       "test.json: toon.ramp[0]: a colour stop needs \"at\" and \"color\""},
      {R"(, "toon": {"ramp": [{"at": 0, "colour": [1, 1, 1]}]})",
       "test.json: toon.ramp[0].colour: unknown key"},
      {R"(, "toon": {"ramp": "nowhere/ramp.png"})", "test.json: toon.ramp: "},
      {R"(, "toon": {"shade": [0, 0, 0]})", "test.json: toon.shade: expected an object"},
      {R"(, "toon": {"shade": {"color": [2, 0, 0]}})",
       "test.json: toon.shade.color: colour components must be from 0 to 1"},
      {R"(, "toon": {"xtoon": {"axis": "height"}})",
       "test.json: toon.xtoon.axis: expected \"depth\" or \"n-dot-v\""},
      {R"(, "toon": {"xtoon": {"near": 2}})", "test.json: toon.xtoon.far: missing"},
      {R"(, "toon": {"xtoon": {"near": 2, "far": 1}})",
       "test.json: toon.xtoon.far: must be greater than near (2)"},
      {R"(, "toon": {"xtoon": {"power": -1}})", "test.json: toon.xtoon.power: expected a number"},
      {R"(, "toon": {"xtoon": {"image": 7}})",
       "test.json: toon.xtoon.image: expected an image file name"},
  };
  for (const auto& [rest, expected] : cases) {
    const std::string message = toonErrorIn(rest);
    EXPECT_EQ(message.rfind(expected, 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  const std::string missing = toonErrorIn(R"(, "toon": {"ramp": "nowhere/ramp.png"})");
  EXPECT_NE(missing.find("nowhere/ramp.png: no such file"), std::string::npos) << missing;
  const std::string material = errorOf([] {
    parseSceneJson(R"({"models": [{"source": "builtin:cube", "material": {"shade": 1}}]})",
                   std::filesystem::temp_directory_path(), "test.json");
  });
  EXPECT_EQ(material, "test.json: models[0].material.shade: expected an array of 3 numbers");
}

}  // namespace
}  // namespace celvk
