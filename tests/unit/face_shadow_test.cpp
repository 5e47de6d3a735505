// SDF face shadows on the CPU: the rule's threshold and verdict (scene/face_shadow.h), the
// head's axes as its node moves, the VRM head's defaults, and a scene file's "face_shadow":
// every key, each error with its key path, and a saved file that reads back the same.
#include "engine/scene/face_shadow.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "engine/io/image_file.h"
#include "engine/io/model_file.h"
#include "engine/io/scene_face_shadow.h"
#include "engine/io/scene_file.h"
#include "engine/io/scene_writer.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::ScratchDir;
using test_support::testDataDir;

constexpr glm::vec3 kForward{0.0f, 0.0f, 1.0f}, kRight{1.0f, 0.0f, 0.0f};

glm::vec3 towards(float degrees) {
  const float a = glm::radians(degrees);
  return {std::sin(a), 0.0f, std::cos(a)};
}

TEST(FaceShadow, TheThresholdRunsFromTheFrontToTheBackAndMirrorsOnTheLeft) {
  EXPECT_FLOAT_EQ(faceShadowThreshold(kForward, kRight, towards(0.0f)).t, 0.0f);
  EXPECT_NEAR(faceShadowThreshold(kForward, kRight, towards(90.0f)).t, 0.5f, 1e-6f);
  EXPECT_NEAR(faceShadowThreshold(kForward, kRight, towards(180.0f)).t, 1.0f, 1e-6f);
  EXPECT_NEAR(faceShadowThreshold(kForward, kRight, towards(60.0f)).t, 0.25f, 1e-6f);
  EXPECT_FALSE(faceShadowThreshold(kForward, kRight, towards(60.0f)).mirrored);
  EXPECT_TRUE(faceShadowThreshold(kForward, kRight, towards(-60.0f)).mirrored);
  EXPECT_NEAR(faceShadowThreshold(kForward, kRight, towards(-60.0f)).t, 0.25f, 1e-6f);
  // Out of the plane of F and R the light is projected into it: height does not matter.
  const glm::vec3 raised = glm::normalize(towards(60.0f) + glm::vec3(0.0f, 3.0f, 0.0f));
  EXPECT_NEAR(faceShadowThreshold(kForward, kRight, raised).t, 0.25f, 1e-5f);
  // Straight above (projection shorter than 1e-4): F.L = R.L = 0, so t = 1/2, read as is.
  const FaceShadowThreshold above = faceShadowThreshold(kForward, kRight, {0.0f, 1.0f, 0.0f});
  EXPECT_FLOAT_EQ(above.t, 0.5f);
  EXPECT_FALSE(above.mirrored);
}

TEST(FaceShadow, TheVerdictIsAStepOrARampOfTheSoftnessWidth) {
  EXPECT_EQ(faceShadowLit(0.5f, 0.5f, 0.0f), 1.0f);  // sdf >= t is lit
  EXPECT_EQ(faceShadowLit(0.49f, 0.5f, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(faceShadowLit(0.5f, 0.5f, 0.2f), 0.5f);
  EXPECT_FLOAT_EQ(faceShadowLit(0.55f, 0.5f, 0.2f), 0.75f);
  EXPECT_EQ(faceShadowLit(0.61f, 0.5f, 0.2f), 1.0f);
  EXPECT_EQ(faceShadowLit(0.39f, 0.5f, 0.2f), 0.0f);
}

TEST(FaceShadow, AxesProblemsNameTheAxis) {
  EXPECT_EQ(faceShadowAxesProblem(kForward, kRight).problem, "");
  EXPECT_EQ(faceShadowAxesProblem(glm::vec3(0.0f), kRight).axis, "forward");
  EXPECT_EQ(faceShadowAxesProblem(kForward, glm::vec3(0.0f)).problem, "is zero");
  EXPECT_EQ(faceShadowAxesProblem(kForward, -2.0f * kForward).problem, "is parallel to forward");
  EXPECT_EQ(faceShadowAxesProblem(kForward, glm::vec3(NAN)).problem, "is not finite");
}

Scene sceneOf(const std::filesystem::path& file) {
  Scene scene;
  addModel(scene, loadModelFile(file), glm::mat4(1.0f));
  return scene;
}

// nodes.gltf's "parent" is turned 90 degrees about Z and scaled by 2: the axes turn with it,
// stay unit, and R is made orthogonal to F.
TEST(FaceShadow, AxesFollowTheNodeUnitAndOrthogonal) {
  Scene scene = sceneOf(testDataDir() / "gltf" / "nodes.gltf");
  ASSERT_EQ(scene.models[0].nodes.size(), 3u);
  EXPECT_EQ(scene.models[0].nodes[0].name, "parent");
  FaceShadow shadow = defaultFaceShadow(scene, 0);
  EXPECT_FALSE(shadow.node);  // no VRM head: the model's root
  shadow.node = 0;
  shadow.forward = {1.0f, 0.0f, 0.0f};
  shadow.right = {1.0f, 1.0f, 0.0f};  // not orthogonal to forward
  const auto [forward, right] = faceShadowAxes(scene, shadow);
  EXPECT_NEAR(glm::distance(forward, glm::vec3(0.0f, 1.0f, 0.0f)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(right, glm::vec3(-1.0f, 0.0f, 0.0f)), 0.0f, 1e-5f);
  // The default axes at a node are the model's +Z and -X, whatever the node's rotation.
  useFaceShadowNode(scene, shadow, 0);
  const auto [defaultForward, defaultRight] = faceShadowAxes(scene, shadow);
  EXPECT_NEAR(glm::distance(defaultForward, glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(defaultRight, glm::vec3(-1.0f, 0.0f, 0.0f)), 0.0f, 1e-5f);
}

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A map of width 4 in the scratch folder.
std::filesystem::path writeMap(const ScratchDir& dir) {
  RgbaImage map{4, 1, std::vector<std::uint8_t>(16, 255)};
  const std::filesystem::path file = dir.path() / "face.png";
  writePng(file, map);
  return file;
}

// A VRM 1.0 humanoid's head is the default node (the humanBones "head" of VRMC_vrm).
TEST(FaceShadow, TheVrmHeadIsTheDefaultNode) {
  const ScratchDir dir;
  std::string text = fileText(testDataDir() / "gltf" / "nodes.gltf");
  text.insert(
      text.find('{') + 1,
      R"("extensions": {"VRMC_vrm": {"humanoid": {"humanBones": {"head": {"node": 1}}}}},)");
  Scene scene = sceneOf(dir.write("avatar.gltf", text));
  EXPECT_EQ(scene.models[0].headNode, 1u);
  EXPECT_EQ(defaultFaceShadow(scene, 0).node, 1u);
  // "node": null is the model's root even so, and a saved file says it again.
  writeMap(dir);
  const std::string json = R"({"models": [{"source": "avatar.gltf", "face_shadow": )"
                           R"({"texture": "face.png", "node": null}}]})";
  const SceneDescription read = parseSceneJson(json, dir.path(), "test.json");
  EXPECT_FALSE(read.scene.faceShadows.at(0).node);
  const SceneDescription again = parseSceneJson(
      sceneFileJson({.models = read.models, .lights = read.scene.lights}, dir.path()), dir.path(),
      "saved.json");
  EXPECT_FALSE(again.scene.faceShadows.at(0).node);
  const SceneDescription head = parseSceneJson(
      R"({"models": [{"source": "avatar.gltf", "face_shadow": {"texture": "face.png"}}]})",
      dir.path(), "test.json");
  EXPECT_EQ(head.scene.faceShadows.at(0).node, 1u);
  // A malformed humanoid is no head, not a failure.
  text = fileText(testDataDir() / "gltf" / "nodes.gltf");
  text.insert(text.find('{') + 1, R"("extensions": {"VRMC_vrm": {"humanoid": [1, 2]}},)");
  EXPECT_FALSE(sceneOf(dir.write("odd.gltf", text)).models[0].headNode);
}

SceneDescription parseIn(const ScratchDir& dir, const std::string& faceShadow,
                         const std::string& source = "materials.gltf") {
  const std::string json = R"({"models": [{"source": ")" +
                           (testDataDir() / "gltf" / source).generic_string() +
                           R"(", "face_shadow": )" + faceShadow + "}]}";
  return parseSceneJson(json, dir.path(), "test.json");
}

TEST(FaceShadowSceneFile, KeysAreReadAndTheMapIsLinearAndClamped) {
  const ScratchDir dir;
  writeMap(dir);
  const SceneDescription read =
      parseIn(dir, R"({"texture": "face.png", "materials": ["specular", 0], "softness": 0.25,
              "forward": [0, 0, 2], "right": [-1, 0, 0]})");
  const Scene& scene = read.scene;
  ASSERT_EQ(scene.faceShadows.size(), 1u);
  const FaceShadow& face = scene.faceShadows[0];
  EXPECT_EQ(face.softness, 0.25f);
  EXPECT_EQ(face.forward, glm::vec3(0.0f, 0.0f, 2.0f));
  const Texture& map = scene.textures.at(std::size_t(face.texture));
  EXPECT_FALSE(map.srgb);
  EXPECT_EQ(map.wrapU, TextureWrap::ClampToEdge);
  // "specular" and material 0 are marked; the map is bound to all, for the overlay's choice.
  std::size_t marked = 0;
  for (const Material& material : scene.materials) {
    marked += material.faceShadow == 0;
    EXPECT_EQ(material.texture(MaterialTexture::FaceShadow).texture, face.texture);
  }
  EXPECT_EQ(marked, 2u);
  EXPECT_EQ(scene.materials[0].faceShadow, 0);
  EXPECT_FALSE(read.models[0].faceShadow->allMaterials);
}

TEST(FaceShadowSceneFile, ErrorsNameTheKey) {
  const ScratchDir dir;
  writeMap(dir);
  const std::string path = "test.json: models[0].face_shadow.";
  struct Case {
    std::string faceShadow;
    std::string message;
  };
  for (const Case& c : std::vector<Case>{
           {R"({"materials": [0]})", "texture: missing"},
           {R"({"texture": "nothere.png"})", "texture: "},
           {R"({"texture": "face.png", "materials": ["skin"]})",
            "materials[0]: no material \"skin\" in the model (\"rough\", \"mirror\", \"specular\", "
            "\"default\")"},
           {R"({"texture": "face.png", "materials": [0, 7]})",
            "materials[1]: the model has 4 materials, so no material 7"},
           {R"({"texture": "face.png", "materials": []})", "materials: expected a non-empty"},
           {R"({"texture": "face.png", "node": "neck"})", "node: no node \"neck\" in the model"},
           {R"({"texture": "face.png", "forward": [0, 0, 0]})", "forward: is zero"},
           {R"({"texture": "face.png", "right": [0, 0, -3]})", "right: is parallel to forward"},
           {R"({"texture": "face.png", "softness": 2})", "softness: "},
           {R"({"texture": "face.png", "colour": 1})", "colour: "},
       }) {
    const std::string message = errorOf([&] { parseIn(dir, c.faceShadow); });
    EXPECT_EQ(message.rfind(path + c.message, 0), 0u) << c.faceShadow << "\n" << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // Built-ins and OBJ files have no nodes.
  const std::string builtin = errorOf([&] {
    parseSceneJson(
        R"({"models": [{"source": "builtin:sphere", "face_shadow": {"texture": "face.png", "node": "x"}}]})",
        dir.path(), "test.json");
  });
  EXPECT_EQ(builtin.rfind(path + "node: the model has no nodes", 0), 0u) << builtin;
}

TEST(FaceShadowSceneFile, ASavedSceneReadsBackTheSameFaceShadow) {
  const ScratchDir dir;
  writeMap(dir);
  for (const std::string given :
       {R"({"texture": "face.png", "materials": ["specular", 1], "softness": 0.1,
            "forward": [0, 0.5, 1], "right": [-1, 0, 0.25]})",
        R"({"texture": "face.png"})"}) {
    const SceneDescription read = parseIn(dir, given);
    const SceneFileContents contents{.models = read.models, .lights = read.scene.lights};
    const std::string json = sceneFileJson(contents, dir.path());
    const SceneDescription again = parseSceneJson(json, dir.path(), "saved.json");
    ASSERT_EQ(again.scene.faceShadows.size(), 1u) << json;
    const FaceShadow &before = read.scene.faceShadows[0], &after = again.scene.faceShadows[0];
    EXPECT_EQ(after.materials, before.materials) << json;
    EXPECT_EQ(after.node, before.node);
    EXPECT_EQ(after.forward, before.forward);
    EXPECT_EQ(after.right, before.right);
    EXPECT_EQ(after.softness, before.softness);
    EXPECT_EQ(after.source, before.source);
    // The map is written relative to the scene's folder, as model files are.
    EXPECT_NE(json.find("\"texture\": \"face.png\""), std::string::npos) << json;
    EXPECT_EQ(again.models[0].faceShadow->allMaterials, read.models[0].faceShadow->allMaterials);
  }
}

// The flag's form: one map on every model, refused beyond MAX_FACE_SHADOWS models.
TEST(FaceShadowSceneFile, OneMapForEveryModel) {
  const ScratchDir dir;
  const std::filesystem::path map = writeMap(dir);
  Scene scene = sceneOf(testDataDir() / "gltf" / "materials.gltf");
  addModel(scene, loadModelFile(testDataDir() / "gltf" / "nodes.gltf"), glm::mat4(1.0f));
  addFaceShadowMaps(scene, map);
  ASSERT_EQ(scene.faceShadows.size(), 2u);
  EXPECT_EQ(scene.faceShadows[0].texture, scene.faceShadows[1].texture);  // read once
  for (const Material& material : scene.materials) EXPECT_GE(material.faceShadow, 0);
  EXPECT_NE(errorOf([&] { addFaceShadowMaps(scene, dir.path() / "none.png"); }).find("none.png"),
            std::string::npos);
  for (int i = 0; i < MAX_FACE_SHADOWS; ++i)
    addModel(scene, loadModelFile(testDataDir() / "gltf" / "nodes.gltf"), glm::mat4(1.0f));
  const std::string message = errorOf([&] { addFaceShadowMaps(scene, map); });
  EXPECT_NE(message.find("at most 4 face shadows"), std::string::npos) << message;
}

}  // namespace
}  // namespace celvk
