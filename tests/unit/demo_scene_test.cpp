// celvk-demo's "Save scene" (Ctrl+S, the overlay's button) without a window: what
// demoSceneContents takes from the controller after the user tuned it, and that the file
// written from it reads back as the scene tuned. Pure CPU.
#include "apps/demo/demo_scene.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "apps/demo/demo_controller.h"
#include "apps/demo/demo_options.h"
#include "engine/io/model_file.h"
#include "engine/io/scene_file.h"
#include "engine/io/scene_writer.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::ScratchDir;
using test_support::testDataDir;

constexpr float kAspect = 16.0f / 9.0f;

// A glTF with several materials (and textures), as a user would give it to --model.
const std::filesystem::path kMaterialsGltf = testDataDir() / "gltf" / "materials.gltf";

// celvk-demo started with `arguments`: the scene built from them and the controller the
// keys and the overlay change, as demo_app.cpp holds them.
struct Demo {
  explicit Demo(const std::vector<std::string>& arguments)
      : built(buildDemoScene(parseDemoOptions(arguments), kAspect)),
        controller(built.scene, built.state, kAspect, built.modelsFromFlags) {}
  SceneFileContents contents() const { return demoSceneContents(controller, built.sources); }
  DemoScene built;
  DemoController controller;
};

void expectSameLight(const Light& actual, const Light& expected) {
  EXPECT_EQ(actual.type, expected.type);
  EXPECT_EQ(actual.position, expected.position);
  EXPECT_EQ(actual.direction, expected.direction);
  EXPECT_EQ(actual.diffuse, expected.diffuse);
  EXPECT_EQ(actual.cutoffDegrees, expected.cutoffDegrees);
}

TEST(DemoScene, TheSavedContentsAreWhatTheDemoShows) {
  Demo demo({"--model", "builtin:knot", "--detail", "24"});
  DemoController& controller = demo.controller;
  Scene& scene = controller.editScene();
  ASSERT_EQ(scene.materials.size(), 1u);
  scene.materials[0].diffuse = {0.2f, 0.5f, 0.7f};
  scene.materials[0].shininess = 12.0f;
  scene.background = {0.3f, 0.1f, 0.05f};
  DemoState& state = controller.editState();
  state.levels = 7;
  state.outline.enabled = true;
  state.outline.mode = OutlineMode::Hull;
  state.outline.color = {0.1f, 0.0f, 0.2f};
  state.shadows.enabled = true;
  controller.onKey({Key::Left});  // the camera orbited
  controller.addLight();
  controller.setLightType(LightType::Spot);

  const SceneFileContents contents = demo.contents();
  ASSERT_EQ(contents.models.size(), 1u);
  const SavedModel& knot = contents.models[0];
  EXPECT_EQ(knot.source, "builtin:knot");
  EXPECT_EQ(knot.detail, 24u);
  EXPECT_FALSE(knot.replacesMaterials);
  ASSERT_EQ(knot.materials.size(), 1u);
  EXPECT_EQ(knot.materials[0].diffuse, glm::vec3(0.2f, 0.5f, 0.7f));
  EXPECT_EQ(knot.materials[0].shininess, 12.0f);

  ASSERT_EQ(contents.lights.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    expectSameLight(contents.lights[i], controller.scene().lights[i]);
  }
  EXPECT_EQ(contents.lights[1].type, LightType::Spot);
  EXPECT_EQ(contents.camera.eye, controller.scene().camera.eye);
  EXPECT_EQ(contents.camera.target, controller.scene().camera.target);
  EXPECT_EQ(contents.camera.nearPlane, controller.scene().camera.nearPlane);
  EXPECT_EQ(contents.background, glm::vec3(0.3f, 0.1f, 0.05f));

  EXPECT_EQ(contents.shading, Shading::Cel);
  EXPECT_EQ(contents.levels, 7u);
  EXPECT_TRUE(contents.outline.enabled);
  EXPECT_EQ(contents.outline.mode, OutlineMode::Hull);
  EXPECT_EQ(contents.outline.color, glm::vec3(0.1f, 0.0f, 0.2f));
  EXPECT_EQ(contents.toon, controller.state().toon);
  EXPECT_TRUE(contents.shadows.enabled);
  EXPECT_NE(contents.description.find("knot"), std::string::npos) << contents.description;
}

// With the lighting off the demo draws the unlit colour whatever the pipeline: the file
// says flat, so that celvk-render --scene draws the same picture.
TEST(DemoScene, LightingOffSavesTheFlatPipeline) {
  Demo demo({"--model", "builtin:knot", "--pipeline", "phong"});
  EXPECT_EQ(demo.contents().shading, Shading::Phong);
  demo.controller.onKey({letterKey('L')});
  EXPECT_EQ(demo.contents().shading, Shading::Flat);
  EXPECT_EQ(demo.controller.state().shading, Shading::Phong) << "the demo's own choice stays";
}

// A file's materials are saved each as tuned, from the shown model's own range of the
// scene's materials (the knot's one comes first).
TEST(DemoScene, EachOfAFilesMaterialsIsSavedAsTuned) {
  Demo demo({"--model", "builtin:knot", "--model", kMaterialsGltf.string()});
  DemoController& controller = demo.controller;
  controller.showModel(1);
  const std::vector<Material> file = loadModelFile(kMaterialsGltf).materials;
  ASSERT_GE(file.size(), 3u);
  const Model& shown = controller.scene().models[1];
  ASSERT_EQ(shown.materialCount, file.size());
  ASSERT_EQ(shown.firstMaterial, 1u);
  controller.editScene().materials[shown.firstMaterial + 2].diffuse = {0.25f, 0.5f, 0.125f};

  const SceneFileContents contents = demo.contents();
  ASSERT_EQ(contents.models.size(), 1u);
  const SavedModel& saved = contents.models[0];
  EXPECT_EQ(saved.source, std::filesystem::absolute(kMaterialsGltf).lexically_normal());
  EXPECT_EQ(saved.detail, 0u) << "a file has no detail";
  EXPECT_FALSE(saved.replacesMaterials);
  ASSERT_EQ(saved.materials.size(), file.size());
  EXPECT_EQ(saved.materials[0].name, file[0].name);
  EXPECT_EQ(saved.materials[0].diffuse, file[0].diffuse);
  EXPECT_EQ(saved.materials[1].diffuse, file[1].diffuse);
  EXPECT_EQ(saved.materials[2].name, file[2].name);
  EXPECT_EQ(saved.materials[2].diffuse, glm::vec3(0.25f, 0.5f, 0.125f));
  EXPECT_EQ(saved.materials[2].textures, file[2].textures) << "the textures stay";
}

// The file written from the contents reads back as the scene tuned: the materials, M, the
// outline and the camera.
TEST(DemoScene, ASavedSceneReadsBackAsTuned) {
  ScratchDir scratch;
  Demo demo({"--model", "builtin:knot"});
  DemoController& controller = demo.controller;
  controller.editScene().materials[0].diffuse = {0.2f, 0.5f, 0.7f};
  controller.editState().levels = 3;
  controller.editState().outline.enabled = true;
  controller.editState().outline.widthPixels = 3.5f;
  controller.onKey({Key::Up});
  controller.onKey({Key::PageUp});

  const std::string json = sceneFileJson(demo.contents(), scratch.path());
  const SceneDescription read = parseSceneJson(json, scratch.path(), "x");
  SCOPED_TRACE(json);
  ASSERT_EQ(read.models.size(), 1u);
  EXPECT_EQ(read.models[0].source, "builtin:knot");
  ASSERT_EQ(read.models[0].materials.size(), 1u);
  EXPECT_EQ(read.models[0].materials[0].diffuse, glm::vec3(0.2f, 0.5f, 0.7f));
  ASSERT_EQ(read.scene.materials.size(), 1u);
  EXPECT_EQ(read.scene.materials[0].diffuse, glm::vec3(0.2f, 0.5f, 0.7f));
  EXPECT_EQ(read.levels, std::optional<std::uint32_t>(3));
  ASSERT_TRUE(read.outline);
  EXPECT_TRUE(read.outline->enabled);
  EXPECT_EQ(read.outline->widthPixels, 3.5f);
  EXPECT_FALSE(read.framed) << "the camera as the user left it, not framed again";
  EXPECT_EQ(read.scene.camera.eye, controller.scene().camera.eye);
  EXPECT_EQ(read.scene.camera.target, controller.scene().camera.target);
  EXPECT_EQ(read.shading, std::optional<Shading>(Shading::Cel));
}

// The same for a glTF's tuned material: written as "materials", it replaces that one's
// values and keeps the textures.
TEST(DemoScene, AFilesTunedMaterialReadsBackWithItsTextures) {
  ScratchDir scratch;
  Demo demo({"--model", kMaterialsGltf.string()});
  demo.controller.editScene().materials[1].diffuse = {0.75f, 0.5f, 0.25f};
  const std::string json = sceneFileJson(demo.contents(), scratch.path());
  const SceneDescription read = parseSceneJson(json, scratch.path(), "x");
  SCOPED_TRACE(json);
  const std::vector<Material> file = loadModelFile(kMaterialsGltf).materials;
  ASSERT_EQ(read.scene.materials.size(), file.size());
  EXPECT_EQ(read.scene.materials[0].diffuse, file[0].diffuse);
  EXPECT_EQ(read.scene.materials[1].diffuse, glm::vec3(0.75f, 0.5f, 0.25f));
  EXPECT_EQ(read.scene.materials[1].textures, file[1].textures);
  EXPECT_FALSE(read.scene.textures.empty());
}

// The demo shows one model at a time; the file holds that one alone.
TEST(DemoScene, OnlyTheShownModelIsSaved) {
  ScratchDir scratch;
  Demo demo({"--model", "builtin:knot", "--model", "builtin:sphere"});
  demo.controller.showModel(1);
  demo.controller.editScene().materials[1].diffuse = {0.1f, 0.9f, 0.3f};
  const SceneFileContents contents = demo.contents();
  ASSERT_EQ(contents.models.size(), 1u);
  EXPECT_EQ(contents.models[0].source, "builtin:sphere");
  ASSERT_EQ(contents.models[0].materials.size(), 1u);
  EXPECT_EQ(contents.models[0].materials[0].diffuse, glm::vec3(0.1f, 0.9f, 0.3f));
  EXPECT_NE(contents.description.find("sphere"), std::string::npos) << contents.description;

  const SceneDescription read =
      parseSceneJson(sceneFileJson(contents, scratch.path()), scratch.path(), "x");
  ASSERT_EQ(read.models.size(), 1u);
  EXPECT_EQ(read.models[0].source, "builtin:sphere");
  EXPECT_EQ(read.scene.camera.eye, demo.controller.scene().camera.eye);
}

// A --scene file is shown as one model made of all of the file's: they are all saved, each
// where the file placed it, with its "material" as tuned.
TEST(DemoScene, ASceneFilesModelsAreAllSavedWithTheirPlacement) {
  const std::filesystem::path file = test_support::scenesDir() / "outlined-pair.json";
  Demo demo({"--scene", file.string()});
  const SceneDescription original = loadSceneFile(file);
  ASSERT_EQ(original.models.size(), 2u);
  ASSERT_EQ(demo.controller.scene().materials.size(), 2u);
  demo.controller.editScene().materials[1].diffuse = {0.5f, 0.25f, 1.0f};
  const SceneFileContents contents = demo.contents();
  ASSERT_EQ(contents.models.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(contents.models[i].source, original.models[i].source);
    EXPECT_EQ(contents.models[i].transform, original.models[i].transform);
    EXPECT_TRUE(contents.models[i].replacesMaterials) << "the file's \"material\"";
    ASSERT_EQ(contents.models[i].materials.size(), 1u);
  }
  EXPECT_EQ(contents.models[0].materials[0].diffuse, original.scene.materials[0].diffuse);
  EXPECT_EQ(contents.models[1].materials[0].diffuse, glm::vec3(0.5f, 0.25f, 1.0f));
}

// A scene file's turntable survives the demo's Save scene (the live view does not turn).
TEST(DemoScene, ASceneFilesTurntableIsSavedAgain) {
  ScratchDir scratch;
  const std::filesystem::path file = scratch.path() / "turn.json";
  std::ofstream(file) << R"({"models": [{"source": "builtin:cube"}], "camera": {"turntable": 3}})";
  Demo demo({"--scene", file.string()});
  EXPECT_EQ(demo.contents().turntable, 3.0f);
  EXPECT_FALSE(Demo({"--model", "builtin:cube"}).contents().turntable);
}

}  // namespace
}  // namespace celvk
