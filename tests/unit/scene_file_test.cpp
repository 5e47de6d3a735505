// Scene files: every error kind with its exact key path, the defaults, transforms, the
// material override, relative model paths, auto framing, and the example scenes in scenes/.
// Pure CPU: the scenes are parsed into a Scene, never rendered here.
#include "engine/io/scene_file.h"

#include <gtest/gtest.h>

#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/io/model_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::ScratchDir;
using test_support::testDataDir;

const std::string kCube = R"({"source": "builtin:cube"})";

SceneDescription parse(const std::string& json) {
  return parseSceneJson(json, testDataDir() / "obj", "test.json");
}

std::string errorIn(const std::string& json) {
  return errorOf([&] { parse(json); });
}

std::string withModel(const std::string& rest) {
  return R"({"models": [)" + kCube + "]" + rest + "}";
}

glm::vec3 apply(const glm::mat4& matrix, const glm::vec3& point) {
  return glm::vec3(matrix * glm::vec4(point, 1.0f));
}

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

// Every vertex of every object projects inside the camera's view and depth range.
void expectEverythingInView(const Scene& scene) {
  const glm::mat4 viewProjection = scene.camera.projection(1.0f) * scene.camera.view();
  for (const SceneObject& object : scene.objects)
    for (const Vertex& vertex : scene.meshes[object.mesh].vertices) {
      const glm::vec4 clip = viewProjection * object.transform * glm::vec4(vertex.position, 1.0f);
      ASSERT_GT(clip.w, 0.0f);
      ASSERT_LE(std::abs(clip.x), clip.w);
      ASSERT_LE(std::abs(clip.y), clip.w);
      ASSERT_GE(clip.z, 0.0f);
      ASSERT_LE(clip.z, clip.w);
    }
}

// The camera's "turntable": seconds a turn for celvk-render's --turntable; a positive
// number, or one line naming the key.
TEST(SceneFile, CameraTurntable) {
  EXPECT_FALSE(parse(withModel("")).turntable);
  EXPECT_EQ(parse(withModel(R"(, "camera": {"turntable": 8})")).turntable, 8.0f);
  EXPECT_EQ(parse(withModel(R"(, "camera": {"frame": true, "turntable": 2.5})")).turntable, 2.5f);
  for (const char* bad : {"0", "-1", "\"slow\"", "1e9"}) {
    const std::string message =
        errorIn(withModel(std::string(R"(, "camera": {"turntable": )") + bad + "}"));
    EXPECT_EQ(message.rfind("test.json: camera.turntable: ", 0), 0u) << message;
  }
}

TEST(SceneFile, MinimalSceneTakesTheDefaults) {
  const SceneDescription description = parse(withModel(""));
  const Scene& scene = description.scene;
  ASSERT_EQ(scene.models.size(), 1u);
  EXPECT_EQ(scene.models[0].name, "cube");
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].diffuse, defaultMaterial().diffuse);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].position, Light{}.position);
  EXPECT_FALSE(description.shading);
  EXPECT_FALSE(description.levels);
  EXPECT_TRUE(description.warnings.empty());
  expectEverythingInView(scene);
}

TEST(SceneFile, ToonOptionsAreRead) {
  EXPECT_FALSE(parse(withModel("")).toon);
  const SceneDescription description =
      parse(withModel(R"(, "pipeline": "cel-pixel", "toon": {"band_antialiasing": true})"));
  EXPECT_EQ(description.shading, Shading::CelPixel);
  ASSERT_TRUE(description.toon);
  EXPECT_TRUE(description.toon->bandAntialiasing);
  EXPECT_FALSE(description.toon->specular.enabled);
  const SceneDescription highlights = parse(withModel(R"(, "toon": {
      "specular": {"size": 12, "softness": 3, "color": [1, 0.9, 0.8]},
      "rim": {"enabled": false, "width": 0.25, "color": [0, 0, 1]}})"));
  ASSERT_TRUE(highlights.toon);
  EXPECT_TRUE(highlights.toon->specular.enabled);
  EXPECT_EQ(highlights.toon->specular.sizeDegrees, 12.0f);
  EXPECT_EQ(highlights.toon->specular.softnessDegrees, 3.0f);
  EXPECT_EQ(highlights.toon->specular.color, glm::vec3(1, 0.9f, 0.8f));
  EXPECT_FALSE(highlights.toon->rim.enabled);
  EXPECT_EQ(highlights.toon->rim.width, 0.25f);
  EXPECT_EQ(highlights.toon->rim.color, glm::vec3(0, 0, 1));
  EXPECT_EQ(parse(withModel(R"(, "toon": {"debug_view": "n-dot-l"})")).toon->debugView,
            DebugView::NDotL);
}

TEST(SceneFile, SettingsLightsAndCameraAreRead) {
  const SceneDescription description = parse(withModel(R"(,
    "pipeline": "cel-vertex", "levels": 6, "background": [0.1, 0.2, 0.3],
    "lights": [{"type": "spot", "position": [1, 2, 3], "direction": [0, -1, 0], "cutoff": 20,
                "exponent": 2, "ambient": [0.1, 0.1, 0.1], "diffuse": [2, 1, 0.5],
                "specular": [0, 0, 0]}, {}],
    "camera": {"eye": [0, 0, 9], "target": [0, 1, 0], "up": [1, 0, 0], "fov": 30, "near": 0.5,
               "far": 50})"));
  EXPECT_EQ(description.shading, Shading::CelVertex);
  EXPECT_EQ(description.levels, 6u);
  const Scene& scene = description.scene;
  EXPECT_EQ(scene.background, glm::vec3(0.1f, 0.2f, 0.3f));
  ASSERT_EQ(scene.lights.size(), 2u);
  const Light& spot = scene.lights[0];
  EXPECT_EQ(spot.type, LightType::Spot);
  EXPECT_EQ(spot.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(spot.direction, glm::vec3(0, -1, 0));
  EXPECT_EQ(spot.cutoffDegrees, 20.0f);
  EXPECT_EQ(spot.exponent, 2.0f);
  EXPECT_EQ(spot.diffuse, glm::vec3(2, 1, 0.5f));
  EXPECT_EQ(spot.specular, glm::vec3(0.0f));
  EXPECT_EQ(scene.lights[1].type, LightType::Point);
  const Camera& camera = scene.camera;  // as given: no "frame"
  EXPECT_EQ(camera.eye, glm::vec3(0, 0, 9));
  EXPECT_EQ(camera.target, glm::vec3(0, 1, 0));
  EXPECT_EQ(camera.up, glm::vec3(1, 0, 0));
  EXPECT_EQ(camera.verticalFovDegrees, 30.0f);
  EXPECT_EQ(camera.nearPlane, 0.5f);
  EXPECT_EQ(camera.farPlane, 50.0f);
}

TEST(SceneFile, TransformsScaleThenRotateXYZThenTranslate) {
  const SceneDescription description = parse(R"({"models": [
    {"source": "builtin:cube", "transform": {"translate": [1, 2, 3], "rotate": [0, 0, 90], "scale": 2}},
    {"source": "builtin:cube", "transform": {"rotate": [90, 90, 0]}},
    {"source": "builtin:cube", "transform": {"scale": [1, 2, 3]}},
    {"source": "builtin:cube", "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1]}}]})");
  const std::vector<SceneObject>& objects = description.scene.objects;
  ASSERT_EQ(objects.size(), 4u);
  expectVec3Near(apply(objects[0].transform, {1, 0, 0}), {1, 4, 3});
  // About X first: (0, 1, 0) -> (0, 0, 1) -> about Y -> (1, 0, 0). Y first would give (0, 0, 1).
  expectVec3Near(apply(objects[1].transform, {0, 1, 0}), {1, 0, 0});
  expectVec3Near(apply(objects[2].transform, {1, 1, 1}), {1, 2, 3});
  expectVec3Near(apply(objects[3].transform, {0, 0, 0}), {4, 5, 6});  // column-major
}

TEST(SceneFile, MaterialOverrideReplacesTheModelsMaterialsMissingFieldsFromTheDefault) {
  const SceneDescription description = parse(R"({"models": [
    {"source": "materials.obj", "material": {"diffuse": [0.1, 0.2, 0.3], "alpha": 0.5}}]})");
  const Scene& scene = description.scene;
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& material = scene.materials[0];
  EXPECT_EQ(material.diffuse, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(material.alpha, 0.5f);
  EXPECT_EQ(material.ambient, defaultMaterial().ambient);
  EXPECT_EQ(material.specular, defaultMaterial().specular);
  EXPECT_EQ(material.shininess, defaultMaterial().shininess);
  for (const Vertex& vertex : scene.meshes[0].vertices) EXPECT_EQ(vertex.material, 0u);
}

TEST(SceneFile, ModelPathsAreRelativeToTheSceneFilesFolder) {
  // Through parseSceneJson's base folder.
  const SceneDescription fromBase =
      parseSceneJson(R"({"models": [{"source": "obj/quad.obj"}]})", testDataDir(), "x.json");
  ASSERT_EQ(fromBase.scene.meshes.size(), 1u);
  EXPECT_EQ(fromBase.scene.models[0].name, "quad");

  // Through a file in another folder than the working directory, plus an absolute path.
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "scenes" / "models");
  std::filesystem::copy_file(testDataDir() / "obj" / "quad.obj",
                             dir.path() / "scenes" / "models" / "beside.obj");
  const std::string absolute = (testDataDir() / "obj" / "hexagon.obj").string();
  const std::filesystem::path file = dir.write(
      "scenes/scene.json",
      R"({"models": [{"source": "models/beside.obj"}, {"source": ")" + absolute + R"("}]})");
  const SceneDescription loaded = loadSceneFile(file);
  ASSERT_EQ(loaded.scene.models.size(), 2u);
  EXPECT_EQ(loaded.scene.models[0].name, "beside");
  EXPECT_EQ(loaded.scene.models[1].name, "hexagon");
}

TEST(SceneFile, LoaderWarningsAreKeptWithTheirKeyPath) {
  const SceneDescription description = parse(R"({"models": [{"source": "missing_mtl.obj"}]})");
  ASSERT_EQ(description.warnings.size(), 1u);
  EXPECT_EQ(description.warnings[0].rfind("test.json: models[0].source: ", 0), 0u);
  EXPECT_NE(description.warnings[0].find("nowhere.mtl"), std::string::npos);
}

TEST(SceneFile, AutoFramingPutsAllModelsInsideTheViewKeepingTheDirection) {
  const SceneDescription description = parse(R"({"models": [
    {"source": "builtin:cube", "transform": {"translate": [-10, 0, 0]}},
    {"source": "builtin:sphere", "transform": {"translate": [10, 3, -4], "scale": 2}}],
    "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 30, "frame": true}})");
  const Camera& camera = description.scene.camera;
  expectVec3Near(glm::normalize(camera.eye - camera.target), {0, 0, 1});
  EXPECT_GT(glm::length(camera.eye - camera.target), 20.0f);
  expectEverythingInView(description.scene);

  // Without a camera: the default direction, framed.
  const SceneDescription defaults = parse(R"({"models": [
    {"source": "builtin:knot", "transform": {"translate": [0, 50, 0], "scale": 10}}]})");
  expectEverythingInView(defaults.scene);
}

TEST(SceneFile, ExampleScenesLoad) {
  struct Example {
    const char* file;
    std::size_t models;
    std::size_t lights;
  };
  for (const Example& example :
       {Example{"paper-results.json", 1, 1}, Example{"several-lights.json", 2, 4},
        Example{"spot-light.json", 2, 1}, Example{"shadows.json", 2, 1}}) {
    SCOPED_TRACE(example.file);
    const SceneDescription description = loadSceneFile(test_support::scenesDir() / example.file);
    EXPECT_TRUE(description.warnings.empty());
    EXPECT_EQ(description.scene.models.size(), example.models);
    EXPECT_EQ(description.scene.lights.size(), example.lights);
    EXPECT_EQ(description.shading, Shading::Cel);
    EXPECT_EQ(description.levels, 4u);
    expectEverythingInView(description.scene);
  }
  const SceneDescription spot = loadSceneFile(test_support::scenesDir() / "spot-light.json");
  EXPECT_EQ(spot.scene.lights[0].type, LightType::Spot);
  EXPECT_FALSE(spot.shadows);
  const SceneDescription sun = loadSceneFile(test_support::scenesDir() / "shadows.json");
  EXPECT_EQ(sun.scene.lights[0].type, LightType::Directional);
  EXPECT_TRUE(sun.scene.lights[0].castShadows);
  EXPECT_LT(sun.scene.lights[0].direction.y, 0.0f) << "the sun shines down";
  ASSERT_TRUE(sun.shadows);
  EXPECT_TRUE(sun.shadows->enabled);
}

TEST(SceneFile, DirectionalLightsAndCastShadowsAreRead) {
  const SceneDescription description = parse(withModel(R"(,
    "lights": [{"type": "directional", "direction": [1, -2, 0.5], "diffuse": [1, 0.9, 0.8],
                "cast_shadows": false},
               {"type": "spot", "cast_shadows": true}, {"type": "point"}, {}])"));
  const std::vector<Light>& lights = description.scene.lights;
  ASSERT_EQ(lights.size(), 4u);
  EXPECT_EQ(lights[0].type, LightType::Directional);
  EXPECT_EQ(lights[0].direction, glm::vec3(1, -2, 0.5f));  // as given: normalized on upload
  EXPECT_EQ(lights[0].diffuse, glm::vec3(1, 0.9f, 0.8f));
  EXPECT_FALSE(lights[0].castShadows);
  EXPECT_EQ(lights[1].type, LightType::Spot);
  EXPECT_TRUE(lights[1].castShadows);
  EXPECT_EQ(lights[2].type, LightType::Point);
  EXPECT_TRUE(lights[3].castShadows) << "lights cast shadows unless they say otherwise";
  EXPECT_FALSE(description.shadows) << "lights alone do not turn shadows on";
}

TEST(SceneFile, ShadowSettingsAreRead) {
  EXPECT_FALSE(parse(withModel("")).shadows);
  const SceneDescription full = parse(withModel(
      R"(, "shadows": {"enabled": true, "resolution": 1024, "bias": 0.5, "slope_bias": 2,
                       "pcf": 5})"));
  ASSERT_TRUE(full.shadows);
  EXPECT_EQ(*full.shadows,
            (ShadowSettings{
                .enabled = true, .resolution = 1024, .bias = 0.5f, .slopeBias = 2.0f, .pcf = 5}));
  // An object turns shadows on, as "outline" does; the keys left out keep their defaults.
  const SceneDescription empty = parse(withModel(R"(, "shadows": {})"));
  ASSERT_TRUE(empty.shadows);
  ShadowSettings on;
  on.enabled = true;
  EXPECT_EQ(*empty.shadows, on);
  const SceneDescription off = parse(withModel(R"(, "shadows": {"enabled": false, "pcf": 3})"));
  ASSERT_TRUE(off.shadows);
  EXPECT_FALSE(off.shadows->enabled);
  EXPECT_EQ(off.shadows->pcf, 3u);
  // The range ends and zero biases.
  const SceneDescription ends = parse(
      withModel(R"(, "shadows": {"resolution": 16, "bias": 0, "slope_bias": 0, "pcf": 3.0})"));
  EXPECT_EQ(ends.shadows->resolution, kMinShadowResolution);
  EXPECT_EQ(ends.shadows->bias, 0.0f);
  EXPECT_EQ(ends.shadows->slopeBias, 0.0f);
  EXPECT_EQ(ends.shadows->pcf, 3u);
  EXPECT_EQ(parse(withModel(R"(, "shadows": {"resolution": 8192})")).shadows->resolution,
            kMaxShadowResolution);
}

TEST(SceneFile, ErrorsNameTheKeyPath) {
  struct Case {
    std::string json, message;
  };
  const std::string cube = kCube;
  const Case cases[] = {
      {R"({"models": [)" + cube +
           R"(, {"source": "builtin:cube", "transform": {"scale": "big"}}]})",
       "models[1].transform.scale: expected a number or an array of 3 numbers"},
      {withModel(R"(, "lights": [{"type": "area"}])"),
       "lights[0].type: unknown light type 'area' (expected point, spot or directional)"},
      {withModel(R"(, "lights": [{"type": "ar\nea"}])"),
       "lights[0].type: unknown light type 'ar\\x0Aea' (expected point, spot or directional)"},
      {withModel(R"(, "outline": {"width": 20})"), "outline.width: "},
      {withModel(R"(, "outline": {"colour": [0, 0, 0]})"), "outline.colour: unknown key"},
      // A key holding a newline (JSON's \n) is shown escaped: the message stays one line.
      {withModel(R"(, "outline": {"col\nour": 1})"), "outline.col\\x0Aour: unknown key"},
      {withModel(R"(, "outline": {"mask": 1})"), "outline.mask: expected true or false"},
      {withModel(R"(, "toon": {"band_antialiasing": 1})"),
       "toon.band_antialiasing: expected true or false"},
      {withModel(R"(, "toon": {"band_aa": true})"), "toon.band_aa: unknown key"},
      {withModel(R"(, "outline": {"mode": "stencil"})"),
       "outline.mode: expected \"sobel\" or \"hull\""},
      {withModel(R"(, "outline": {"width_units": 1})"),
       "outline.width_units: expected \"pixels\" or \"world\""},
      {withModel(R"(, "outline": {"width_units": "world", "width": 0})"), "outline.width: "},
      {withModel(R"(, "outline": {"width": 0.05})"), "outline.width: "},
      {withModel(R"(, "toon": {"specular": {"size": 91}})"), "toon.specular.size: "},
      {withModel(R"(, "toon": {"specular": true})"), "toon.specular: expected an object"},
      {withModel(R"(, "toon": {"rim": {"width": -1}})"), "toon.rim.width: "},
      {withModel(R"(, "toon": {"debug_view": "uv"})"),
       "toon.debug_view: unknown view 'uv' (expected none, normals, n-dot-l, band, depth, "
       "shadow, face-shadow)"},
      {withModel(R"(, "toon": {"debug_view": 2})"), "toon.debug_view: expected a string"},
      {withModel(R"(, "toon": {"rim": {"colour": [1, 1, 1]}})"), "toon.rim.colour: unknown key"},
      {withModel(R"(, "sketch": {})"),
       "sketch: unknown key (expected one of description, models, lights, camera, background, "
       "pipeline, levels, outline, toon, shadows)"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"rotation": [0, 0, 0]}}]})",
       "models[0].transform.rotation: unknown key (expected one of translate, rotate, scale, "
       "matrix)"},
      {withModel(R"(, "lights": [{}, {"colour": [1, 1, 1]}])"), "lights[1].colour: unknown key"},
      {withModel(R"(, "camera": {"position": [0, 0, 1]})"), "camera.position: unknown key"},
      {R"({"models": [{"source": "builtin:cube", "material": {"color": [1, 0, 0]}}]})",
       "models[0].material.color: unknown key"},
      {withModel(R"(, "levels": "four")"), "levels: expected a whole number from 1 to 255"},
      {withModel(R"(, "levels": 0)"), "levels: expected a whole number from 1 to 255"},
      {withModel(R"(, "levels": 256)"), "levels: expected a whole number from 1 to 255"},
      {withModel(R"(, "levels": 2.5)"), "levels: expected a whole number from 1 to 255"},
      {withModel(R"(, "background": [0, 0])"), "background: expected an array of 3 numbers"},
      {withModel(R"(, "background": [0, 0, 2])"),
       "background: colour components must be from 0 to 1"},
      {withModel(R"(, "pipeline": "toon")"),
       "pipeline: unknown pipeline 'toon' (expected flat, gouraud, phong, cel, cel-vertex, "
       "cel-pixel)"},
      {withModel(R"(, "pipeline": 3)"), "pipeline: expected a string"},
      {withModel(R"(, "lights": [])"), "lights: expected an array of 1 to 8 lights, got 0"},
      {withModel(R"(, "lights": [{},{},{},{},{},{},{},{},{}])"),
       "lights: expected an array of 1 to 8 lights, got 9"},
      {withModel(R"(, "lights": {"type": "point"})"), "lights: expected an array of 1 to 8 lights"},
      {withModel(R"(, "lights": [{"cutoff": 10}])"), "lights[0].cutoff: only spot lights"},
      {withModel(R"(, "lights": [{"type": "spot", "cutoff": 95}])"),
       "lights[0].cutoff: expected a number from 0 to 90"},
      {withModel(R"(, "lights": [{"type": "spot", "exponent": -1}])"),
       "lights[0].exponent: expected a number >= 0"},
      {withModel(R"(, "lights": [{"type": "spot", "direction": [0, 0, 0]}])"),
       "lights[0].direction: must not be the zero vector"},
      {withModel(R"(, "lights": [{"diffuse": [1, -1, 1]}])"),
       "lights[0].diffuse: colour components must be >= 0"},
      {withModel(R"(, "lights": [{"position": [1, 2, true]}])"),
       "lights[0].position: expected an array of 3 numbers"},
      {withModel(R"(, "camera": {"near": 1, "frame": true})"),
       "camera.near: not allowed with \"frame\": true"},
      {withModel(R"(, "camera": {"near": 2, "far": 1})"), "camera.far: must be greater than near"},
      {withModel(R"(, "camera": {"near": 0})"), "camera.near: expected a number > 0"},
      {withModel(R"(, "camera": {"fov": 180})"), "camera.fov: expected a vertical field of view"},
      {withModel(R"(, "camera": {"eye": [1, 1, 1], "target": [1, 1, 1]})"),
       "camera.target: must differ from the eye"},
      {withModel(R"(, "camera": {"eye": [0, 5, 0], "frame": true})"),
       "camera.up: must not be zero or parallel"},
      {withModel(R"(, "camera": {"frame": "yes"})"), "camera.frame: expected true or false"},
      {"{}", "models: missing; a scene needs at least one model"},
      {R"({"models": []})", "models: expected an array of at least one model"},
      {R"({"models": [{"detail": 3}]})", "models[0].source: missing"},
      {R"({"models": [{"source": 7}]})", "models[0].source: expected a string"},
      {R"({"models": ["builtin:cube"]})", "models[0]: expected an object with keys source"},
      {R"({"models": [{"source": "builtin:teapot"}]})",
       "models[0].source: unknown built-in mesh 'teapot' (expected builtin:sphere, "
       "builtin:torus, builtin:cube, builtin:knot or a model file)"},
      {R"({"models": [{"source": "quad.obj", "detail": 4}]})",
       "models[0].detail: only built-in meshes have a detail"},
      {R"({"models": [{"source": "builtin:knot", "detail": 2000}]})",
       "models[0].detail: expected a whole number from 0 to 1024"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"scale": [1, 0, 1]}}]})",
       "models[0].transform.scale: scale factors must not be zero"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"scale": 1e-30}}]})",
       "models[0].transform: singular or nearly so"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"matrix": [1, 2, 3]}}]})",
       "models[0].transform.matrix: expected an array of 16 numbers (column-major)"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"matrix": [1,0,0,4, 0,1,0,5, 0,0,1,6, 0,0,0,1]}}]})",
       "models[0].transform.matrix: not an affine transform"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"matrix": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]}}]})",
       "models[0].transform.matrix: singular"},
      {R"({"models": [{"source": "builtin:cube", "transform": {"translate": [0, 0, 0], "matrix": []}}]})",
       "models[0].transform.matrix: cannot be combined with translate, rotate or scale"},
      {R"({"models": [{"source": "builtin:cube", "material": {"shininess": 0.5}}]})",
       "models[0].material.shininess: expected a number >= 1"},
      {R"({"models": [{"source": "builtin:cube", "material": {"alpha": 2}}]})",
       "models[0].material.alpha: expected a number from 0 to 1"},
      {R"({"models": [{"source": "builtin:cube", "material": {"diffuse": [2, 0, 0]}}]})",
       "models[0].material.diffuse: colour components must be from 0 to 1"},
      {R"({"models": [{"source": "builtin:cube", "source": "builtin:sphere"}]})",
       "models[0].source: duplicate key"},
      {withModel(R"(, "lights": [{}, {"diffuse": [1, 1, 1], "diffuse": [0, 0, 0]}])"),
       "lights[1].diffuse: duplicate key"},
      {R"({"models": [[1, [2]], {"a": 1, "a": 2}]})", "models[1].a: duplicate key"},
      {withModel(R"(, "description": 1)"), "description: expected a string"},
      // Directional lights and cast shadows.
      {withModel(R"(, "lights": [{"type": 2}])"),
       "lights[0].type: expected point, spot or directional"},
      {withModel(R"(, "lights": [{"type": "directional"}])"),
       "lights[0].direction: missing; a directional light needs the direction it shines in"},
      {withModel(R"(, "lights": [{"type": "directional", "direction": [0, 0, 0]}])"),
       "lights[0].direction: must not be the zero vector"},
      {withModel(R"(, "lights": [{"type": "directional", "direction": [0, 1]}])"),
       "lights[0].direction: expected an array of 3 numbers"},
      {withModel(R"(, "lights": [{"type": "directional", "direction": [0, -1, 0],
                                   "position": [0, 5, 0]}])"),
       "lights[0].position: not used by a directional light"},
      {withModel(R"(, "lights": [{"type": "directional", "direction": [0, -1, 0], "cutoff": 20}])"),
       "lights[0].cutoff: not used by a directional light"},
      {withModel(R"(, "lights": [{}, {"type": "directional", "direction": [0, -1, 0],
                                       "exponent": 2}])"),
       "lights[1].exponent: not used by a directional light"},
      {withModel(R"(, "lights": [{"direction": [0, -1, 0]}])"),
       "lights[0].direction: only spot and directional lights have this key"},
      {withModel(R"(, "lights": [{"cast_shadows": "yes"}])"),
       "lights[0].cast_shadows: expected true or false"},
      {withModel(R"(, "lights": [{"cast_shadow": false}])"),
       "lights[0].cast_shadow: unknown key (expected one of type, position, direction, cutoff, "
       "exponent, ambient, diffuse, specular, cast_shadows)"},
      {withModel(R"(, "shadows": true)"),
       "shadows: expected an object with keys enabled, resolution, bias, slope_bias, pcf"},
      {withModel(R"(, "shadows": {"filter": 3})"),
       "shadows.filter: unknown key (expected one of enabled, resolution, bias, slope_bias, pcf)"},
      {withModel(R"(, "shadows": {"enabled": 1})"), "shadows.enabled: expected true or false"},
      {withModel(R"(, "shadows": {"resolution": 8})"),
       "shadows.resolution: expected a whole number from 16 to 8192"},
      {withModel(R"(, "shadows": {"resolution": 8193})"),
       "shadows.resolution: expected a whole number from 16 to 8192"},
      {withModel(R"(, "shadows": {"resolution": 1024.5})"),
       "shadows.resolution: expected a whole number from 16 to 8192"},
      {withModel(R"(, "shadows": {"resolution": "2048"})"),
       "shadows.resolution: expected a whole number from 16 to 8192"},
      {withModel(R"(, "shadows": {"bias": -0.5})"), "shadows.bias: expected a number from 0 to 64"},
      {withModel(R"(, "shadows": {"bias": 65})"), "shadows.bias: expected a number from 0 to 64"},
      {withModel(R"(, "lights": [{"type": "directional", "direction": [1e30, 1e30, 0]}])"),
       "lights[0].direction: is too large to normalize"},
      {withModel(R"(, "shadows": {"bias": 1e39})"), "shadows.bias: number out of range"},
      {withModel(R"(, "shadows": {"bias": "small"})"), "shadows.bias: expected a number"},
      {withModel(R"(, "shadows": {"slope_bias": -1})"),
       "shadows.slope_bias: expected a number from 0 to 64"},
      {withModel(R"(, "shadows": {"slope_bias": 1e39})"),
       "shadows.slope_bias: number out of range"},
      {withModel(R"(, "shadows": {"pcf": 2})"),
       "shadows.pcf: expected 1 (hard edges), 3 or 5 (texels square)"},
      {withModel(R"(, "shadows": {"pcf": 7})"), "shadows.pcf: expected 1 (hard edges), 3 or 5"},
      {withModel(R"(, "shadows": {"pcf": 3.5})"), "shadows.pcf: expected 1 (hard edges), 3 or 5"},
      {withModel(R"(, "shadows": {"pcf": "3"})"), "shadows.pcf: expected 1 (hard edges), 3 or 5"},
      {withModel(R"(, "shadows": {"pcf": 1, "pcf": 3})"), "shadows.pcf: duplicate key"},
  };
  for (const Case& c : cases) {
    const std::string message = errorIn(c.json);
    EXPECT_EQ(message.rfind("test.json: " + c.message, 0), 0u)
        << "json: " << c.json << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneFile, ExactMessagesOfTheBriefsExamples) {
  EXPECT_EQ(
      errorIn(
          R"({"models": [{"source": "builtin:cube"}, {"source": "builtin:cube", "transform": {"scale": [1, 2]}}]})"),
      "test.json: models[1].transform.scale: expected a number or an array of 3 numbers");
  EXPECT_EQ(errorIn(withModel(R"(, "lights": [{"type": "area"}])")),
            "test.json: lights[0].type: unknown light type 'area' (expected point, spot or "
            "directional)");
}

TEST(SceneFile, JsonSyntaxErrorsGiveLineAndColumn) {
  const std::string message =
      errorIn("{\n  \"models\": [\n    {\"source\": \"builtin:cube\",}\n  ]\n}");
  EXPECT_EQ(message.rfind("test.json: line 3, column ", 0), 0u) << message;
  EXPECT_NE(message.find("syntax error"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(errorIn("[1, 2]"), "test.json: expected a JSON object at the top level");
  EXPECT_EQ(errorIn("").rfind("test.json: line 1, column 1: ", 0), 0u);
}

TEST(SceneFile, ModelLoadFailuresCarryTheLoadersMessage) {
  const std::filesystem::path folder = testDataDir() / "obj";
  EXPECT_EQ(errorIn(R"({"models": [{"source": "absent.obj"}]})"),
            "test.json: models[0].source: " + (folder / "absent.obj").string() + ": no such file");
  const std::string message =
      errorIn(R"({"models": [)" + kCube + R"(, {"source": "bad_index.obj"}]})");
  EXPECT_EQ(message.rfind("test.json: models[1].source: " + (folder / "bad_index.obj").string() +
                              ": a face refers to vertex (v) 7",
                          0),
            0u)
      << message;
}

TEST(SceneFile, TooManyMaterialsNamesTheModel) {
  std::string json = R"({"models": [)";
  for (int i = 0; i <= MAX_MATERIALS; ++i) json += (i ? ", " : "") + kCube;
  json += "]}";
  const std::string message = errorIn(json);
  EXPECT_EQ(
      message.rfind("test.json: models[" + std::to_string(MAX_MATERIALS) + "]: model 'cube'", 0),
      0u)
      << message;
}

TEST(SceneFile, OutlineSettings) {
  const SceneDescription description = parseSceneJson(
      R"({"models": [{"source": "builtin:cube"}],
          "outline": {"color": [1, 0, 0], "width": 3, "grazing": 0.5, "mask": true}})",
      ".", "test.json");
  ASSERT_TRUE(description.outline.has_value());
  EXPECT_TRUE(description.outline->enabled);
  EXPECT_FLOAT_EQ(description.outline->widthPixels, 3.0f);
  EXPECT_FLOAT_EQ(description.outline->grazingCorrection, 0.5f);
  EXPECT_EQ(description.outline->color, glm::vec3(1, 0, 0));
  EXPECT_TRUE(description.outline->maskOnly);
  const SceneDescription off = parseSceneJson(
      R"({"models": [{"source": "builtin:cube"}], "outline": {"enabled": false}})", ".", "t.json");
  ASSERT_TRUE(off.outline.has_value());
  EXPECT_FALSE(off.outline->enabled);
  EXPECT_FALSE(parseSceneJson(R"({"models": [{"source": "builtin:cube"}]})", ".", "t.json")
                   .outline.has_value());
}

TEST(SceneFile, HullOutlineSettings) {
  const SceneDescription pixels = parseSceneJson(
      R"({"models": [{"source": "builtin:cube"}], "outline": {"mode": "hull", "width": 4}})", ".",
      "test.json");
  ASSERT_TRUE(pixels.outline.has_value());
  EXPECT_EQ(pixels.outline->mode, OutlineMode::Hull);
  EXPECT_EQ(pixels.outline->widthUnits, OutlineWidthUnits::Pixels);
  EXPECT_FLOAT_EQ(pixels.outline->widthPixels, 4.0f);
  // In world units the width is the hull's offset in scene units, below 1 as well.
  const SceneDescription world = parseSceneJson(
      R"({"models": [{"source": "builtin:cube"}],
          "outline": {"mode": "hull", "width": 0.03, "width_units": "world"}})",
      ".", "test.json");
  EXPECT_EQ(world.outline->widthUnits, OutlineWidthUnits::World);
  EXPECT_FLOAT_EQ(world.outline->widthWorld, 0.03f);
  EXPECT_FLOAT_EQ(world.outline->widthPixels, OutlineSettings{}.widthPixels);
  EXPECT_EQ(
      parseSceneJson(R"({"models": [{"source": "builtin:cube"}], "outline": {}})", ".", "test.json")
          .outline->mode,
      OutlineMode::Sobel);
}

TEST(SceneFile, MissingSceneFileIsNamed) {
  const std::filesystem::path file = testDataDir() / "absent.json";
  EXPECT_EQ(errorOf([&] { loadSceneFile(file); }), file.string() + ": no such file");
}

}  // namespace
}  // namespace celvk
