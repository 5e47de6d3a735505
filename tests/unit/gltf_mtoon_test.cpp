// VRMC_materials_mtoon read from small hand-written glTF files: the factors arrive in the
// material as written (or as the specification's defaults), out-of-range numbers are
// clamped, wrong types fail in one line naming the file and the property, and the
// properties celvk does not draw are listed in one warning line.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "apps/common/render_scene.h"
#include "engine/io/gltf_materials.h"
#include "engine/io/model_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::ScratchDir;

// One triangle whose material carries `mtoon` (the extension's JSON object), and a
// second material without it.
std::string triangleWithMToon(const std::string& mtoon) {
  return R"({
  "asset": {"version": "2.0"},
  "extensionsUsed": ["VRMC_materials_mtoon"],
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "materials": [
    {"name": "skin", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.8, 0.7, 1]},
     "extensions": {"VRMC_materials_mtoon": )" +
         mtoon + R"(}},
    {"name": "plain"}],
  "meshes": [{"primitives": [
    {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0},
    {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 1}]}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 72, "byteLength": 6}],
  "buffers": [{"byteLength": 80, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAA="}]
})";
}

const Material& byName(const LoadedModel& model, const std::string& name) {
  for (const Material& material : model.materials)
    if (material.name == name) return material;
  throw Error("no material " + name);
}

TEST(GltfMToon, FactorsAreRead) {
  ScratchDir scratch;
  const LoadedModel model = loadModelFile(scratch.write("mtoon.gltf", triangleWithMToon(R"({
      "specVersion": "1.0", "shadeColorFactor": [0.6, 0.3, 0.4],
      "shadingShiftFactor": -0.2, "shadingToonyFactor": 0.95,
      "parametricRimColorFactor": [0.1, 0.2, 0.3], "parametricRimFresnelPowerFactor": 3,
      "parametricRimLiftFactor": 0.15, "rimLightingMixFactor": 0.5,
      "outlineWidthMode": "screenCoordinates", "outlineWidthFactor": 0.01,
      "outlineColorFactor": [0.2, 0.1, 0], "outlineLightingMixFactor": 0})")));
  const Material& skin = byName(model, "skin");
  ASSERT_TRUE(skin.mtoon && skin.shadeColor);
  EXPECT_EQ(*skin.shadeColor, glm::vec3(0.6f, 0.3f, 0.4f));
  EXPECT_EQ(skin.mtoon->shadingShift, -0.2f);
  EXPECT_EQ(skin.mtoon->shadingToony, 0.95f);
  EXPECT_EQ(skin.mtoon->rimColor, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(skin.mtoon->rimFresnelPower, 3.0f);
  EXPECT_EQ(skin.mtoon->rimLift, 0.15f);
  EXPECT_EQ(skin.mtoon->rimLightingMix, 0.5f);
  EXPECT_EQ(skin.mtoon->outlineWidthMode, MToonOutlineWidth::Screen);
  EXPECT_EQ(skin.mtoon->outlineWidth, 0.01f);
  EXPECT_EQ(skin.mtoon->outlineColor, glm::vec3(0.2f, 0.1f, 0.0f));
  EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
  const Material& plain = byName(model, "plain");
  EXPECT_FALSE(plain.mtoon || plain.shadeColor);
}

TEST(GltfMToon, DefaultsAreTheSpecificationsAndRangesAreClamped) {
  ScratchDir scratch;
  const MToonMaterial defaults =
      *byName(
           loadModelFile(scratch.write("a.gltf", triangleWithMToon(R"({"specVersion": "1.0"})"))),
           "skin")
           .mtoon;
  EXPECT_EQ(defaults, MToonMaterial{});
  EXPECT_EQ(defaults.shadingToony, 0.9f);
  EXPECT_EQ(defaults.rimFresnelPower, 5.0f);
  EXPECT_EQ(defaults.rimLightingMix, 1.0f);
  const Material clamped =
      byName(loadModelFile(scratch.write("b.gltf", triangleWithMToon(R"({"shadingToonyFactor": 1.7,
          "shadeColorFactor": [2, -1, 0.5], "rimLightingMixFactor": -3,
          "outlineWidthFactor": -1, "parametricRimFresnelPowerFactor": -2})"))),
             "skin");
  EXPECT_EQ(clamped.mtoon->shadingToony, 1.0f);
  EXPECT_EQ(*clamped.shadeColor, glm::vec3(1.0f, 0.0f, 0.5f));
  EXPECT_EQ(clamped.mtoon->rimLightingMix, 0.0f);
  EXPECT_EQ(clamped.mtoon->outlineWidth, 0.0f);
  EXPECT_EQ(clamped.mtoon->rimFresnelPower, 0.0f);
}

TEST(GltfMToon, WrongTypesFailInOneLineNamingTheProperty) {
  ScratchDir scratch;
  const std::pair<std::string, std::string> cases[] = {
      {R"({"shadingToonyFactor": "soft"})",
       "VRMC_materials_mtoon.shadingToonyFactor: expected a number"},
      {R"({"shadeColorFactor": [1, 1]})",
       "VRMC_materials_mtoon.shadeColorFactor: expected an array of 3 numbers"},
      {R"({"parametricRimColorFactor": [1, "x", 1]})",
       "VRMC_materials_mtoon.parametricRimColorFactor: expected an array"},
      {R"({"outlineWidthMode": "pixels"})",
       "VRMC_materials_mtoon.outlineWidthMode: expected \"none\", \"worldCoordinates\" or "
       "\"screenCoordinates\", got \"pixels\""},
      {R"({"outlineWidthMode": 1})", "VRMC_materials_mtoon.outlineWidthMode: expected"},
  };
  for (const auto& [mtoon, expected] : cases) {
    SCOPED_TRACE(mtoon);
    const std::filesystem::path file = scratch.write("bad.gltf", triangleWithMToon(mtoon));
    const std::string message = errorOf([&] { loadModelFile(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("material 0: " + expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // tinygltf drops an extension that is not an object: the material is then a plain one.
  const LoadedModel array = loadModelFile(scratch.write("array.gltf", triangleWithMToon("[1, 2]")));
  EXPECT_FALSE(byName(array, "skin").mtoon);
}

TEST(GltfMToon, UnimplementedPropertiesAreListedInOneLine) {
  ScratchDir scratch;
  const LoadedModel model = loadModelFile(scratch.write("t.gltf", triangleWithMToon(R"({
      "outlineWidthMode": "worldCoordinates", "outlineWidthFactor": 0.01,
      "outlineLightingMixFactor": 0.5})")));
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_NE(model.warnings[0].find("not implemented, ignored: outlineLightingMixFactor"),
            std::string::npos)
      << model.warnings[0];
  EXPECT_TRUE(byName(model, "skin").mtoon) << "the rest is still read";
}

// A model whose materials carry MToon turns the MToon and shade options on, and its outline
// the inverted hull, unless the command line set the outline.
TEST(GltfMToon, AModelWithMToonTurnsItsOptionsOn) {
  RenderOptions options;
  options.model = (test_support::testDataDir() / "gltf" / "mtoon_outline.gltf").string();
  const RenderScene built = buildRenderScene(options, 1.0f);
  EXPECT_TRUE(built.toon.mtoon);
  EXPECT_TRUE(built.toon.shade.enabled);
  EXPECT_TRUE(built.outline.enabled);
  EXPECT_EQ(built.outline.mode, OutlineMode::Hull);
  EXPECT_EQ(toonFeatures(built.toon), TOON_SHADE | TOON_MTOON);
  RenderOptions sobel = parseRenderOptions({"--model", options.model, "--outline-mode", "sobel"});
  EXPECT_FALSE(buildRenderScene(sobel, 1.0f).outline.enabled) << "the flag set the outline";
  RenderOptions plain;
  plain.model = "builtin:knot";
  EXPECT_EQ(toonFeatures(buildRenderScene(plain, 1.0f).toon), 0u);
}

// A scene file that says "mtoon" and "shade" itself (as a saved one does) keeps them off for
// an MToon model, and its "outline" keeps the hull off; one that does not say them gets the
// model's options, as a model given alone does.
TEST(GltfMToon, ASceneFileThatChoosesTheToonOptionsKeepsThem) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("celvk-mtoon-choices-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string model = (test_support::testDataDir() / "gltf" / "mtoon_outline.gltf").string();
  const auto build = [&](const std::string& name, const std::string& extra) {
    const std::filesystem::path path = folder / name;
    std::ofstream(path) << R"({"models": [{"source": ")" + model + "\"}]" + extra + "}";
    RenderOptions options;
    options.scene = path.string();
    return buildRenderScene(options, 1.0f);
  };
  const RenderScene chosen =
      build("chosen.json", R"(, "toon": {"mtoon": false, "shade": {"enabled": false}},
                              "outline": {"enabled": false})");
  EXPECT_FALSE(chosen.toon.mtoon);
  EXPECT_FALSE(chosen.toon.shade.enabled);
  EXPECT_FALSE(chosen.outline.enabled);
  const RenderScene unsaid = build("unsaid.json", R"(, "toon": {"band_antialiasing": true})");
  EXPECT_TRUE(unsaid.toon.mtoon);
  EXPECT_TRUE(unsaid.toon.shade.enabled);
  EXPECT_TRUE(unsaid.toon.bandAntialiasing);
  EXPECT_TRUE(unsaid.outline.enabled);
  EXPECT_EQ(unsaid.outline.mode, OutlineMode::Hull);
  std::filesystem::remove_all(folder);
}

// glTF emission: emissiveFactor times KHR_materials_emissive_strength, negative parts and
// non-finite products dropped; absent: none.
TEST(GltfMaterials, EmissionIsTheFactorTimesItsStrength) {
  tinygltf::Material plain;
  EXPECT_EQ(gltf::mapMaterial(plain).emissive, glm::vec3(0.0f));
  tinygltf::Material glowing;
  glowing.emissiveFactor = {1.0, 0.5, -0.25};
  EXPECT_EQ(gltf::mapMaterial(glowing).emissive, glm::vec3(1.0f, 0.5f, 0.0f));
  tinygltf::Value::Object strength;
  strength["emissiveStrength"] = tinygltf::Value(4.0);
  glowing.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
  EXPECT_EQ(gltf::mapMaterial(glowing).emissive, glm::vec3(4.0f, 2.0f, 0.0f));
}

TEST(GltfMaterials, KhrMaterialsUnlitMakesAnUnlitMaterial) {
  tinygltf::Material lit;
  EXPECT_FALSE(gltf::mapMaterial(lit).unlit);
  tinygltf::Material unlit;
  unlit.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
  EXPECT_TRUE(gltf::mapMaterial(unlit).unlit);
}

}  // namespace
}  // namespace celvk
