// celvk-demo's tuning overlay end to end under Xvfb: shown by default and hidden by F2, left
// out of screenshots and in the window's capture on both present paths (split view, resized
// to 1x1 and back); clicks through the X server on its controls do what the keys do, and
// keys move its controls; the saved scene renders in celvk-render as the demo's screenshot,
// and a recording as celvk-render's sequence of the scene written beside it.
// Validation (with synchronization validation) is on in every run: exit code 0 means zero
// messages.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/io/animated_image.h"
#include "tests/demo/demo_test_fixture.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

class OverlayTest : public DemoWindowTest {
 protected:
  // The overlay's controls as the script's overlay-layout wrote them.
  nlohmann::json layout(const std::string& name) const {
    return nlohmann::json::parse(slurp(file(name)))["controls"];
  }
  // "X,Y": the middle of a control, where a click lands on it.
  static std::string centreOf(const nlohmann::json& controls, const std::string& label) {
    const nlohmann::json& rect = controls.at(label).at("rect");
    const int x = int((rect[0].get<double>() + rect[2].get<double>()) / 2.0);
    const int y = int((rect[1].get<double>() + rect[3].get<double>()) / 2.0);
    return std::to_string(x) + "," + std::to_string(y);
  }
};

TEST_F(OverlayTest, ShownByDefaultHiddenByF2AndLeftOutOfScreenshots) {
  for (const std::string path : {"x11-shm", "swapchain --present-mode immediate"}) {
    SCOPED_TRACE(path);
    const std::string name = path.substr(0, path.find(' '));
    const auto png = [&](const std::string& what) { return file(name + "-" + what + ".png"); };
    writeText("script.txt", "2 key Tab\n3 resize 1x1\n5 resize 400x300\n8 screenshot " +
                                png("shown-frame").string() + "\n8 capture " +
                                png("shown-window").string() + "\n9 key F2\n11 screenshot " +
                                png("hidden-frame").string() + "\n11 capture " +
                                png("hidden-window").string() + "\n12 quit\n");
    const ProcessResult result = runDemo("--size 400x300 --present-path " + path + " --script '" +
                                         file("script.txt").string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const RgbaImage shownFrame = screenshot(name + "-shown-frame.png");
    const RgbaImage shownWindow = screenshot(name + "-shown-window.png");
    const RgbaImage hiddenFrame = screenshot(name + "-hidden-frame.png");
    const RgbaImage hiddenWindow = screenshot(name + "-hidden-window.png");
    ASSERT_EQ(shownWindow.width, 400u);
    ASSERT_EQ(shownWindow.height, 300u);
    // The panel covers much of a 400x300 window, across both halves of the split view.
    EXPECT_GT(differingPixels(shownFrame, shownWindow), 20000u) << "the overlay is not shown";
    RgbaImage rightFrame = shownFrame, rightWindow = shownWindow;
    for (std::uint32_t y = 0; y < 300; ++y)
      for (std::uint32_t x = 0; x < 200; ++x)
        for (int c = 0; c < 4; ++c)
          rightFrame.pixels[(y * 400 + x) * 4 + c] = rightWindow.pixels[(y * 400 + x) * 4 + c] = 0;
    EXPECT_GT(differingPixels(rightFrame, rightWindow), 2000u) << "not drawn over the right view";
    EXPECT_EQ(differingPixels(hiddenFrame, hiddenWindow), 0u) << "F2 does not hide the overlay";
    EXPECT_EQ(differingPixels(shownFrame, hiddenFrame), 0u) << "a screenshot has the overlay";
    EXPECT_GT(statsOf(shownFrame, 0, 200).objectPixels, 1000u);
    EXPECT_GT(statsOf(shownFrame, 200, 400).objectPixels, 1000u);
  }
}

TEST_F(OverlayTest, ClicksOnControlsDoWhatTheKeysDoAndKeysMoveTheControls) {
  const std::string flags = "--size 800x700 --model builtin:knot";
  // Where the controls are (the panel's layout is the same on every run of one size), and
  // the M slider following the = key.
  writeText("layout.txt", "3 overlay-layout " + file("layout.json").string() +
                              "\n4 key =\n6 overlay-layout " + file("after-key.json").string() +
                              "\n7 quit\n");
  ProcessResult result = runDemo(flags + " --script '" + file("layout.txt").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json before = layout("layout.json"), after = layout("after-key.json");
  EXPECT_EQ(before.at("M (bands)").at("value"), "4");
  EXPECT_EQ(after.at("M (bands)").at("value"), "5") << "the = key does not move the M slider";
  EXPECT_EQ(before.at("Lighting").at("value"), "on");
  EXPECT_EQ(before.at("Outline").at("value"), "off");
  // The diffuse colour's red field: the first of three beside the label.
  const nlohmann::json& diffuse = before.at("Material diffuse").at("rect");
  const std::string redField =
      std::to_string(int(diffuse[0].get<double>()) + 15) + "," +
      std::to_string(int((diffuse[1].get<double>() + diffuse[3].get<double>()) / 2));

  // The lighting and outline check boxes clicked through the X server, and the material's
  // red dragged up (no key does that)...
  result = runProgram(CELVK_XVFB_RUN,
                      xvfbRunFlags() + "bash '" + std::string(CELVK_CLICK_SCRIPT) + "' '" +
                          std::string(CELVK_DEMO_EXE) + "' '" + folder_.string() + "' '" + flags +
                          "' " + centreOf(before, "Lighting") + " " + centreOf(before, "Outline") +
                          " " + redField + "+120",
                      "CELVK_VALIDATION=1", folder_ / "run");
  ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
  // ...and their keys, L and O, pressed instead.
  writeText("keys.txt", "2 key L\n3 screenshot " + file("key-l.png").string() +
                            "\n4 key O\n5 screenshot " + file("key-l-o.png").string() +
                            "\n6 quit\n");
  result = runDemo(flags + " --script '" + file("keys.txt").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;

  const RgbaImage start = screenshot("celvk-screenshot-0000.png");
  const RgbaImage clickedLighting = screenshot("celvk-screenshot-0001.png");
  const RgbaImage clickedOutline = screenshot("celvk-screenshot-0002.png");
  EXPECT_GT(differingPixels(start, clickedLighting), 1000u) << "the click changed nothing";
  EXPECT_EQ(differingPixels(clickedLighting, screenshot("key-l.png")), 0u)
      << "clicking Lighting is not what L does";
  EXPECT_GT(differingPixels(clickedLighting, clickedOutline), 100u) << "the click changed nothing";
  EXPECT_EQ(differingPixels(clickedOutline, screenshot("key-l-o.png")), 0u)
      << "clicking Outline is not what O does";
  // Lighting off, the knot is drawn in its diffuse colour: the drag made it redder.
  const RgbaImage dragged = screenshot("celvk-screenshot-0003.png");
  EXPECT_GT(statsOf(dragged).meanObjectColour.r, statsOf(clickedOutline).meanObjectColour.r + 20.0)
      << "dragging the material's red did not change the picture";
}

// A path typed into the ramp's field goes to the field, not to the keys (its letters are
// keys: o is the outline, m the band factor, p the pipeline), and Load draws with the ramp as
// --ramp FILE does.
TEST_F(OverlayTest, TypedKeysGoToTheRampFieldAndLoadUsesTheRamp) {
  RgbaImage ramp;
  ramp.width = 4;
  ramp.height = 1;
  ramp.pixels = {40, 40, 40, 255, 110, 110, 110, 255, 180, 180, 180, 255, 255, 255, 255, 255};
  const std::filesystem::path rampFile = file("my-ramp.png");
  writePng(rampFile, ramp);
  const std::string flags = "--size 800x700 --model builtin:knot";
  writeText("layout.txt", "3 overlay-layout " + file("layout.json").string() + "\n4 quit\n");
  ProcessResult result = runDemo(flags + " --script '" + file("layout.txt").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json controls = layout("layout.json");
  result = runProgram(CELVK_XVFB_RUN,
                      xvfbRunFlags() + "bash '" + std::string(CELVK_CLICK_SCRIPT) + "' '" +
                          std::string(CELVK_DEMO_EXE) + "' '" + folder_.string() + "' '" + flags +
                          "' " + centreOf(controls, "Ramp image") + " 'type:" + rampFile.string() +
                          "' " + centreOf(controls, "Load ramp"),
                      "CELVK_VALIDATION=1", folder_ / "run");
  ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("celvk-demo: screenshot"), std::string::npos) << result.out;
  writeText("keys.txt", "3 screenshot " + file("ramp-flag.png").string() + "\n4 quit\n");
  result = runDemo(flags + " --ramp '" + rampFile.string() + "' --script '" +
                   file("keys.txt").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;

  const RgbaImage start = screenshot("celvk-screenshot-0000.png");
  EXPECT_EQ(differingPixels(start, screenshot("celvk-screenshot-0002.png")), 0u)
      << "a key typed into the field changed the picture";
  const RgbaImage loaded = screenshot("celvk-screenshot-0003.png");
  EXPECT_GT(differingPixels(start, loaded), 1000u) << "Load changed nothing";
  EXPECT_EQ(differingPixels(loaded, screenshot("ramp-flag.png")), 0u)
      << "the loaded ramp is not --ramp's";
}

// Keys and drags change M, the outline, toon options and the camera; the saved scene file,
// rendered by celvk-render at the window's size, is the demo's screenshot, and the demo
// opens it again with the same picture.
TEST_F(OverlayTest, ASavedSceneRendersAsTheScreenshot) {
  // The knot, and where the shared assets are, the textured Duck (its materials are saved
  // through "materials", which keeps the textures) with its light made a spot.
  std::vector<std::pair<std::string, std::string>> models{{"knot", "builtin:knot"}};
  const char* fromEnvironment = std::getenv("CELVK_ASSETS_DIR");
  const std::filesystem::path assets =
      fromEnvironment && *fromEnvironment ? fromEnvironment : CELVK_ASSETS_DIR;
  const std::filesystem::path duck = assets / "Duck/glTF-Binary/Duck.glb";
  if (std::filesystem::exists(duck))
    models.push_back({"duck", duck.string()});
  else
    std::cout << "[ SKIPPED  ] the Duck: " << duck << " is absent (set CELVK_ASSETS_DIR)\n";
  const std::string size = "480x360";
  for (const auto& [name, model] : models) {
    SCOPED_TRACE(name);
    const auto path = [&](const std::string& what) { return file(name + "-" + what).string(); };
    writeText(name + ".txt",
              "2 key =\n2 key =\n3 key O\n3 key Shift+O\n3 key Z\n4 key U\n4 key I\n" +
                  std::string(name == "duck" ? "4 key T\n" : "") +
                  "5 drag left 40 -15\n5 scroll 1\n6 key Y\n8 screenshot " + path("demo.png") +
                  "\n8 save-scene " + path("saved.json") + "\n9 quit\n");
    ProcessResult result = runDemo("--size " + size + " --model '" + model + "' --script '" +
                                   file(name + ".txt").string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("scene saved " + path("saved.json")), std::string::npos)
        << result.out;

    result = runProgram(CELVK_RENDER_EXE,
                        "--scene '" + path("saved.json") + "' --size " + size + " --out '" +
                            path("render.png") + "'",
                        "CELVK_VALIDATION=1", folder_ / "run");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const RgbaImage demo = screenshot(name + "-demo.png");
    EXPECT_GT(statsOf(demo).objectPixels, 5000u);
    const ImageDifference rendered = compareImages(readImage(path("render.png")), demo);
    EXPECT_TRUE(rendered.sizesMatch);
    EXPECT_LE(rendered.differingFraction, kMaxDifferingFraction)
        << rendered.differingPixels << " pixels differ";

    writeText(name + "-reopen.txt", "3 screenshot " + path("reopened.png") + "\n4 quit\n");
    result = runDemo("--size " + size + " --scene '" + path("saved.json") + "' --script '" +
                     file(name + "-reopen.txt").string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const ImageDifference reopened = compareImages(screenshot(name + "-reopened.png"), demo);
    EXPECT_LE(reopened.differingFraction, kMaxDifferingFraction)
        << reopened.differingPixels << " pixels differ";
  }
}

// Record (the script's record event, and Ctrl+R with the panel's settings, which its button
// makes the same request with)
// with the live turntable on (Ctrl+T): a WebP whose frames are, to the pixel budget of the
// other comparisons, celvk-render's --sequence from the scene file written beside it; a
// GIF after it, the script held until the first is written.
TEST_F(OverlayTest, ARecordingIsCelvkRendersSequenceOfItsScene) {
  const std::string webp = file("turn.webp").string(), gif = file("short.gif").string();
  // Ctrl+R last: the panel's settings (4 s at 24 fps, GIF), numbered in --screenshot-dir.
  writeText("record.txt", "2 key Ctrl+T\n3 record 1 " + webp + " 8\n3 record 0.5 " + gif +
                              " 10\n3 key Ctrl+R\n4 quit\n");
  ProcessResult result =
      runDemo("--size 240x180 --model builtin:knot --screenshot-dir '" + folder_.string() +
              "' --script '" + file("record.txt").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string scene = file("turn.scene.json").string();
  EXPECT_NE(result.out.find("celvk-demo: recording " + webp + " (8 frames at 8 fps; its scene " +
                            scene + ")"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("celvk-demo: recording " + gif + " (5 frames at 10 fps"),
            std::string::npos)
      << result.out;

  const std::string rendered = file("rendered.webp").string();
  result = runProgram(CELVK_RENDER_EXE,
                      "--scene '" + scene + "' --size 240x180 --fps 8 --duration 0.875 --quiet " +
                          "--sequence '" + rendered + "'",
                      "CELVK_VALIDATION=1", folder_ / "run");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const AnimatedImage recorded = readAnimatedImage(webp), expected = readAnimatedImage(rendered);
  ASSERT_EQ(recorded.frames.size(), 8u);
  ASSERT_EQ(expected.frames.size(), 8u);
  EXPECT_NEAR(recorded.fps, 8.0, 1e-6);
  EXPECT_EQ(recorded.loopCount, 0);
  for (std::size_t k = 0; k < 8; ++k) {
    const ImageDifference difference = compareImages(expected.frames[k], recorded.frames[k]);
    EXPECT_LE(difference.differingFraction, kMaxDifferingFraction)
        << "frame " << k << ": " << difference.differingPixels << " pixels differ";
  }
  EXPECT_GT(differingPixels(recorded.frames[0], recorded.frames[4]), 1000u)
      << "half a second of an 8-second turn moves the knot";

  const AnimatedImage shortGif = readAnimatedImage(gif);
  EXPECT_EQ(shortGif.frames.size(), 5u);
  EXPECT_NEAR(shortGif.fps, 10.0, 1e-6);
  EXPECT_TRUE(std::filesystem::exists(file("short.scene.json")));

  const AnimatedImage fromKey = readAnimatedImage(file("celvk-recording-0000.gif"));
  EXPECT_EQ(fromKey.frames.size(), 96u);
  EXPECT_NEAR(fromKey.fps, 25.0, 1e-6) << "24 fps as GIF's nearest delay, 4 hundredths";
  EXPECT_TRUE(std::filesystem::exists(file("celvk-recording-0000.scene.json")));
}

TEST_F(OverlayTest, ASceneThatCannotBeWrittenIsOneLineAndNoFile) {
  const std::filesystem::path target = file("missing-folder") / "saved.json";
  writeText("script.txt", "2 save-scene " + target.string() + "\n3 quit\n");
  const ProcessResult result =
      runDemo("--size 160x120 --script '" + file("script.txt").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.err;  // the demo goes on; the panel says it too
  EXPECT_NE(result.err.find(target.string()), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(file("missing-folder")));
}

TEST_F(OverlayTest, TheBenchmarkTimesTheOverlayOnlyWhenAskedFor) {
  for (const bool on : {true, false}) {
    SCOPED_TRACE(on ? "--overlay on" : "default");
    const ProcessResult result = runDemo(std::string("--benchmark --frames 10 --warmup 2 ") +
                                         "--size 320x180" + (on ? " --overlay on" : ""));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.out.find("\n  overlay ") != std::string::npos, on) << result.out;
  }
  const ProcessResult bad = runDemo("--overlay maybe");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--overlay: expected on or off, not 'maybe'"), std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace celvk::test
