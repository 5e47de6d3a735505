// Every shading pipeline on the built-in sphere and knot at 256x256 against golden PNGs, the
// toon options beyond the paper, and the README's turntable against a golden animation.
#include <iostream>
#include <vector>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/camera.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

struct GoldenCase {
  Shading shading;
  const char* mesh;
};

class GoldenTest : public GpuTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(GoldenTest, MatchesGolden) {
  const GoldenCase& golden = GetParam();
  BuiltinRender request;
  request.mesh = golden.mesh;
  request.shading = golden.shading;
  request.levels = 4;  // the paper's Results figure
  request.material.diffuse = {0.25f, 0.55f, 0.9f};
  request.light.position = {2.0f, 2.0f, 3.0f};
  const RgbaImage image = render(request);
  const std::string name =
      std::string(golden.mesh) + "-" + std::string(shadingName(golden.shading));
  const ::testing::AssertionResult result = matchesGolden(name, image);
  std::cout << result.message() << "\n";
  EXPECT_TRUE(result);
}

std::vector<GoldenCase> allCases() {
  std::vector<GoldenCase> cases;
  for (const char* mesh : {"sphere", "knot"})
    for (const ShadingInfo& info : kShadings) cases.push_back({info.shading, mesh});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Builtins, GoldenTest, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                           std::string name = std::string(param.param.mesh) + "_" +
                                              std::string(shadingName(param.param.shading));
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// The toon options beyond the paper, each on its own, on the knot (whose bands cross its
// silhouettes and creases) with cel-pixel and on the sphere with the paper's cel.
struct ToonGoldenCase {
  const char* name;  // tests/golden/<name>.png
  const char* mesh;
  Shading shading;
  ToonSettings toon;
};

class ToonGoldenTest : public GpuTest, public ::testing::WithParamInterface<ToonGoldenCase> {};

TEST_P(ToonGoldenTest, MatchesGolden) {
  const ToonGoldenCase& golden = GetParam();
  if (golden.toon.bandAntialiasing)
    if (const std::string why = bandAntialiasingUntestable(golden.shading); !why.empty())
      GTEST_SKIP() << why;
  BuiltinRender request;
  request.mesh = golden.mesh;
  request.shading = golden.shading;
  request.levels = 4;
  request.material.diffuse = {0.25f, 0.55f, 0.9f};
  request.light.position = {2.0f, 2.0f, 3.0f};
  request.toon = golden.toon;
  const ::testing::AssertionResult result = matchesGolden(golden.name, render(request));
  std::cout << result.message() << "\n";
  EXPECT_TRUE(result);
}

std::vector<ToonGoldenCase> toonCases() {
  return {
      {"sphere-cel-band-aa", "sphere", Shading::Cel, {.bandAntialiasing = true}},
      {"knot-cel-pixel-band-aa", "knot", Shading::CelPixel, {.bandAntialiasing = true}},
      {"sphere-cel-specular",
       "sphere",
       Shading::Cel,
       {.specular = {.enabled = true, .sizeDegrees = 12.0f, .softnessDegrees = 4.0f}}},
      {"knot-cel-pixel-specular-rim",
       "knot",
       Shading::CelPixel,
       {.specular = {.enabled = true},
        .rim = {.enabled = true, .width = 0.3f, .color = {0.9f, 0.5f, 0.2f}}}},
      {"sphere-cel-shade",
       "sphere",
       Shading::Cel,
       {.shade = {.enabled = true, .color = {0.35f, 0.15f, 0.45f}}}},
      {"knot-cel-pixel-ramp", "knot", Shading::CelPixel, {.ramp = true}},  // the default ramp
      {"knot-cel-xtoon-n-dot-v",
       "knot",
       Shading::Cel,
       {.xtoon = {.enabled = true, .axis = XToonAxis::NDotV, .power = 1.5f}}},
      {"knot-cel-debug-normals", "knot", Shading::Cel, {.debugView = DebugView::Normals}},
      {"knot-cel-pixel-debug-n-dot-l", "knot", Shading::CelPixel, {.debugView = DebugView::NDotL}},
      {"knot-cel-debug-band", "knot", Shading::Cel, {.debugView = DebugView::Band}},
      {"knot-cel-pixel-debug-depth", "knot", Shading::CelPixel, {.debugView = DebugView::Depth}},
  };
}

INSTANTIATE_TEST_SUITE_P(Toon, ToonGoldenTest, ::testing::ValuesIn(toonCases()),
                         [](const ::testing::TestParamInfo<ToonGoldenCase>& param) {
                           std::string name = param.param.name;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// The README's animation: the knot turning once in 3 s at 12 fps in cel-pixel with the toon
// highlight, the rim and the Sobel outline, each frame's camera turned about its up axis as
// celvk-render --turntable 3 --fps 12 turns it (camera.h's turntableCamera, at the frame's
// time), against tests/golden/knot-turntable.webp frame by frame.
TEST(GoldenAnimation, KnotTurntableMatchesGolden) {
  GpuEnvironment& environment = gpu();
  Material material;
  material.diffuse = {0.25f, 0.55f, 0.9f};
  Light light;
  light.position = {2.0f, 2.0f, 3.0f};
  Scene scene = makeSingleModelScene(*makeBuiltinMesh("knot", 0), material, light);
  scene.background = {0.05f, 0.05f, 0.08f};
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, {256, 256});
  FrameSettings settings{
      .shading = Shading::CelPixel,
      .levels = 4,
      .toon = {.specular = {.enabled = true},
               .rim = {.enabled = true, .width = 0.3f, .color = {0.9f, 0.5f, 0.2f}}}};
  settings.outline.enabled = true;
  constexpr std::uint32_t kFps = 12, kFrames = 36;  // 3 s
  const Camera framed = scene.camera;
  std::vector<RgbaImage> frames;
  for (std::uint32_t k = 0; k < kFrames; ++k) {
    scene.camera = turntableCamera(framed, 3.0f, float(k) / float(kFps));
    frames.push_back(renderer.renderToImage(gpuScene, scene, settings));
  }
  const ::testing::AssertionResult result = matchesGoldenAnimation("knot-turntable", frames, kFps);
  std::cout << result.message() << "\n";
  EXPECT_TRUE(result);
}

}  // namespace
}  // namespace celvk::test
