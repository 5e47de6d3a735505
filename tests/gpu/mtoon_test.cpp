// MToon materials (VRMC_materials_mtoon, read into Material::mtoon) on the cel pipelines:
// the lit/shade step linearstep(-1 + toony, 1 - toony, N.L + shift), the parametric rim, and
// a golden picture; a material without MToon data in the same pipeline stays the paper's.
#include <algorithm>
#include <iostream>
#include <set>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"
#include "tests/support/toon_pictures.h"

namespace celvk::test {
namespace {

BuiltinRender mtoonRequest(Shading shading, MToonMaterial mtoon) {
  BuiltinRender r;
  r.mesh = "sphere";
  r.shading = shading;
  r.light.position = {3.0f, 1.0f, 2.0f};
  r.material.diffuse = {0.8f, 0.6f, 0.4f};  // times 255: whole numbers, no rounding ties
  r.material.shadeColor = glm::vec3(0.4f, 0.2f, 0.6f);
  r.material.mtoon = mtoon;
  r.background = {0.0f, 0.0f, 1.0f};
  r.toon.mtoon = true;
  return r;
}

std::size_t countOf(const RgbaImage& image, const Color& color) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < pixelCount(image); ++i) count += colorAt(image, i) == color;
  return count;
}

class MToonTest : public GpuTest, public ::testing::WithParamInterface<Shading> {};

// Toony 1 is a hard step at N.L + shift = 0: the lit and the shade colour and nothing else;
// a positive shift moves the terminator into the shade, so more pixels are lit.
TEST_P(MToonTest, ToonyOneIsAHardStepThatTheShiftMoves) {
  const BuiltinRender hard = mtoonRequest(GetParam(), {.shadingShift = 0.0f, .shadingToony = 1.0f});
  const RgbaImage picture = render(hard);
  const Color lit{204, 153, 102, 255}, shade{102, 51, 153, 255};  // 255 * colour
  EXPECT_EQ(distinctColors(picture), (std::set<Color>{lit, shade, {0, 0, 255, 255}}));
  BuiltinRender shifted = hard;
  shifted.material.mtoon->shadingShift = 0.4f;
  const RgbaImage more = render(shifted);
  std::cout << shadingName(GetParam()) << ": lit pixels " << countOf(picture, lit) << ", shifted "
            << countOf(more, lit) << "\n";
  EXPECT_GT(countOf(more, lit), countOf(picture, lit) + 500);
  // A softer step blends between them: many colours.
  BuiltinRender soft = hard;
  soft.material.mtoon->shadingToony = 0.5f;
  EXPECT_GT(distinctColors(render(soft)).size(), 30u);
}

// The parametric rim only adds light, most at the silhouette: saturate(1 - N.V + lift)^power.
TEST_P(MToonTest, RimAddsLightTowardsTheSilhouette) {
  const MToonMaterial plain{.shadingToony = 1.0f};
  const RgbaImage without = render(mtoonRequest(GetParam(), plain));
  MToonMaterial rimmed = plain;
  rimmed.rimColor = glm::vec3(0.0f, 0.0f, 0.6f);
  rimmed.rimFresnelPower = 4.0f;
  rimmed.rimLightingMix = 0.0f;
  const RgbaImage with = render(mtoonRequest(GetParam(), rimmed));
  const std::size_t middle = std::size_t(with.height / 2) * with.width + with.width / 2;
  EXPECT_LE(colorAt(with, middle)[2] - colorAt(without, middle)[2], 2) << "N.V = 1: no rim";
  std::size_t brighter = 0;
  for (std::size_t i = 0; i < pixelCount(with); ++i) {
    const Color a = colorAt(with, i), b = colorAt(without, i);
    EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] >= b[2]) << "pixel " << i;
    brighter += a[2] > b[2] + 20;
  }
  EXPECT_GT(brighter, 1000u);
}

// With MToon off, or for a material without MToon data, the pipeline draws the paper.
TEST_P(MToonTest, MaterialsWithoutMToonStayThePaper) {
  BuiltinRender r = mtoonRequest(GetParam(), {});
  r.material.mtoon.reset();
  r.material.shadeColor.reset();
  r.toon.mtoon = false;
  const RgbaImage paper = render(r);
  r.toon.mtoon = true;
  EXPECT_EQ(compareImages(render(r), paper, 0).differingPixels, 0u);
}

INSTANTIATE_TEST_SUITE_P(CelPipelines, MToonTest,
                         ::testing::Values(Shading::Cel, Shading::CelPixel),
                         [](const ::testing::TestParamInfo<Shading>& param) {
                           return param.param == Shading::Cel ? "cel" : "cel_pixel";
                         });

// The scene's inverted hull in magenta, 2 pixels wide, around a sphere whose material may
// carry an MToon outline; flat shading, so only the outline colours the ring.
RgbaImage hullAround(const std::optional<MToonMaterial>& mtoon) {
  GpuEnvironment& environment = gpu();
  Material material;
  material.mtoon = mtoon;
  Scene scene = makeSingleModelScene(*makeBuiltinMesh("sphere"), material, Light{});
  scene.background = {0.0f, 0.0f, 1.0f};
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, {256, 256});
  OutlineSettings outline{.enabled = true, .mode = OutlineMode::Hull, .color = {1, 0, 1}};
  outline.widthPixels = 2.0f;
  return renderer.renderToImage(gpuScene, scene,
                                {.shading = Shading::Flat, .levels = 4, .outline = outline});
}

// Outline pixels (neither background nor the sphere's flat colour) along the middle row,
// right of the sphere, and whether any is magenta (the scene's line).
std::pair<int, bool> ringAlongTheMiddleRow(const RgbaImage& image) {
  const std::size_t row = std::size_t(image.height / 2) * image.width;
  const Color surface = colorAt(image, row + image.width / 2);
  int ring = 0;
  bool magenta = false;
  for (std::size_t x = image.width / 2; x < image.width; ++x) {
    const Color c = colorAt(image, row + x);
    if (c == surface || c == Color{0, 0, 255, 255}) continue;
    ++ring;
    magenta = magenta || c == Color{255, 0, 255, 255};
  }
  return {ring, magenta};
}

// An MToon material's outline replaces the scene's: screenCoordinates as a fraction of the
// target's height, worldCoordinates in world units, none: no outline; its colour too.
TEST_F(GpuTest, MToonOutlinesReplaceTheScenesHull) {
  const auto [sceneRing, sceneMagenta] = ringAlongTheMiddleRow(hullAround(std::nullopt));
  EXPECT_TRUE(sceneMagenta);
  EXPECT_NEAR(sceneRing, 2, 1);
  MToonMaterial mtoon{.outlineWidthMode = MToonOutlineWidth::Screen,
                      .outlineWidth = 8.0f / 256.0f,
                      .outlineColor = {0.0f, 1.0f, 0.0f}};
  const auto [screenRing, screenMagenta] = ringAlongTheMiddleRow(hullAround(mtoon));
  EXPECT_FALSE(screenMagenta);
  EXPECT_NEAR(screenRing, 8, 1) << "8/256 of the height: 8 pixels";
  mtoon.outlineWidthMode = MToonOutlineWidth::World;
  mtoon.outlineWidth = 0.04f;  // small: the framed far plane hugs the sphere
  const auto [worldRing, worldMagenta] = ringAlongTheMiddleRow(hullAround(mtoon));
  EXPECT_FALSE(worldMagenta);
  EXPECT_GT(worldRing, 3);
  mtoon.outlineWidth = 0.08f;
  EXPECT_GT(ringAlongTheMiddleRow(hullAround(mtoon)).first, worldRing + 2);
  mtoon.outlineWidthMode = MToonOutlineWidth::None;
  EXPECT_EQ(ringAlongTheMiddleRow(hullAround(mtoon)).first, 0);
}

TEST_F(GpuTest, MToonMatchesGolden) {
  BuiltinRender r = mtoonRequest(Shading::CelPixel, {.shadingShift = -0.1f,
                                                     .shadingToony = 0.85f,
                                                     .rimColor = {0.3f, 0.5f, 0.9f},
                                                     .rimFresnelPower = 3.0f,
                                                     .rimLift = 0.05f,
                                                     .rimLightingMix = 0.5f});
  r.mesh = "knot";
  r.background = {0.05f, 0.05f, 0.08f};
  const ::testing::AssertionResult result = matchesGolden("knot-cel-pixel-mtoon", render(r));
  std::cout << result.message() << "\n";
  EXPECT_TRUE(result);
}

}  // namespace
}  // namespace celvk::test
