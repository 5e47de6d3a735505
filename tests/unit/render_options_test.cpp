// Unit tests for celvk-render's flag parsing: the defaults, every flag in both the "--flag value"
// and "--flag=value" forms, one-line UsageError messages that name the flag, and the --help text.
// Pure CPU: parseRenderOptions never touches Vulkan.
#include "apps/common/render_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace celvk {
namespace {

using Arguments = std::vector<std::string>;

// The message of the UsageError that parsing `arguments` throws; fails the test if none.
std::string usageError(const Arguments& arguments) {
  try {
    parseRenderOptions(arguments);
  } catch (const UsageError& error) {
    return error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "not a UsageError: " << error.what();
    return {};
  }
  ADD_FAILURE() << "no error thrown";
  return {};
}

std::string joined(const Arguments& arguments) {
  std::string text;
  for (const std::string& argument : arguments) text += argument + " ";
  return text;
}

// The error names `flag`, contains each of `fragments`, and is a single line.
void expectUsageError(const Arguments& arguments, const std::string& flag,
                      const std::vector<std::string>& fragments = {}) {
  SCOPED_TRACE(joined(arguments));
  const std::string message = usageError(arguments);
  EXPECT_NE(message.find(flag), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string& fragment : fragments)
    EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' in " << message;
}

// --turntable takes a positive number of seconds a turn; --quiet takes nothing.
TEST(RenderOptions, TurntableAndQuiet) {
  const RenderOptions options =
      parseRenderOptions({"--turntable", "6", "--quiet", "--sequence", "turn", "--fps", "10"});
  ASSERT_TRUE(options.turntable);
  EXPECT_EQ(*options.turntable, 6.0f);
  EXPECT_TRUE(options.quiet);
  EXPECT_FALSE(parseRenderOptions({}).turntable);
  EXPECT_FALSE(parseRenderOptions({}).quiet);
  for (const char* bad : {"0", "-2", "abc", "inf", "nan"})
    expectUsageError({"--turntable", bad}, "--turntable", {"seconds"});
}

TEST(RenderOptions, Defaults) {
  const RenderOptions options = parseRenderOptions({});
  EXPECT_EQ(options.model, "builtin:knot");
  EXPECT_EQ(options.detail, 0u);
  EXPECT_EQ(options.shading, Shading::Cel);
  EXPECT_EQ(options.levels, 4u);
  EXPECT_EQ(options.size.width, 512u);
  EXPECT_EQ(options.size.height, 512u);
  EXPECT_EQ(options.out, "celvk-render.png");
  EXPECT_EQ(options.lightPosition, glm::vec3(2, 2, 3));
  EXPECT_EQ(options.lightDiffuse, glm::vec3(1, 1, 1));
  EXPECT_TRUE(options.device.empty());
  EXPECT_TRUE(options.shaderDir.empty());
  EXPECT_FALSE(options.validation);
  EXPECT_TRUE(options.pipelineCache);
  EXPECT_FALSE(options.help);
}

// Each flag with a non-default value, in the separate-argument form or the --flag=value form.
RenderOptions parseEveryFlag(bool inlineValues) {
  const std::vector<std::pair<std::string, std::string>> flagValues = {
      {"--model", "builtin:torus"},
      {"--detail", "17"},
      {"--pipeline", "gouraud"},
      {"--levels", "7"},
      {"--size", "640x480"},
      {"--out", "some dir/out.png"},
      {"--light-pos", "-1,2.5,3e1"},
      {"--light-diffuse", "0.5,0.25,1"},
      {"--material-diffuse", "0,1,0.75"},
      {"--background", "0.125,0,1"},
      {"--device", "llvmpipe"},
      {"--shader-dir", "/tmp/spirv"},
  };
  Arguments arguments;
  for (const auto& [flag, value] : flagValues) {
    if (inlineValues) {
      arguments.push_back(flag + "=" + value);
    } else {
      arguments.push_back(flag);
      arguments.push_back(value);
    }
  }
  arguments.push_back("--validation");
  arguments.push_back("--no-pipeline-cache");
  return parseRenderOptions(arguments);
}

void expectEveryFlagApplied(const RenderOptions& options) {
  EXPECT_EQ(options.model, "builtin:torus");
  EXPECT_EQ(options.detail, 17u);
  EXPECT_EQ(options.shading, Shading::Gouraud);
  EXPECT_EQ(options.levels, 7u);
  EXPECT_EQ(options.size.width, 640u);
  EXPECT_EQ(options.size.height, 480u);
  EXPECT_EQ(options.out, "some dir/out.png");
  EXPECT_EQ(options.lightPosition, glm::vec3(-1, 2.5f, 30));
  EXPECT_EQ(options.lightDiffuse, glm::vec3(0.5f, 0.25f, 1));
  EXPECT_EQ(options.materialDiffuse, glm::vec3(0, 1, 0.75f));
  EXPECT_EQ(options.background, glm::vec3(0.125f, 0, 1));
  EXPECT_EQ(options.device, "llvmpipe");
  EXPECT_EQ(options.shaderDir, "/tmp/spirv");
  EXPECT_TRUE(options.validation);
  EXPECT_FALSE(options.pipelineCache);
  EXPECT_FALSE(options.help);
}

TEST(RenderOptions, EveryFlagParsesItsValue) {
  expectEveryFlagApplied(parseEveryFlag(false));
}

TEST(RenderOptions, EveryFlagParsesItsInlineValue) {
  expectEveryFlagApplied(parseEveryFlag(true));
}

TEST(RenderOptions, ToonFlags) {
  EXPECT_EQ(parseRenderOptions({}).toon, ToonSettings{});
  const RenderOptions options = parseRenderOptions({"--pipeline", "cel-pixel", "--band-aa"});
  EXPECT_EQ(options.shading, Shading::CelPixel);
  EXPECT_TRUE(options.toon.bandAntialiasing);
  const RenderOptions highlights =
      parseRenderOptions({"--toon-specular-size", "12", "--toon-specular-softness=4", "--rim-width",
                          "0.2", "--rim-color", "1,0.5,0"});
  EXPECT_TRUE(highlights.toon.specular.enabled);  // implied by its settings
  EXPECT_EQ(highlights.toon.specular.sizeDegrees, 12.0f);
  EXPECT_EQ(highlights.toon.specular.softnessDegrees, 4.0f);
  EXPECT_TRUE(highlights.toon.rim.enabled);
  EXPECT_EQ(highlights.toon.rim.width, 0.2f);
  EXPECT_EQ(highlights.toon.rim.color, glm::vec3(1, 0.5f, 0));
  EXPECT_TRUE(parseRenderOptions({"--toon-specular"}).toon.specular.enabled);
  EXPECT_TRUE(parseRenderOptions({"--rim"}).toon.rim.enabled);
  expectUsageError({"--toon-specular-size", "91"}, "--toon-specular-size");
  expectUsageError({"--toon-specular-softness", "-1"}, "--toon-specular-softness");
  expectUsageError({"--rim-width", "1.5"}, "--rim-width");
  expectUsageError({"--rim-color", "2,0,0"}, "--rim-color");
  EXPECT_EQ(parseRenderOptions({"--debug-view", "depth"}).toon.debugView, DebugView::Depth);
  EXPECT_EQ(parseRenderOptions({"--debug-view=normals"}).toon.debugView, DebugView::Normals);
  expectUsageError({"--debug-view", "mask"}, "--debug-view", {"none, normals", "--outline-mask"});
  EXPECT_TRUE(isToonFlag("--debug-view"));
  EXPECT_TRUE(isToonFlag("--band-aa"));
  EXPECT_TRUE(isToonFlag("--rim-width"));
  EXPECT_TRUE(isToonFlag("--toon-specular"));
  EXPECT_FALSE(isToonFlag("--outline"));
}

TEST(RenderOptions, ShadeRampAndXToonFlags) {
  const RenderOptions shade = parseRenderOptions({"--shade-color", "0.2,0.1,0.3"});
  EXPECT_TRUE(shade.toon.shade.enabled);
  EXPECT_EQ(shade.toon.shade.color, glm::vec3(0.2f, 0.1f, 0.3f));
  EXPECT_FALSE(shade.toon.shade.override);
  EXPECT_TRUE(parseRenderOptions({"--shade-override"}).toon.shade.override);
  expectUsageError({"--shade-color", "2,0,0"}, "--shade-color");
  const RenderOptions ramp = parseRenderOptions({"--ramp", "ramp.png"});
  EXPECT_TRUE(ramp.toon.ramp);
  EXPECT_EQ(ramp.rampFile, "ramp.png");
  expectUsageError({"--ramp="}, "--ramp");
  const RenderOptions xtoon =
      parseRenderOptions({"--xtoon", "map.png", "--xtoon-axis", "n-dot-v", "--xtoon-power", "2.5"});
  EXPECT_TRUE(xtoon.toon.xtoon.enabled);
  EXPECT_EQ(xtoon.xtoonFile, "map.png");
  EXPECT_EQ(xtoon.toon.xtoon.axis, XToonAxis::NDotV);
  EXPECT_EQ(xtoon.toon.xtoon.power, 2.5f);
  const RenderOptions range = parseRenderOptions({"--xtoon-range", "1.5,20"});
  EXPECT_TRUE(range.toon.xtoon.enabled) << "implied, with the built-in map";
  EXPECT_EQ(range.toon.xtoon.nearDistance, 1.5f);
  EXPECT_EQ(range.toon.xtoon.farDistance, 20.0f);
  expectUsageError({"--xtoon-axis", "height"}, "--xtoon-axis");
  expectUsageError({"--xtoon-range", "2,1"}, "--xtoon-range");
  expectUsageError({"--xtoon-range", "0,1"}, "--xtoon-range");
  expectUsageError({"--xtoon-range", "3"}, "--xtoon-range");
  expectUsageError({"--xtoon-power", "-1"}, "--xtoon-power");
  for (const char* flag : {"--shade-color", "--shade-override", "--ramp", "--xtoon", "--xtoon-axis",
                           "--xtoon-range", "--xtoon-power"})
    EXPECT_TRUE(isToonFlag(flag)) << flag;
}

TEST(RenderOptions, LightDirectionMakesTheLightDirectional) {
  EXPECT_FALSE(parseRenderOptions({}).lightDirection);
  EXPECT_EQ(parseRenderOptions({"--light-dir", "0.5,-1,-0.25"}).lightDirection,
            glm::vec3(0.5f, -1, -0.25f));
  EXPECT_EQ(parseRenderOptions({"--light-dir=0,0,-1"}).lightDirection, glm::vec3(0, 0, -1));
  expectUsageError({"--light-dir", "0,0,0"}, "--light-dir", {"'0,0,0'", "zero vector"});
  expectUsageError({"--light-dir", "1e30,1e30,0"}, "--light-dir", {"too large to normalize"});
  expectUsageError({"--shadow-bias", "65"}, "--shadow-bias", {"'65'", "0..64"});
  expectUsageError({"--light-dir", "1,2"}, "--light-dir", {"three numbers"});
  expectUsageError({"--light-dir", "1,nan,0"}, "--light-dir");
  // A directional light has no position: both flags together are one error naming both.
  for (const Arguments& both : {Arguments{"--light-dir", "0,-1,0", "--light-pos", "1,2,3"},
                                Arguments{"--light-pos", "1,2,3", "--light-dir", "0,-1,0"}})
    expectUsageError(both, "--light-dir", {"--light-pos"});
  expectUsageError({"--scene", "s.json", "--light-dir", "0,-1,0"}, "--light-dir", {"--scene"});
}

TEST(RenderOptions, ShadowFlags) {
  EXPECT_EQ(parseRenderOptions({}).shadows, ShadowSettings{});
  EXPECT_TRUE(parseRenderOptions({"--shadows"}).shadows.enabled);
  const RenderOptions options =
      parseRenderOptions({"--shadow-resolution", "1024", "--shadow-pcf=5", "--shadow-bias", "0.5"});
  EXPECT_TRUE(options.shadows.enabled) << "implied by its settings";
  EXPECT_EQ(options.shadows.resolution, 1024u);
  EXPECT_EQ(options.shadows.pcf, 5u);
  EXPECT_EQ(options.shadows.bias, 0.5f);
  EXPECT_EQ(options.shadows.slopeBias, ShadowSettings{}.slopeBias);
  // The range ends.
  EXPECT_EQ(parseRenderOptions({"--shadow-resolution", "16"}).shadows.resolution, 16u);
  EXPECT_EQ(parseRenderOptions({"--shadow-resolution", "8192"}).shadows.resolution, 8192u);
  EXPECT_EQ(parseRenderOptions({"--shadow-bias", "0"}).shadows.bias, 0.0f);
  for (const char* pcf : {"1", "3", "5"})
    EXPECT_EQ(parseRenderOptions({"--shadow-pcf", pcf}).shadows.pcf, std::stoul(pcf));
  expectUsageError({"--shadow-resolution", "15"}, "--shadow-resolution", {"'15'", "16..8192"});
  expectUsageError({"--shadow-resolution", "8193"}, "--shadow-resolution", {"16..8192"});
  expectUsageError({"--shadow-resolution", "1024.5"}, "--shadow-resolution");
  expectUsageError({"--shadow-resolution", "-16"}, "--shadow-resolution");
  for (const char* pcf : {"0", "2", "4", "7", "3.0", "x"})
    expectUsageError({"--shadow-pcf", pcf}, "--shadow-pcf", {"1, 3 or 5"});
  expectUsageError({"--shadow-bias", "-0.5"}, "--shadow-bias", {"0..64"});
  expectUsageError({"--shadow-bias", "inf"}, "--shadow-bias");
  expectUsageError({"--shadow-bias", "nan"}, "--shadow-bias");
  expectUsageError({"--shadows=1"}, "--shadows", {"no value"});
  for (const char* flag : {"--shadows", "--shadow-resolution", "--shadow-pcf", "--shadow-bias"})
    EXPECT_TRUE(isShadowFlag(flag)) << flag;
  EXPECT_FALSE(isShadowFlag("--shade-color"));
  EXPECT_FALSE(isToonFlag("--shadows"));
  // Shadows are scene-wide settings, not the model's: a scene file takes them.
  EXPECT_TRUE(parseRenderOptions({"--scene", "s.json", "--shadows"}).shadows.enabled);
}

TEST(RenderOptions, EveryPipelineByName) {
  for (const ShadingInfo& info : kShadings) {
    EXPECT_EQ(parseRenderOptions({"--pipeline", std::string(info.name)}).shading, info.shading);
    EXPECT_EQ(parseRenderOptions({"--pipeline=" + std::string(info.name)}).shading, info.shading);
  }
}

TEST(RenderOptions, EveryBuiltinModel) {
  for (const char* model : {"builtin:sphere", "builtin:torus", "builtin:cube", "builtin:knot"})
    EXPECT_EQ(parseRenderOptions({"--model", model}).model, model);
}

TEST(RenderOptions, LevelRangeEnds) {
  EXPECT_EQ(parseRenderOptions({"--levels", "1"}).levels, 1u);
  EXPECT_EQ(parseRenderOptions({"--levels", "255"}).levels, 255u);
}

TEST(RenderOptions, SizeRangeEnds) {
  const RenderOptions smallest = parseRenderOptions({"--size", "1x1"});
  EXPECT_EQ(smallest.size.width, 1u);
  EXPECT_EQ(smallest.size.height, 1u);
  const RenderOptions largest = parseRenderOptions({"--size", "16384x16384"});
  EXPECT_EQ(largest.size.width, kMaxImageSide);
  EXPECT_EQ(largest.size.height, kMaxImageSide);
}

TEST(RenderOptions, InlineValueKeepsLaterEqualsSigns) {
  EXPECT_EQ(parseRenderOptions({"--out=a=b.png"}).out, "a=b.png");
}

TEST(RenderOptions, LaterFlagWins) {
  EXPECT_EQ(parseRenderOptions({"--levels", "3", "--levels=9"}).levels, 9u);
}

TEST(RenderOptions, ValueMayStartWithADash) {
  // The light may sit at negative coordinates: the next argument is the value, whatever it is.
  EXPECT_EQ(parseRenderOptions({"--light-pos", "-1,-2,-3"}).lightPosition, glm::vec3(-1, -2, -3));
}

TEST(RenderOptions, HelpSwitch) {
  EXPECT_TRUE(parseRenderOptions({"--help"}).help);
  EXPECT_TRUE(parseRenderOptions({"-h"}).help);
  EXPECT_TRUE(parseRenderOptions({"--levels", "3", "--help"}).help);
}

TEST(RenderOptionsErrors, Levels) {
  for (const char* value : {"0", "-3", "256", "abc", "", "2.5"})
    expectUsageError({"--levels", value}, "--levels", {"1..255"});
  expectUsageError({"--levels=0"}, "--levels");
}

TEST(RenderOptionsErrors, Size) {
  expectUsageError({"--size", "0x0"}, "--size");
  expectUsageError({"--size", "100000x10"}, "--size", {"16384"});
  expectUsageError({"--size", "10x16385"}, "--size", {"16384"});
  expectUsageError({"--size", "12"}, "--size");
  expectUsageError({"--size=12"}, "--size");
}

TEST(RenderOptionsErrors, UnknownPipelineListsTheKnownOnes) {
  expectUsageError({"--pipeline", "toon"}, "--pipeline",
                   {"toon", "flat", "gouraud", "phong", "cel", "cel-vertex", "cel-pixel"});
  expectUsageError({"--pipeline", "CEL"}, "--pipeline");
}

TEST(RenderOptionsErrors, UnknownModelListsTheKnownOnes) {
  const std::vector<std::string> known = {"builtin:sphere", "builtin:torus", "builtin:cube",
                                          "builtin:knot"};
  // File models are .gltf, .glb, .vrm or .obj; whether the file exists is the loader's business.
  for (const char* model : {"builtin:nope", "foo.fbx", "knot", "builtin:", ""}) {
    std::vector<std::string> fragments = known;
    fragments.push_back(model);
    expectUsageError({"--model", model}, "--model", fragments);
  }
}

TEST(RenderOptions, ModelFilesAndScenes) {
  EXPECT_EQ(parseRenderOptions({"--model", "dir/Duck.GLB"}).model, "dir/Duck.GLB");
  EXPECT_EQ(parseRenderOptions({"--model", "a.obj"}).model, "a.obj");
  const RenderOptions scene = parseRenderOptions({"--scene", "s.json", "--levels", "3"});
  EXPECT_EQ(scene.scene, "s.json");
  EXPECT_TRUE(scene.given.contains("--levels"));
  EXPECT_FALSE(scene.given.contains("--pipeline"));
}

TEST(RenderOptionsErrors, SceneExcludesModelAndLightFlags) {
  for (const char* flag :
       {"--model", "--light-pos", "--light-dir", "--light-diffuse", "--material-diffuse"}) {
    const std::string value = std::string(flag) == "--model" ? "builtin:cube" : "1,1,1";
    expectUsageError({"--scene", "s.json", flag, value}, flag, {"--scene"});
  }
}

TEST(RenderOptionsErrors, ColoursMustBeInZeroToOne) {
  expectUsageError({"--light-diffuse", "2,0,0"}, "--light-diffuse", {"2,0,0", "0..1"});
  expectUsageError({"--light-diffuse", "0,-0.1,0"}, "--light-diffuse");
  expectUsageError({"--material-diffuse", "1,1,1.5"}, "--material-diffuse");
  expectUsageError({"--background", "1,2"}, "--background");
}

TEST(RenderOptionsErrors, LightPositionNeedsThreeNumbers) {
  expectUsageError({"--light-pos", "1,2"}, "--light-pos", {"1,2"});
  expectUsageError({"--light-pos", "1,2,x"}, "--light-pos");
}

TEST(RenderOptionsErrors, Detail) {
  expectUsageError({"--detail", "-1"}, "--detail");
  expectUsageError({"--detail", "1025"}, "--detail");
}

TEST(RenderOptionsErrors, EmptyStrings) {
  expectUsageError({"--out="}, "--out");
  expectUsageError({"--device", ""}, "--device");
  expectUsageError({"--shader-dir="}, "--shader-dir");
}

TEST(RenderOptionsErrors, MissingValueAtTheEnd) {
  expectUsageError({"--out"}, "--out", {"missing"});
  expectUsageError({"--levels", "3", "--size"}, "--size", {"missing"});
}

TEST(RenderOptionsErrors, UnknownFlag) {
  expectUsageError({"--bogus"}, "--bogus", {"unknown flag"});
  expectUsageError({"--bogus=1"}, "--bogus");
  expectUsageError({"-x"}, "-x");
}

TEST(RenderOptionsErrors, StrayPositionalArgument) {
  expectUsageError({"model.gltf"}, "model.gltf", {"unexpected argument"});
  // A value that a flag did not consume is positional too.
  expectUsageError({"--levels", "3", "4"}, "'4'", {"unexpected argument"});
}

TEST(RenderOptionsErrors, SwitchTakesNoValue) {
  expectUsageError({"--validation=1"}, "--validation", {"no value"});
  expectUsageError({"--help=yes"}, "--help");
}

TEST(RenderOptionsErrors, MessagesStayOneLineForMultiLineValues) {
  // The message quotes the user's value; a value with a newline must not break the one-line
  // contract (the app prints what() as one line and exits 2).
  const std::string message = usageError({"--levels", "3\n4"});
  EXPECT_NE(message.find("--levels"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(RenderOptions, OutlineModeAndWidthUnits) {
  const RenderOptions defaults = parseRenderOptions({});
  EXPECT_EQ(defaults.outline.mode, OutlineMode::Sobel);
  EXPECT_EQ(defaults.outline.widthUnits, OutlineWidthUnits::Pixels);
  const RenderOptions hull =
      parseRenderOptions({"--outline", "--outline-mode", "hull", "--outline-width", "5"});
  EXPECT_EQ(hull.outline.mode, OutlineMode::Hull);
  EXPECT_FLOAT_EQ(hull.outline.widthPixels, 5.0f);
  // World units: the width may come before or after its units, and may be below 1.
  for (const Arguments& arguments :
       {Arguments{"--outline-width=0.05", "--outline-width-units=world"},
        Arguments{"--outline-width-units", "world", "--outline-width", "0.05"}}) {
    SCOPED_TRACE(joined(arguments));
    const RenderOptions world = parseRenderOptions(arguments);
    EXPECT_EQ(world.outline.widthUnits, OutlineWidthUnits::World);
    EXPECT_FLOAT_EQ(world.outline.widthWorld, 0.05f);
    EXPECT_FLOAT_EQ(world.outline.widthPixels, OutlineSettings{}.widthPixels);
  }
}

TEST(RenderOptionsErrors, OutlineModeAndWidth) {
  expectUsageError({"--outline-mode", "stencil"}, "--outline-mode", {"'stencil'", "sobel, hull"});
  expectUsageError({"--outline-width-units", "inches"}, "--outline-width-units",
                   {"'inches'", "pixels, world"});
  expectUsageError({"--outline-width", "0"}, "--outline-width", {"> 0"});
  expectUsageError({"--outline-width", "nan"}, "--outline-width");
  // In pixels 1..8; the message points at the world units.
  expectUsageError({"--outline-width", "0.05"}, "--outline-width", {"1..8", "world"});
  expectUsageError({"--outline-width-units", "world", "--outline-width", "2",
                    "--outline-width-units", "pixels", "--outline-width", "9"},
                   "--outline-width", {"1..8"});
}

TEST(RenderUsage, MentionsEveryFlag) {
  const std::string usage = renderUsage();
  for (const char* flag :
       {"--model", "--detail", "--pipeline", "--levels", "--size", "--out", "--light-pos",
        "--light-dir", "--light-diffuse", "--material-diffuse", "--background", "--device",
        "--shader-dir", "--shadows", "--shadow-resolution", "--shadow-pcf", "--shadow-bias",
        "--validation", "--help"})
    EXPECT_NE(usage.find(std::string("  ") + flag + " "), std::string::npos) << flag;
}

TEST(RenderUsage, ShowsTheDefaults) {
  const std::string usage = renderUsage();
  for (const char* shown :
       {"(default 4)", "(default cel)", "(default builtin:knot)", "(default 512x512)",
        "(default celvk-render.png)", "(default 2,2,3)", "(default 1,1,1)", "(default 0)",
        "(default off)", "(default off: a point light)", "(default 2048)", "(default 1)"})
    EXPECT_NE(usage.find(shown), std::string::npos) << shown;
}

TEST(RenderUsage, ListsPipelinesAndModels) {
  const std::string usage = renderUsage();
  for (const ShadingInfo& info : kShadings) {
    EXPECT_NE(usage.find(std::string(info.name)), std::string::npos) << info.name;
    EXPECT_NE(usage.find(std::string(info.description)), std::string::npos) << info.name;
  }
  for (const char* model : {"builtin:sphere", "builtin:torus", "builtin:cube", "builtin:knot"})
    EXPECT_NE(usage.find(model), std::string::npos) << model;
}

}  // namespace
}  // namespace celvk
