// celvk-demo's flags and its script format, without a window: defaults, the flags shared with
// celvk-render, the window's own flags, and one-line errors naming the flag or file:line.
#include <gtest/gtest.h>

#include "apps/demo/demo_options.h"
#include "apps/demo/demo_scene.h"
#include "apps/demo/demo_script.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

std::string demoUsageError(const std::vector<std::string>& arguments) {
  try {
    parseDemoOptions(arguments);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no UsageError";
  return {};
}

std::string scriptError(const std::string& text) {
  try {
    parseScript(text, "s.txt");
  } catch (const std::exception& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

TEST(DemoOptions, Defaults) {
  const DemoOptions options = parseDemoOptions({});
  EXPECT_EQ(options.models, defaultDemoModels());
  EXPECT_EQ(options.render.size.width, 1280u);
  EXPECT_EQ(options.render.size.height, 720u);
  EXPECT_EQ(options.presentMode, PresentMode::Fifo);
  EXPECT_FALSE(options.compare);
  EXPECT_EQ(options.compareShadings[0], Shading::Gouraud);
  EXPECT_EQ(options.compareShadings[1], Shading::Cel);
  EXPECT_EQ(options.exitAfter, 0u);  // runs until the user quits
  EXPECT_FALSE(options.benchmark);
}

TEST(DemoOptions, ModelsAccumulateInOrder) {
  const DemoOptions options =
      parseDemoOptions({"--model", "builtin:knot", "--model=builtin:cube", "--levels", "3"});
  EXPECT_EQ(options.models, (std::vector<std::string>{"builtin:knot", "builtin:cube"}));
  EXPECT_EQ(options.render.levels, 3u);
  EXPECT_NE(demoUsageError({"--model", "builtin:nothing"}).find("--model"), std::string::npos);
}

TEST(DemoOptions, SharedFlagsMeanWhatTheyMeanInCelvkRender) {
  const DemoOptions options = parseDemoOptions(
      {"--pipeline", "phong", "--size", "320x200", "--outline", "--outline-width", "3"});
  EXPECT_EQ(options.render.shading, Shading::Phong);
  EXPECT_EQ(options.render.size.width, 320u);
  EXPECT_TRUE(options.render.outline.enabled);
  EXPECT_FLOAT_EQ(options.render.outline.widthPixels, 3.0f);
  EXPECT_TRUE(options.render.pipelineCache);
  EXPECT_FALSE(parseDemoOptions({"--no-pipeline-cache"}).render.pipelineCache);
  EXPECT_NE(demoUsageError({"--levels", "0"}).find("--levels"), std::string::npos);
}

TEST(DemoOptions, CompareAndPresentMode) {
  const DemoOptions options =
      parseDemoOptions({"--compare", "flat,phong", "--present-mode", "mailbox"});
  EXPECT_TRUE(options.compare);
  EXPECT_EQ(options.compareShadings[0], Shading::Flat);
  EXPECT_EQ(options.compareShadings[1], Shading::Phong);
  EXPECT_EQ(options.presentMode, PresentMode::Mailbox);
  EXPECT_NE(demoUsageError({"--compare", "flat"}).find("--compare"), std::string::npos);
  EXPECT_NE(demoUsageError({"--compare", "flat,nope"}).find("--compare"), std::string::npos);
  EXPECT_NE(demoUsageError({"--present-mode", "vsync"}).find("--present-mode"), std::string::npos);
}

TEST(DemoOptions, PresentPath) {
  EXPECT_EQ(parseDemoOptions({}).presentPath, PresentPath::Auto);
  EXPECT_EQ(parseDemoOptions({"--present-path", "swapchain"}).presentPath, PresentPath::Swapchain);
  const DemoOptions shm =
      parseDemoOptions({"--present-path", "x11-shm", "--present-mode", "immediate"});
  EXPECT_EQ(shm.presentPath, PresentPath::X11Shm);
  const std::string unknown = demoUsageError({"--present-path", "wayland"});
  EXPECT_NE(unknown.find("--present-path: unknown present path 'wayland'"), std::string::npos)
      << unknown;
  // Shared memory shows each frame at once: the swapchain's waiting modes do not apply.
  for (const char* mode : {"fifo", "mailbox"})
    EXPECT_NE(demoUsageError({"--present-path", "x11-shm", "--present-mode", mode})
                  .find("--present-mode: fifo and mailbox are swapchain modes"),
              std::string::npos)
        << mode;
}

TEST(DemoOptions, BenchmarkDefaultsTurnVsyncOff) {
  const DemoOptions options = parseDemoOptions({"--benchmark"});
  EXPECT_TRUE(options.benchmark);
  EXPECT_EQ(options.presentMode, PresentMode::Immediate);
  EXPECT_EQ(options.render.frames, 300u);
  EXPECT_EQ(options.render.warmup, 60u);
  const DemoOptions chosen = parseDemoOptions(
      {"--benchmark", "--frames", "10", "--warmup", "2", "--present-mode", "fifo"});
  EXPECT_EQ(chosen.render.frames, 10u);
  EXPECT_EQ(chosen.render.warmup, 2u);
  EXPECT_EQ(chosen.presentMode, PresentMode::Fifo);
  EXPECT_NE(demoUsageError({"--warmup", "5"}).find("--benchmark"), std::string::npos);
  EXPECT_EQ(parseDemoOptions({"--profile", "p.json", "--warmup", "3"}).render.warmup, 3u);
  EXPECT_NE(demoUsageError({"--headless", "--benchmark"}).find("--benchmark"), std::string::npos);
}

// The tuning overlay shows unless asked otherwise; a benchmark measures the picture alone
// unless --overlay on asks for the overlay too.
TEST(DemoOptions, OverlayIsShownUnlessOffOrBenchmarking) {
  EXPECT_FALSE(parseDemoOptions({}).overlay.has_value());
  EXPECT_TRUE(parseDemoOptions({}).overlayShown());
  EXPECT_EQ(parseDemoOptions({"--overlay", "on"}).overlay, std::optional<bool>(true));
  EXPECT_EQ(parseDemoOptions({"--overlay=off"}).overlay, std::optional<bool>(false));
  EXPECT_FALSE(parseDemoOptions({"--overlay", "off"}).overlayShown());
  EXPECT_FALSE(parseDemoOptions({"--benchmark"}).overlayShown());
  EXPECT_TRUE(parseDemoOptions({"--benchmark", "--overlay", "on"}).overlayShown());
  EXPECT_TRUE(parseDemoOptions({"--overlay", "on", "--benchmark"}).overlayShown())
      << "the order of the flags does not matter";
  const std::string maybe = demoUsageError({"--overlay", "maybe"});
  EXPECT_NE(maybe.find("--overlay"), std::string::npos) << maybe;
  EXPECT_NE(maybe.find("'maybe'"), std::string::npos) << maybe;
  EXPECT_EQ(maybe.find('\n'), std::string::npos) << maybe;
  EXPECT_NE(demoUsageError({"--overlay", "On"}).find("--overlay"), std::string::npos);
}

TEST(DemoOptions, FramesWithoutBenchmarkQuitsAfterThem) {
  EXPECT_EQ(parseDemoOptions({"--frames", "12"}).exitAfter, 12u);
}

TEST(DemoOptions, SceneExcludesModelFlags) {
  EXPECT_NE(demoUsageError({"--scene", "a.json", "--model", "builtin:knot"}).find("--model"),
            std::string::npos);
  EXPECT_TRUE(parseDemoOptions({"--scene", "a.json"}).models.empty());
}

TEST(DemoOptions, ShaderSourceAndOutlineMode) {
  EXPECT_TRUE(parseDemoOptions({}).shaderSource.empty()) << "empty: the source tree's shaders/";
  EXPECT_EQ(parseDemoOptions({"--shader-source", "/tmp/glsl"}).shaderSource, "/tmp/glsl");
  EXPECT_NE(demoUsageError({"--shader-source", ""}).find("--shader-source"), std::string::npos);
  const DemoOptions hull = parseDemoOptions(
      {"--outline-mode", "hull", "--outline-width", "0.1", "--outline-width-units", "world"});
  EXPECT_EQ(hull.render.outline.mode, OutlineMode::Hull);
  EXPECT_FLOAT_EQ(hull.render.outline.widthWorld, 0.1f);
  EXPECT_NE(demoUsageError({"--outline-width", "0.1"}).find("--outline-width"), std::string::npos);
  EXPECT_NE(demoUsage().find("--shader-source"), std::string::npos);
}

TEST(DemoOptions, DirectionalLightAndShadowFlags) {
  const DemoOptions sun = parseDemoOptions({"--light-dir", "0,-1,-1", "--shadows"});
  EXPECT_EQ(sun.render.lightDirection, glm::vec3(0, -1, -1));
  EXPECT_TRUE(sun.render.shadows.enabled);
  const DemoScene built = buildDemoScene(sun, 16.0f / 9.0f);
  ASSERT_EQ(built.scene.lights.size(), 1u);
  EXPECT_EQ(built.scene.lights[0].type, LightType::Directional);
  EXPECT_EQ(built.scene.lights[0].direction, glm::vec3(0, -1, -1));
  EXPECT_FALSE(built.state.lightFollowsModel) << "the sun keeps the direction given";
  EXPECT_TRUE(built.state.shadows.enabled);
  const DemoOptions filtered = parseDemoOptions({"--shadow-pcf", "5", "--shadow-resolution=512"});
  EXPECT_EQ(buildDemoScene(filtered, 1.0f).state.shadows,
            (ShadowSettings{.enabled = true, .resolution = 512, .pcf = 5}));
  EXPECT_FALSE(buildDemoScene(parseDemoOptions({}), 1.0f).state.shadows.enabled);
  EXPECT_NE(demoUsageError({"--light-dir", "0,0,0"}).find("--light-dir"), std::string::npos);
  EXPECT_NE(demoUsageError({"--shadow-pcf", "4"}).find("--shadow-pcf"), std::string::npos);
  const std::string both = demoUsageError({"--light-pos", "1,2,3", "--light-dir", "0,-1,0"});
  EXPECT_NE(both.find("--light-dir: not used with --light-pos"), std::string::npos) << both;
  EXPECT_NE(demoUsageError({"--scene", "a.json", "--light-dir", "0,-1,0"}).find("--scene"),
            std::string::npos);
}

// A scene file's "shadows" start the demo with them, unless a shadow flag replaces them.
TEST(DemoOptions, SceneFileShadowsStartTheDemo) {
  const std::string scene = (test_support::scenesDir() / "shadows.json").string();
  const DemoScene fromFile = buildDemoScene(parseDemoOptions({"--scene", scene}), 16.0f / 9.0f);
  EXPECT_TRUE(fromFile.state.shadows.enabled);
  EXPECT_EQ(fromFile.scene.lights[0].type, LightType::Directional);
  const DemoScene replaced =
      buildDemoScene(parseDemoOptions({"--scene", scene, "--shadow-pcf", "3"}), 1.0f);
  EXPECT_TRUE(replaced.state.shadows.enabled);
  EXPECT_EQ(replaced.state.shadows.pcf, 3u);
  const DemoController controller(fromFile.scene, fromFile.state, 16.0f / 9.0f,
                                  fromFile.modelsFromFlags);
  EXPECT_TRUE(controller.frameSettings(controller.state().shading).shadows.enabled);
}

TEST(DemoOptions, HelpHasFlagsAndKeys) {
  const std::string usage = demoUsage();
  for (const char* text :
       {"--model", "--compare", "--benchmark", "--script", "--present-mode", "Keys:", "Shift+N",
        "F12", "wireframe", "--light-dir", "--shadows", "--shadow-resolution", "--shadow-pcf",
        "--shadow-bias", "Shift+S", "point / spot / directional", "--overlay", "F2", "Ctrl+S"})
    EXPECT_NE(usage.find(text), std::string::npos) << text;
}

TEST(DemoScript, ParsesEveryEventSortedByFrame) {
  const std::vector<ScriptEvent> events = parseScript(
      "# test\n"
      "20 screenshot out/a.png\n"
      "21 capture out/w.png\n"
      "\n"
      "10 key Shift+N   # previous model\n"
      "10 drag right 4.5 -2\n"
      "11 scroll -1\n"
      "12 resize 64x32\n"
      "30 quit\n",
      "s.txt");
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::Key);
  EXPECT_EQ(events[0].frame, 10u);
  EXPECT_EQ(events[0].chord, (KeyChord{letterKey('N'), true}));
  EXPECT_EQ(events[1].kind, ScriptEvent::Kind::Drag);  // same frame: file order
  EXPECT_EQ(events[1].button, MouseButton::Right);
  EXPECT_DOUBLE_EQ(events[1].dx, 4.5);
  EXPECT_DOUBLE_EQ(events[1].dy, -2.0);
  EXPECT_EQ(events[2].kind, ScriptEvent::Kind::Scroll);
  EXPECT_DOUBLE_EQ(events[2].dy, -1.0);
  EXPECT_EQ(events[3].kind, ScriptEvent::Kind::Resize);
  EXPECT_EQ(events[3].size.width, 64u);
  EXPECT_EQ(events[4].kind, ScriptEvent::Kind::Screenshot);
  EXPECT_EQ(events[4].path, "out/a.png");
  EXPECT_EQ(events[5].kind, ScriptEvent::Kind::Capture);
  EXPECT_EQ(events[5].path, "out/w.png");
  EXPECT_EQ(events[6].kind, ScriptEvent::Kind::Quit);
}

// The overlay's events: the scene saved as Ctrl+S saves it, and the controls' rectangles for
// tests that click them; Ctrl chords as keys.
TEST(DemoScript, ParsesSaveSceneOverlayLayoutAndCtrlKeys) {
  const std::vector<ScriptEvent> events = parseScript(
      "5 save-scene out/s.json\n"
      "6 overlay-layout out/l.json  # after a frame was drawn\n"
      "7 key Ctrl+S\n"
      "8 key F2\n",
      "s.txt");
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::SaveScene);
  EXPECT_EQ(events[0].frame, 5u);
  EXPECT_EQ(events[0].path, "out/s.json");
  EXPECT_EQ(events[1].kind, ScriptEvent::Kind::OverlayLayout);
  EXPECT_EQ(events[1].path, "out/l.json");
  EXPECT_EQ(events[2].kind, ScriptEvent::Kind::Key);
  EXPECT_EQ(events[2].chord, (KeyChord{letterKey('S'), false, true}));
  EXPECT_EQ(events[3].chord, (KeyChord{Key::F2}));
}

// face-shadow FILE loads a threshold map as the overlay's Load does; it takes one path.
TEST(DemoScript, FaceShadowTakesOneMap) {
  const std::vector<ScriptEvent> events = parseScript("4 face-shadow face.png\n", "s.txt");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::FaceShadow);
  EXPECT_EQ(events[0].frame, 4u);
  EXPECT_EQ(events[0].path, "face.png");
  EXPECT_NE(scriptError("4 face-shadow").find("FRAME face-shadow FILE"), std::string::npos);
  EXPECT_NE(scriptError("4 face-shadow a.png b.png").find("FRAME face-shadow FILE"),
            std::string::npos);
}

TEST(DemoScript, SaveSceneAndOverlayLayoutNeedOnePath) {
  for (const char* kind : {"save-scene", "overlay-layout"}) {
    SCOPED_TRACE(kind);
    const std::string usage = std::string("FRAME ") + kind + " FILE.json";
    for (const std::string& text : {"1 key P\n3 " + std::string(kind),
                                    "1 key P\n3 " + std::string(kind) + " a.json b.json"}) {
      const std::string error = scriptError(text);
      EXPECT_EQ(error.rfind("s.txt:2: ", 0), 0u) << error;
      EXPECT_NE(error.find(usage), std::string::npos) << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
  }
  // A misspelt event names the ones there are, the new ones among them.
  const std::string unknown = scriptError("1 save-sceen a.json");
  for (const char* kind : {"save-scene", "overlay-layout", "capture", "quit"})
    EXPECT_NE(unknown.find(kind), std::string::npos) << unknown;
}

TEST(DemoScript, ErrorsNameFileAndLine) {
  EXPECT_EQ(scriptError("1 key P\nx key P\n").rfind("s.txt:2: ", 0), 0u);
  EXPECT_NE(scriptError("1 key NoSuchKey").find("unknown key"), std::string::npos);
  EXPECT_NE(scriptError("1 jump").find("unknown event"), std::string::npos);
  EXPECT_NE(scriptError("1 drag left 1").find("drag"), std::string::npos);
  EXPECT_NE(scriptError("1 drag sideways 1 2").find("mouse button"), std::string::npos);
  EXPECT_NE(scriptError("1 resize 0x5").find("size"), std::string::npos);
  EXPECT_NE(scriptError("1").find("missing event"), std::string::npos);
  EXPECT_NE(scriptError("1 quit now").find("FRAME quit"), std::string::npos);
  EXPECT_NE(scriptError("1 capture").find("FRAME capture FILE.png"), std::string::npos);
  for (const char* text : {"x key P", "1 key", "1 scroll up"})
    EXPECT_EQ(scriptError(text).find('\n'), std::string::npos) << text;
}

TEST(DemoScript, MissingFileIsOneLine) {
  try {
    loadScript("/nonexistent/script.txt");
    FAIL() << "no error";
  } catch (const std::exception& error) {
    EXPECT_EQ(std::string(error.what()).rfind("/nonexistent/script.txt: ", 0), 0u);
  }
}

}  // namespace
}  // namespace celvk

namespace celvk {
namespace {

// record SECONDS FILE.gif|FILE.webp [FPS]: the frame rate defaults to 24; the file must be
// one Record can write; each mistake names the line.
TEST(DemoScript, RecordTakesSecondsAnAnimatedFileAndARate) {
  const std::vector<ScriptEvent> events =
      parseScript("4 record 2.5 out/t.webp 12\n5 record 1 out/t.GIF\n", "s.txt");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::Record);
  EXPECT_EQ(events[0].seconds, 2.5f);
  EXPECT_EQ(events[0].path, "out/t.webp");
  EXPECT_EQ(events[0].fps, 12u);
  EXPECT_EQ(events[1].fps, 24u);
  for (const auto& [text, problem] : std::vector<std::pair<std::string, std::string>>{
           {"3 record 2", "expected 'FRAME record SECONDS FILE.gif|FILE.webp [FPS]'"},
           {"3 record 0 t.gif", "'0' is not a number of seconds in (0, 3600]"},
           {"3 record 2 t.mp4", "'t.mp4' is not a .gif or .webp file"},
           {"3 record 2 t.gif 0", "'0' is not a frame rate in 1..240"}}) {
    EXPECT_EQ(scriptError(text), "s.txt:1: " + problem);
  }
}

}  // namespace
}  // namespace celvk
