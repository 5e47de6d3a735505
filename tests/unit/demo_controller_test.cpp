// The demo's keyboard controller without a window: each key changes the state variable it
// names and nothing else, the key map has no duplicates, and camera moves keep the model in
// front of the camera and inside the clip planes.
#include "apps/demo/demo_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/io/model_file.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/camera.h"

namespace celvk {
namespace {

// Two built-in models of different sizes, as celvk-demo --model builtin:sphere
// --model builtin:cube would have them (the cube scaled 10x to test size-relative moves).
Scene twoModelScene() {
  Scene scene;
  for (const char* name : {"sphere", "cube"}) {
    LoadedModel model;
    model.name = name;
    model.meshes.push_back(*makeBuiltinMesh(name, 0));
    model.materials.push_back(defaultMaterial());
    model.objects.push_back({.mesh = 0, .transform = glm::mat4(1.0f)});
    const float scale = std::string(name) == "cube" ? 10.0f : 1.0f;
    addModel(scene, std::move(model), glm::scale(glm::mat4(1.0f), glm::vec3(scale)));
  }
  scene.lights.push_back(Light{});
  return scene;
}

DemoController makeController(DemoState state = {}) {
  return DemoController(twoModelScene(), state, 16.0f / 9.0f, true);
}

KeyChord key(char c, bool shift = false) {
  return {letterKey(c), shift};
}

// The model's centre is in front of the camera and between the clip planes.
void expectModelVisible(const DemoController& controller) {
  const Scene& scene = controller.scene();
  const Model& model = scene.models[controller.state().model];
  const Bounds bounds = objectBounds(scene, model.firstObject, model.objectCount);
  const glm::vec3 eye = toEyeSpace(scene.camera.view(), bounds.center());
  EXPECT_LT(eye.z, 0.0f);
  EXPECT_GT(-eye.z, scene.camera.nearPlane);
  EXPECT_LT(-eye.z, scene.camera.farPlane);
}

TEST(DemoController, KeyMapHasNoDuplicateChords) {
  std::set<std::string> seen;
  for (const KeyBinding& binding : DemoController::bindings())
    EXPECT_TRUE(seen.insert(keyChordName(binding.chord)).second) << keyChordName(binding.chord);
}

TEST(DemoController, KeyChordNamesRoundTrip) {
  for (const KeyBinding& binding : DemoController::bindings()) {
    const std::string name = keyChordName(binding.chord);
    const std::optional<KeyChord> parsed = parseKeyChord(name);
    ASSERT_TRUE(parsed) << name;
    EXPECT_EQ(*parsed, binding.chord) << name;
  }
  EXPECT_FALSE(parseKeyChord("Shift+"));
  EXPECT_FALSE(parseKeyChord("NoSuchKey"));
  EXPECT_EQ(parseKeyChord("n"), (KeyChord{letterKey('N'), false}));
}

TEST(DemoController, CtrlChordsParseAndRoundTrip) {
  EXPECT_EQ(parseKeyChord("Ctrl+S"), (KeyChord{letterKey('S'), false, true}));
  EXPECT_EQ(parseKeyChord("Ctrl+Shift+S"), (KeyChord{letterKey('S'), true, true}));
  for (const char* name : {"Ctrl+S", "F2", "Ctrl+Shift+S"}) {
    const std::optional<KeyChord> parsed = parseKeyChord(name);
    ASSERT_TRUE(parsed) << name;
    EXPECT_EQ(keyChordName(*parsed), name);
  }
  EXPECT_FALSE(parseKeyChord("Ctrl+"));
}

TEST(DemoController, HelpListsEveryBinding) {
  const std::string help = DemoController::helpText();
  for (const KeyBinding& binding : DemoController::bindings())
    EXPECT_NE(help.find(std::string(binding.description)), std::string::npos)
        << binding.description;
  EXPECT_NE(help.find("drag"), std::string::npos);
}

// The overlay's and the save's keys are in the help the H key prints, by the names a
// script uses.
TEST(DemoController, HelpListsTheOverlayAndSaveKeys) {
  const std::string help = DemoController::helpText();
  EXPECT_NE(help.find("\n  F2 "), std::string::npos) << help;
  EXPECT_NE(help.find("\n  Ctrl+S "), std::string::npos) << help;
}

TEST(DemoController, DigitsChooseEachPipelineAndPCycles) {
  DemoController controller = makeController();
  for (std::size_t i = 0; i < kShadings.size(); ++i) {
    controller.onKey({static_cast<Key>('1' + i)});
    EXPECT_EQ(controller.state().shading, kShadings[i].shading);
    EXPECT_EQ(controller.frameSettings(controller.state().shading).shading, kShadings[i].shading);
  }
  controller.onKey({static_cast<Key>('1')});
  for (std::size_t i = 1; i <= kShadings.size(); ++i) {
    controller.onKey(key('P'));
    EXPECT_EQ(controller.state().shading, kShadings[i % kShadings.size()].shading);
  }
  controller.onKey(key('P', true));
  EXPECT_EQ(controller.state().shading, kShadings.back().shading);
}

TEST(DemoController, LevelsStayAtLeastOne) {
  DemoController controller = makeController();
  EXPECT_EQ(controller.state().levels, 4u);
  controller.onKey({Key::Equal});
  controller.onKey({Key::KeypadAdd});
  EXPECT_EQ(controller.state().levels, 6u);
  for (int i = 0; i < 10; ++i) controller.onKey({Key::Minus});
  EXPECT_EQ(controller.state().levels, 1u);
  EXPECT_EQ(controller.frameSettings(Shading::Cel).levels, 1u);
}

TEST(DemoController, TogglesReachTheFrameSettings) {
  DemoController controller = makeController();
  const FrameSettings before = controller.frameSettings(Shading::Cel);
  EXPECT_FALSE(before.wireframe);
  EXPECT_FALSE(before.clockwiseFrontFaces);
  EXPECT_FALSE(before.outline.enabled);
  controller.onKey(key('F'));
  controller.onKey(key('V'));
  controller.onKey(key('O'));
  const FrameSettings after = controller.frameSettings(Shading::Cel);
  EXPECT_TRUE(after.wireframe);
  EXPECT_FALSE(after.cullBackFaces);  // a wireframe shows the hidden side too
  EXPECT_TRUE(after.clockwiseFrontFaces);
  EXPECT_TRUE(after.outline.enabled);
  controller.onKey(key('F'));
  controller.onKey(key('V'));
  controller.onKey(key('O'));
  EXPECT_FALSE(controller.frameSettings(Shading::Cel).wireframe);
  EXPECT_FALSE(controller.frameSettings(Shading::Cel).outline.enabled);
}

TEST(DemoController, SixSelectsCelPixelAndZTogglesBandAntialiasing) {
  DemoController controller = makeController();
  controller.onKey({static_cast<Key>('6')});
  EXPECT_EQ(controller.frameSettings(controller.state().shading).shading, Shading::CelPixel);
  EXPECT_FALSE(controller.frameSettings(Shading::Cel).toon.bandAntialiasing);
  controller.onKey(key('Z'));
  EXPECT_TRUE(controller.frameSettings(Shading::Cel).toon.bandAntialiasing);
  EXPECT_NE(controller.statusLine("").find("toon band-aa"), std::string::npos);
  EXPECT_EQ(toonFeatures(controller.state().toon), std::uint32_t(TOON_BAND_AA));
  controller.onKey(key('Z'));
  EXPECT_EQ(controller.frameSettings(Shading::Cel).toon, ToonSettings{});
}

TEST(DemoController, ShiftOSwitchesTheOutlineMode) {
  DemoController controller = makeController();
  EXPECT_EQ(controller.frameSettings(Shading::Cel).outline.mode, OutlineMode::Sobel);
  controller.onKey(key('O', true));
  EXPECT_EQ(controller.frameSettings(Shading::Cel).outline.mode, OutlineMode::Hull);
  EXPECT_FALSE(controller.frameSettings(Shading::Cel).outline.enabled);  // the mode alone
  controller.onKey(key('O'));
  EXPECT_NE(controller.statusLine("").find("outline on hull"), std::string::npos)
      << controller.statusLine("");
  controller.onKey(key('O', true));
  EXPECT_EQ(controller.frameSettings(Shading::Cel).outline.mode, OutlineMode::Sobel);
  EXPECT_NE(DemoController::helpText().find("Shift+O"), std::string::npos);
}

TEST(DemoController, UAndIToggleTheToonHighlights) {
  DemoController controller = makeController();
  controller.onKey(key('U'));
  EXPECT_TRUE(controller.frameSettings(Shading::Cel).toon.specular.enabled);
  controller.onKey(key('I'));
  EXPECT_TRUE(controller.frameSettings(Shading::Cel).toon.rim.enabled);
  controller.onKey(key('Z'));
  EXPECT_EQ(toonFeatures(controller.state().toon),
            std::uint32_t(TOON_BAND_AA | TOON_SPECULAR | TOON_RIM));
  EXPECT_NE(controller.statusLine("").find("toon band-aa+specular+rim"), std::string::npos);
  controller.onKey(key('U'));
  controller.onKey(key('I'));
  controller.onKey(key('Z'));
  EXPECT_EQ(controller.state().toon, ToonSettings{});
}

TEST(DemoController, YTogglesTheShadeColourShiftYMToonAndMCyclesTheBandSource) {
  DemoController controller = makeController();
  controller.onKey(key('Y'));
  EXPECT_TRUE(controller.frameSettings(Shading::Cel).toon.shade.enabled);
  controller.onKey(key('Y', true));
  EXPECT_TRUE(controller.frameSettings(Shading::CelPixel).toon.mtoon);
  EXPECT_NE(controller.statusLine("").find("toon shade+mtoon"), std::string::npos);
  controller.onKey(key('Y'));
  controller.onKey(key('Y', true));
  EXPECT_EQ(controller.state().toon, ToonSettings{});
  // M: bands -> ramp -> X-Toon by depth -> X-Toon by N.V -> bands.
  const std::uint32_t expected[] = {TOON_RAMP, TOON_XTOON, TOON_XTOON, 0};
  for (const std::uint32_t features : expected) {
    controller.onKey(key('M'));
    EXPECT_EQ(toonFeatures(controller.state().toon), features);
  }
  controller.onKey(key('M'));
  controller.onKey(key('M'));
  EXPECT_EQ(controller.state().toon.xtoon.axis, XToonAxis::Depth);
  controller.onKey(key('M'));
  EXPECT_EQ(controller.state().toon.xtoon.axis, XToonAxis::NDotV);
  EXPECT_NE(controller.statusLine("").find("toon xtoon (n-dot-v)"), std::string::npos);
  controller.onKey(key('M'));
  EXPECT_FALSE(controller.state().toon.ramp || controller.state().toon.xtoon.enabled);
}

TEST(DemoController, XCyclesTheDebugViews) {
  DemoController controller = makeController();
  for (const DebugView expected :
       {DebugView::Normals, DebugView::NDotL, DebugView::Band, DebugView::Depth, DebugView::Shadow,
        DebugView::FaceShadow, DebugView::None}) {
    controller.onKey(key('X'));
    EXPECT_EQ(controller.frameSettings(Shading::Cel).toon.debugView, expected);
    EXPECT_EQ((toonFeatures(controller.state().toon) & TOON_DEBUG_MASK) >> TOON_DEBUG_SHIFT,
              static_cast<std::uint32_t>(expected));
  }
  controller.onKey(key('X', true));
  controller.onKey(key('X', true));
  controller.onKey(key('X', true));
  EXPECT_EQ(controller.state().toon.debugView, DebugView::Depth);
  EXPECT_NE(controller.statusLine("").find("debug-depth"), std::string::npos);
}

TEST(DemoController, LightingOffDrawsTheUnlitColour) {
  DemoController controller = makeController();
  controller.onKey(key('L'));
  EXPECT_FALSE(controller.state().lighting);
  EXPECT_EQ(controller.frameSettings(Shading::Phong).shading, Shading::Flat);
  controller.onKey(key('L'));
  EXPECT_EQ(controller.frameSettings(Shading::Phong).shading, Shading::Phong);
}

TEST(DemoController, CompareViewShowsTwoPipelines) {
  DemoState state;
  state.compareShadings = {Shading::Phong, Shading::CelVertex};
  DemoController controller = makeController(state);
  EXPECT_EQ(controller.views(), std::vector<Shading>{Shading::Cel});
  controller.onKey({Key::Tab});
  EXPECT_EQ(controller.views(), (std::vector<Shading>{Shading::Phong, Shading::CelVertex}));
  EXPECT_NE(controller.statusLine("").find("phong | cel-vertex"), std::string::npos);
  controller.onKey({Key::Tab});
  EXPECT_EQ(controller.views().size(), 1u);
}

TEST(DemoController, ModelsCycleAndTheDrawnObjectsFollow) {
  DemoController controller = makeController();
  EXPECT_EQ(controller.state().model, 0u);
  EXPECT_EQ(controller.frameSettings(Shading::Cel).objects.first, 0u);
  EXPECT_EQ(controller.frameSettings(Shading::Cel).objects.count, 1u);
  controller.onKey(key('N'));
  EXPECT_EQ(controller.state().model, 1u);
  EXPECT_EQ(controller.frameSettings(Shading::Cel).objects.first, 1u);
  expectModelVisible(controller);
  // The 10x cube is framed from farther away, and the light moved out with it.
  EXPECT_GT(glm::length(controller.scene().camera.eye), 10.0f);
  EXPECT_GT(glm::length(controller.scene().lights[0].position), 10.0f);
  controller.onKey(key('N'));
  EXPECT_EQ(controller.state().model, 0u);
  controller.onKey(key('N', true));
  EXPECT_EQ(controller.state().model, 1u);
  EXPECT_NE(controller.statusLine("").find("model 2/2 cube"), std::string::npos);
}

TEST(DemoController, LightColourPresetsAndChannels) {
  DemoController controller = makeController();
  controller.onKey(key('K'));
  EXPECT_EQ(controller.scene().lights[0].diffuse, kLightPresets[1].diffuse);
  for (std::size_t i = 1; i < kLightPresets.size(); ++i) controller.onKey(key('K'));
  EXPECT_EQ(controller.scene().lights[0].diffuse, kLightPresets[0].diffuse);  // wrapped
  controller.onKey(key('R', true));
  controller.onKey(key('G', true));
  controller.onKey(key('G', true));
  EXPECT_FLOAT_EQ(controller.scene().lights[0].diffuse.r, 0.9f);
  EXPECT_FLOAT_EQ(controller.scene().lights[0].diffuse.g, 0.8f);
  EXPECT_FLOAT_EQ(controller.scene().lights[0].diffuse.b, 1.0f);
  controller.onKey(key('B'));  // already 1: stays 1
  EXPECT_FLOAT_EQ(controller.scene().lights[0].diffuse.b, 1.0f);
  for (int i = 0; i < 20; ++i) controller.onKey(key('B', true));
  EXPECT_FLOAT_EQ(controller.scene().lights[0].diffuse.b, 0.0f);
}

TEST(DemoController, LightTypeAndPosition) {
  DemoController controller = makeController();
  const glm::vec3 start = controller.scene().lights[0].position;
  EXPECT_NE(controller.statusLine("").find("light 1/1 point"), std::string::npos);
  controller.onKey(key('T'));
  const Light& light = controller.scene().lights[0];
  EXPECT_EQ(light.type, LightType::Spot);
  // Aimed at the model (the sphere at the origin).
  EXPECT_GT(glm::dot(light.direction, glm::normalize(-light.position)), 0.999f);
  EXPECT_NE(controller.statusLine("").find("light 1/1 spot"), std::string::npos);
  controller.onKey({Key::Up, true});
  controller.onKey({Key::Right, true});
  controller.onKey({Key::PageUp, true});
  const glm::vec3 moved = controller.scene().lights[0].position - start;
  EXPECT_GT(moved.x, 0.0f);
  EXPECT_GT(moved.y, 0.0f);
  EXPECT_GT(moved.z, 0.0f);
  // The cycle: point, spot, directional, point.
  controller.onKey(key('T'));
  EXPECT_EQ(light.type, LightType::Directional);
  EXPECT_GT(glm::dot(light.direction, glm::normalize(-light.position)), 0.999f)
      << "aimed at the model from where the spot was";
  EXPECT_NE(controller.statusLine("").find("light 1/1 directional"), std::string::npos);
  controller.onKey(key('T'));
  EXPECT_EQ(light.type, LightType::Point);
  controller.onKey(key('T'));
  EXPECT_EQ(light.type, LightType::Spot);
}

TEST(DemoController, MovingADirectionalLightSwingsItAroundTheModel) {
  DemoController controller = makeController();
  controller.onKey(key('T'));
  controller.onKey(key('T'));
  const Light& light = controller.scene().lights[0];
  ASSERT_EQ(light.type, LightType::Directional);
  const glm::vec3 before = light.direction;
  for (int i = 0; i < 10; ++i) controller.onKey({Key::Left, true});
  EXPECT_LT(glm::dot(light.direction, before), 0.999f) << "the direction changed";
  EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-5f);
  EXPECT_GT(glm::dot(light.direction, glm::normalize(-light.position)), 0.999f);
  // The next model (the cube, 10x larger) places the light for it and aims it again.
  controller.onKey(key('N'));
  EXPECT_GT(glm::dot(light.direction, glm::normalize(-light.position)), 0.999f);
}

TEST(DemoController, ShiftSTogglesShadows) {
  DemoState initial;
  initial.shadows.pcf = 3;  // as --shadow-pcf or a scene file would start it
  DemoController controller = makeController(initial);
  EXPECT_FALSE(controller.frameSettings(Shading::Cel).shadows.enabled);
  EXPECT_EQ(controller.statusLine("").find("shadows"), std::string::npos);
  EXPECT_EQ(controller.onKey(key('S', true)), DemoAction::None);
  const FrameSettings on = controller.frameSettings(Shading::Cel);
  EXPECT_TRUE(on.shadows.enabled);
  EXPECT_EQ(on.shadows.pcf, 3u) << "the other settings stay as they started";
  EXPECT_EQ(on.shadows.resolution, ShadowSettings{}.resolution);
  EXPECT_TRUE(controller.frameSettings(Shading::Phong).shadows.enabled) << "every view";
  EXPECT_NE(controller.statusLine("").find("shadows 2048 pcf 3"), std::string::npos);
  controller.onKey(key('S', true));
  EXPECT_FALSE(controller.frameSettings(Shading::Cel).shadows.enabled);
  // A start with shadows on (--shadows, a scene file) draws them from the first frame.
  initial.shadows.enabled = true;
  EXPECT_TRUE(makeController(initial).frameSettings(Shading::Cel).shadows.enabled);
}

TEST(DemoController, SelectingLightsCyclesThroughTheScene) {
  Scene scene = twoModelScene();
  scene.lights.push_back(Light{});
  DemoController controller(std::move(scene), {}, 1.0f, true);
  controller.onKey(key('J'));
  EXPECT_EQ(controller.state().selectedLight, 1u);
  controller.onKey(key('K'));  // changes light 2 only
  EXPECT_EQ(controller.scene().lights[1].diffuse, kLightPresets[1].diffuse);
  EXPECT_EQ(controller.scene().lights[0].diffuse, glm::vec3(1.0f));
  controller.onKey(key('J'));
  EXPECT_EQ(controller.state().selectedLight, 0u);
}

// A sphere away from the origin, so that "aimed at the model" is not "aimed at the origin".
DemoController offsetSphereController() {
  Scene scene;
  LoadedModel model;
  model.name = "sphere";
  model.meshes.push_back(*makeBuiltinMesh("sphere", 0));
  model.materials.push_back(defaultMaterial());
  model.objects.push_back({.mesh = 0, .transform = glm::mat4(1.0f)});
  addModel(scene, std::move(model), glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, -1.0f, 2.0f)));
  scene.lights.push_back(Light{});
  return DemoController(std::move(scene), {}, 16.0f / 9.0f, true);
}

glm::vec3 shownModelCentre(const DemoController& controller) {
  const Scene& scene = controller.scene();
  const Model& model = scene.models[controller.state().model];
  return objectBounds(scene, model.firstObject, model.objectCount).center();
}

// The light points from where it is to the shown model's centre.
void expectAimedAtTheModel(const DemoController& controller, const Light& light) {
  const glm::vec3 toModel = glm::normalize(shownModelCentre(controller) - light.position);
  EXPECT_GT(glm::dot(glm::normalize(light.direction), toModel), 0.9999f)
      << light.direction.x << "," << light.direction.y << "," << light.direction.z;
}

// The overlay's "Add light": a copy of the selected light mirrored across the model in x,
// selected, until the shaders' MAX_LIGHTS; then nothing changes.
TEST(DemoController, AddLightCopiesTheSelectedOneUpToMaxLights) {
  DemoController controller = offsetSphereController();
  const Light first = controller.scene().lights[0];
  const glm::vec3 centre = shownModelCentre(controller);
  ASSERT_TRUE(controller.addLight());
  ASSERT_EQ(controller.scene().lights.size(), 2u);
  EXPECT_EQ(controller.state().selectedLight, 1u) << "the new light is selected";
  const Light& added = controller.scene().lights[1];
  EXPECT_NEAR(added.position.x - centre.x, centre.x - first.position.x, 1e-5f);
  EXPECT_EQ(added.position.y, first.position.y);
  EXPECT_EQ(added.position.z, first.position.z);
  EXPECT_EQ(added.diffuse, first.diffuse);
  EXPECT_EQ(added.type, first.type);
  for (std::size_t count = 3; count <= MAX_LIGHTS; ++count) {
    EXPECT_TRUE(controller.addLight()) << count;
    EXPECT_EQ(controller.state().selectedLight, count - 1);
  }
  EXPECT_EQ(controller.scene().lights.size(), std::size_t(MAX_LIGHTS));
  EXPECT_FALSE(controller.addLight()) << "full";
  EXPECT_EQ(controller.scene().lights.size(), std::size_t(MAX_LIGHTS));
  EXPECT_EQ(controller.state().selectedLight, MAX_LIGHTS - 1u);
  EXPECT_NE(controller.statusLine("").find("light 8/8"), std::string::npos)
      << controller.statusLine("");
}

// A copy of a spot light is aimed at the model from its own, mirrored, place.
TEST(DemoController, AnAddedSpotLightIsAimedAtTheModel) {
  DemoController controller = offsetSphereController();
  controller.setLightType(LightType::Spot);
  ASSERT_TRUE(controller.addLight());
  const Light& added = controller.scene().lights[1];
  EXPECT_EQ(added.type, LightType::Spot);
  expectAimedAtTheModel(controller, added);
}

TEST(DemoController, RemoveSelectedLightNeverRemovesTheLast) {
  DemoController controller = offsetSphereController();
  EXPECT_FALSE(controller.removeSelectedLight());
  EXPECT_EQ(controller.scene().lights.size(), 1u);
  // Three lights told apart by colour; the middle one goes and the selection stays in range.
  controller.editScene().lights[0].diffuse = glm::vec3(1.0f, 0.0f, 0.0f);
  controller.addLight();
  controller.editScene().lights[1].diffuse = glm::vec3(0.0f, 1.0f, 0.0f);
  controller.addLight();
  controller.editScene().lights[2].diffuse = glm::vec3(0.0f, 0.0f, 1.0f);
  controller.selectLight(1);
  ASSERT_TRUE(controller.removeSelectedLight());
  ASSERT_EQ(controller.scene().lights.size(), 2u);
  EXPECT_EQ(controller.scene().lights[0].diffuse, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(controller.scene().lights[1].diffuse, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(controller.state().selectedLight, 1u);
  // Removing the last of the list selects the one before it.
  ASSERT_TRUE(controller.removeSelectedLight());
  EXPECT_EQ(controller.state().selectedLight, 0u);
  EXPECT_EQ(controller.scene().lights[0].diffuse, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_FALSE(controller.removeSelectedLight());
  EXPECT_EQ(controller.scene().lights.size(), 1u);
}

TEST(DemoController, SelectLightOutOfRangeIsIgnored) {
  DemoController controller = offsetSphereController();
  controller.addLight();
  controller.selectLight(0);
  EXPECT_EQ(controller.state().selectedLight, 0u);
  controller.selectLight(2);
  EXPECT_EQ(controller.state().selectedLight, 0u);
  controller.selectLight(MAX_LIGHTS);
  EXPECT_EQ(controller.state().selectedLight, 0u);
  controller.selectLight(1);
  EXPECT_EQ(controller.state().selectedLight, 1u);
}

// The overlay's type choice aims a spot or directional light at the model, as T does, from
// wherever the light is now.
TEST(DemoController, SetLightTypeAimsAtTheModelAsTheTKeyDoes) {
  for (const LightType type : {LightType::Spot, LightType::Directional}) {
    SCOPED_TRACE(lightTypeName(type));
    DemoController chosen = offsetSphereController();
    DemoController keyed = offsetSphereController();
    chosen.editScene().lights[0].position = {-4.0f, 5.0f, 1.0f};
    keyed.editScene().lights[0].position = {-4.0f, 5.0f, 1.0f};
    chosen.setLightType(type);
    keyed.onKey(key('T'));
    if (type == LightType::Directional) keyed.onKey(key('T'));
    const Light& light = chosen.scene().lights[0];
    EXPECT_EQ(light.type, type);
    expectAimedAtTheModel(chosen, light);
    EXPECT_EQ(keyed.scene().lights[0].type, type);
    EXPECT_NEAR(glm::distance(light.direction, keyed.scene().lights[0].direction), 0.0f, 1e-6f);
  }
  // Back to a point light: the position is what it uses, and it stays where it was.
  DemoController controller = offsetSphereController();
  const glm::vec3 position = controller.scene().lights[0].position;
  controller.setLightType(LightType::Point);
  EXPECT_EQ(controller.scene().lights[0].type, LightType::Point);
  EXPECT_EQ(controller.scene().lights[0].position, position);
}

TEST(DemoController, CameraMovesKeepTheModelInView) {
  DemoController controller = makeController();
  const Camera start = controller.scene().camera;
  const float distance = glm::length(start.eye - start.target);

  controller.onKey({Key::Left});
  EXPECT_NEAR(glm::length(controller.scene().camera.eye - start.target), distance, 1e-4f);
  EXPECT_GT(glm::length(controller.scene().camera.eye - start.eye), 0.01f);
  expectModelVisible(controller);

  controller.onKey({Key::PageUp});  // zoom in
  EXPECT_LT(glm::length(controller.scene().camera.eye - controller.scene().camera.target),
            distance);
  expectModelVisible(controller);
  controller.onScroll(-3.0);  // zoom out past the start
  EXPECT_GT(glm::length(controller.scene().camera.eye - controller.scene().camera.target),
            distance);
  expectModelVisible(controller);

  controller.onKey(key('D'));
  EXPECT_GT(glm::length(controller.scene().camera.target - start.target), 0.0f);
  controller.onDrag(MouseButton::Left, 100.0, 40.0);
  controller.onDrag(MouseButton::Right, -30.0, 10.0);
  expectModelVisible(controller);

  controller.onKey(key('C'));  // centre: the target is the model's centre again
  EXPECT_LT(glm::length(controller.scene().camera.target - start.target), 1e-4f);
  controller.onKey({Key::Home});  // reset: the start camera exactly
  EXPECT_LT(glm::length(controller.scene().camera.eye - start.eye), 1e-4f);
  EXPECT_FLOAT_EQ(controller.scene().camera.nearPlane, start.nearPlane);
}

TEST(DemoController, OrbitStopsShortOfThePoles) {
  DemoController controller = makeController();
  for (int i = 0; i < 100; ++i) controller.onKey({Key::Up});
  const Camera& camera = controller.scene().camera;
  const glm::vec3 view = glm::normalize(camera.target - camera.eye);
  EXPECT_LT(std::abs(glm::dot(view, camera.up)), 0.999f);
  expectModelVisible(controller);
}

TEST(DemoController, AppKeysReturnTheirActions) {
  DemoController controller = makeController();
  EXPECT_EQ(controller.onKey({Key::F12}), DemoAction::Screenshot);
  EXPECT_EQ(controller.onKey(key('H')), DemoAction::Help);
  EXPECT_EQ(controller.onKey({Key::Escape}), DemoAction::Quit);
  EXPECT_EQ(controller.onKey(key('X')), DemoAction::None);  // unbound: nothing changes
}

// Ctrl+S saves and leaves the camera alone; S without Ctrl is still the camera's "back".
TEST(DemoController, CtrlSSavesAndPlainSStillMovesTheCameraBack) {
  DemoController controller = makeController();
  EXPECT_EQ(controller.onKey({Key::F2}), DemoAction::ToggleOverlay);
  const Camera start = controller.scene().camera;
  EXPECT_EQ(controller.onKey({letterKey('S'), false, true}), DemoAction::SaveScene);
  EXPECT_EQ(controller.scene().camera.eye, start.eye) << "saving does not move the camera";
  EXPECT_EQ(controller.scene().camera.target, start.target);
  EXPECT_EQ(controller.onKey(key('S')), DemoAction::None);
  const glm::vec3 forward = glm::normalize(start.target - start.eye);
  EXPECT_LT(glm::dot(controller.scene().camera.eye - start.eye, forward), 0.0f);
  EXPECT_LT(glm::dot(controller.scene().camera.target - start.target, forward), 0.0f);
  // Ctrl with a key that has no Ctrl binding does what the key does alone: W moves forward,
  // as it did before Ctrl+S existed.
  const Camera moved = controller.scene().camera;
  EXPECT_EQ(controller.onKey({letterKey('W'), false, true}), DemoAction::None);
  EXPECT_GT(glm::dot(controller.scene().camera.eye - moved.eye, forward), 0.0f);
}

TEST(DemoController, ASceneFileKeepsItsCameraAndLights) {
  Scene scene = twoModelScene();
  scene.camera.eye = {7.0f, 8.0f, 9.0f};
  scene.lights[0].position = {-5.0f, 0.0f, 0.0f};
  const DemoController controller(std::move(scene), {}, 1.0f, false);
  EXPECT_EQ(controller.scene().camera.eye, glm::vec3(7.0f, 8.0f, 9.0f));
  EXPECT_EQ(controller.scene().lights[0].position, glm::vec3(-5.0f, 0.0f, 0.0f));
}

// A cube whose one-second clip "slide" moves it from x = 0 to x = 1; with `rise`, a second
// two-second clip "rise" moves it from y = 0 to y = 2.
Scene slidingCubeScene(bool rise = false) {
  LoadedModel model;
  model.name = "slider";
  model.meshes.push_back(*makeBuiltinMesh("cube", 0));
  model.materials.push_back(defaultMaterial());
  model.objects.push_back({.mesh = 0, .transform = glm::mat4(1.0f)});
  Rig rig;
  rig.nodes.push_back(RigNode{});
  rig.objects.push_back({.object = 0, .node = 0});
  Animation slide;
  slide.name = "slide";
  AnimationSampler sampler;
  sampler.times = {0.0f, 1.0f};
  sampler.values = {0, 0, 0, 1, 0, 0};
  sampler.components = 3;
  slide.samplers.push_back(sampler);
  slide.channels.push_back({.node = 0, .property = AnimatedProperty::Translation, .sampler = 0});
  slide.duration = 1.0f;
  rig.animations.push_back(slide);
  if (rise) {
    Animation up;
    up.name = "rise";
    sampler.times = {0.0f, 2.0f};
    sampler.values = {0, 0, 0, 0, 2, 0};
    up.samplers.push_back(sampler);
    up.channels.push_back({.node = 0, .property = AnimatedProperty::Translation, .sampler = 0});
    up.duration = 2.0f;
    rig.animations.push_back(up);
  }
  model.rig = std::make_shared<const Rig>(std::move(rig));
  Scene scene;
  addModel(scene, std::move(model), glm::mat4(1.0f));
  scene.lights.push_back(Light{});
  return scene;
}

// The first clip plays and loops; Space pauses; the step keys pause and move one frame,
// wrapping around the clip, so that forward then back returns to the same time even at
// the clip's end.
TEST(DemoController, TheClipPlaysPausesAndStepsAroundItsEnd) {
  DemoController controller(slidingCubeScene(), {}, 1.0f, true);
  ASSERT_EQ(controller.state().animation, std::optional<std::uint32_t>(0));
  controller.advance(0.25f);
  EXPECT_NEAR(controller.scene().objects[0].transform[3].x, 0.25f, 1e-6f);
  controller.advance(1.0f);  // loops: 1.25 s is 0.25 s
  EXPECT_NEAR(controller.state().animationTime, 0.25f, 1e-6f);
  controller.onKey({Key::Space});
  controller.advance(0.5f);
  EXPECT_NEAR(controller.state().animationTime, 0.25f, 1e-6f) << "paused";
  EXPECT_NE(controller.animationStatus().find("slide 0.25/1.00 s (paused)"), std::string::npos)
      << controller.animationStatus();

  controller.onKey({Key::Space});
  controller.advance(0.74f);  // 0.99 s: within a step of the end
  controller.onKey({Key::Period});
  EXPECT_TRUE(controller.state().animationPaused);
  EXPECT_NEAR(controller.state().animationTime, 0.99f + kAnimationStepSeconds - 1.0f, 1e-5f);
  controller.onKey({Key::Comma});
  EXPECT_NEAR(controller.state().animationTime, 0.99f, 1e-5f);
  EXPECT_NEAR(controller.scene().objects[0].transform[3].x, 0.99f, 1e-5f);
}

// The overlay's clip choice: by index from the clip's start, by the names listed; an index
// past the clips changes nothing, and nullopt stops the clip.
TEST(DemoController, ChooseAnimationIndexPicksAClipByTheNamesListed) {
  DemoController controller(slidingCubeScene(true), {}, 1.0f, true);
  EXPECT_EQ(controller.animationNames(), (std::vector<std::string>{"slide", "rise"}));
  controller.advance(0.5f);
  controller.chooseAnimationIndex(1);
  EXPECT_EQ(controller.state().animation, std::optional<std::uint32_t>(1));
  EXPECT_EQ(controller.state().animationTime, 0.0f) << "from its start";
  controller.advance(1.0f);
  EXPECT_NEAR(controller.scene().objects[0].transform[3].y, 1.0f, 1e-6f);
  EXPECT_NEAR(controller.scene().objects[0].transform[3].x, 0.0f, 1e-6f);
  EXPECT_NE(controller.animationStatus().find("rise 1.00/2.00 s"), std::string::npos)
      << controller.animationStatus();
  controller.chooseAnimationIndex(2);
  EXPECT_EQ(controller.state().animation, std::optional<std::uint32_t>(1)) << "out of range";
  EXPECT_NEAR(controller.state().animationTime, 1.0f, 1e-6f);
  controller.chooseAnimationIndex(std::nullopt);
  EXPECT_FALSE(controller.state().animation);
  EXPECT_EQ(controller.animationStatus(), "");
  // A model without clips lists none and ignores the choice.
  DemoController still = makeController();
  EXPECT_TRUE(still.animationNames().empty());
  still.chooseAnimationIndex(0);
  EXPECT_FALSE(still.state().animation);
}

// The scene's clock (MToon's UV animation) runs while playing, without wrapping, also for a
// model with no clip; Space holds it and the step keys move it.
TEST(DemoController, TheScenesClockRunsAndPausesWithTheClip) {
  for (const bool clip : {true, false}) {
    SCOPED_TRACE(clip ? "sliding cube" : "sphere");
    Scene scene = clip ? slidingCubeScene() : Scene{};
    if (!clip) {
      addModel(scene,
               LoadedModel{.name = "sphere",
                           .meshes = {*makeBuiltinMesh("sphere", 0)},
                           .objects = {{.mesh = 0}}},
               glm::mat4(1.0f));
      scene.lights.push_back(Light{});
    }
    DemoController controller(std::move(scene), {}, 1.0f, true);
    controller.advance(0.75f);
    controller.advance(0.75f);
    EXPECT_NEAR(controller.scene().seconds, 1.5f, 1e-6f);
    controller.onKey({Key::Space});
    controller.advance(1.0f);
    EXPECT_NEAR(controller.scene().seconds, 1.5f, 1e-6f) << "paused";
    controller.onKey({Key::Period});
    EXPECT_NEAR(controller.scene().seconds, 1.5f + kAnimationStepSeconds, 1e-6f);
  }
}

}  // namespace
}  // namespace celvk

namespace celvk {
namespace {

// Ctrl+T turns the camera about its target like celvk-render's --turntable: a quarter of the
// turn's seconds is a quarter turn, a whole one is the start again; a drag meanwhile
// becomes the new start; off, the camera stays where it is.
TEST(DemoController, TheTurntableTurnsTheCameraAsCelvkRenderDoes) {
  DemoController controller = makeController();
  const Camera start = controller.scene().camera;
  const float radius = glm::length(start.eye - start.target);
  EXPECT_EQ(controller.onKey({letterKey('T'), false, true}), DemoAction::None);
  ASSERT_TRUE(controller.state().turntable);
  EXPECT_EQ(controller.state().turntableSeconds, 8.0f);
  controller.advance(2.0f);
  const Camera quarter = controller.scene().camera;
  EXPECT_NEAR(glm::length(quarter.eye - quarter.target), radius, 1e-4f);
  const auto level = [](glm::vec3 v) { return glm::vec3(v.x, 0.0f, v.z); };
  EXPECT_NEAR(glm::dot(level(quarter.eye - quarter.target), level(start.eye - start.target)), 0.0f,
              1e-3f)
      << "a quarter turn in 2 of 8 seconds";
  EXPECT_EQ(quarter.eye, turntableCamera(start, 8.0f, 2.0f).eye);
  controller.advance(6.0f);
  EXPECT_NEAR(glm::distance(controller.scene().camera.eye, start.eye), 0.0f, 1e-4f);

  controller.onDrag(MouseButton::Left, 40.0, 0.0);
  const Camera dragged = controller.scene().camera;
  controller.advance(4.0f);
  EXPECT_EQ(controller.scene().camera.eye, turntableCamera(dragged, 8.0f, 4.0f).eye)
      << "half a turn from where the drag left it";

  controller.onKey({letterKey('T'), false, true});
  EXPECT_FALSE(controller.state().turntable);
  const Camera stopped = controller.scene().camera;
  controller.advance(1.0f);
  EXPECT_EQ(controller.scene().camera.eye, stopped.eye);
}

// Record's clock: frame k at k / fps from the state it started in, set rather than summed,
// so a recording's frame is celvk-render's --sequence frame at that time.
TEST(DemoController, ARecordingsClockIsSetNotAccumulated) {
  DemoController controller = makeController();
  controller.onKey({letterKey('T'), false, true});
  EXPECT_EQ(controller.onKey({letterKey('R'), false, true}), DemoAction::Record);
  controller.advance(1.3f);  // the live turn so far is not the recording's start
  const Camera start = controller.scene().camera;
  controller.startClockAt0();
  EXPECT_EQ(controller.scene().seconds, 0.0f);
  for (const std::uint32_t k : {1u, 7u, 23u}) {
    controller.setClock(float(k) / 24.0f);
    EXPECT_EQ(controller.scene().camera.eye, turntableCamera(start, 8.0f, float(k) / 24.0f).eye);
    EXPECT_EQ(controller.scene().seconds, float(k) / 24.0f);
  }
}

}  // namespace
}  // namespace celvk
