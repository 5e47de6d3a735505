// The shade colour, the 1D ramp and the X-Toon map on the cel pipelines, measured against
// the paper's picture: what each changes and what it must leave as the paper has it.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"
#include "tests/support/toon_pictures.h"

namespace celvk::test {
namespace {

Color expectedColor(const glm::vec3& color) {
  return {int(std::lround(color.r * 255.0f)), int(std::lround(color.g * 255.0f)),
          int(std::lround(color.b * 255.0f)), 255};
}

bool near(const Color& a, const Color& b, int tolerance = 1) {
  for (int c = 0; c < 4; ++c)
    if (std::abs(a[c] - b[c]) > tolerance) return false;
  return true;
}

// The paper's M = 4 bands as ramp stops: 0 for intensity 0, then k / 4 up to each k / 4.
ToonLookup paperRamp() {
  return rampFromStops({{0.0f, glm::vec3(0.0f)},
                        {1.0f / 256.0f, glm::vec3(0.25f)},
                        {0.25f, glm::vec3(0.5f)},
                        {0.5f, glm::vec3(0.75f)},
                        {0.75f, glm::vec3(1.0f)}});
}

class CelLookupTest : public GpuTest, public ::testing::WithParamInterface<Shading> {};

// A black shade colour is the paper exactly: mix(0, c, band) = c * band.
TEST_P(CelLookupTest, BlackShadeIsThePaper) {
  BuiltinRender r = bandRequest(GetParam());
  const RgbaImage paper = render(r);
  r.toon.shade.enabled = true;
  const ImageDifference difference = compareImages(render(r), paper, 0);
  EXPECT_EQ(difference.differingPixels, 0u);
}

// A shade colour changes every band but the fully lit one, keeps M + 1 flat bands, and the
// unlit band becomes the shade colour lit by the light.
TEST_P(CelLookupTest, ShadeColourTintsTheUnlitBands) {
  BuiltinRender r = bandRequest(GetParam());
  const RgbaImage paper = render(r);
  const glm::vec3 shade{0.3f, 0.1f, 0.45f};
  r.toon.shade = {.enabled = true, .color = shade};
  const RgbaImage tinted = render(r);
  const Color lit = expectedColor(r.light.diffuse * r.material.diffuse);
  const Color unlit = expectedColor(r.light.diffuse * shade);
  const Color black{0, 0, 0, 255};
  std::size_t unlitPixels = 0;
  for (std::size_t i = 0; i < pixelCount(paper); ++i) {
    const Color before = colorAt(paper, i), after = colorAt(tinted, i);
    if (near(before, lit, 0)) {
      EXPECT_EQ(after, before) << "the lit band changed at " << i;
    }
    if (before == black) {
      ++unlitPixels;
      EXPECT_TRUE(near(after, unlit)) << "pixel " << i;
    }
  }
  EXPECT_GT(unlitPixels, 1000u);
  EXPECT_EQ(distinctColors(tinted).size(), distinctColors(paper).size()) << "M + 1 flat bands";

  // The material's own shade colour wins over the scene's, unless the scene's overrides.
  r.material.shadeColor = glm::vec3(0.0f, 0.4f, 0.0f);
  const RgbaImage own = render(r);
  r.toon.shade.override = true;
  EXPECT_EQ(compareImages(render(r), tinted, 0).differingPixels, 0u);
  std::size_t green = 0;
  for (std::size_t i = 0; i < pixelCount(paper); ++i)
    green += colorAt(paper, i) == black && near(colorAt(own, i), expectedColor({0, 0.36f, 0}));
  EXPECT_EQ(green, unlitPixels);
}

// A ramp of the paper's bands draws the paper's picture, but for pixels that lie on a band
// edge (the ramp's floor(i * N) and the paper's ceil(i * M) disagree only at i = k / M) or
// where 0 < i < 1/256 (the paper's first band, the ramp's black).
TEST_P(CelLookupTest, RampOfThePaperBandsIsThePaper) {
  BuiltinRender r = bandRequest(GetParam());
  const RgbaImage paper = render(r);
  r.toon.ramp = true;
  r.ramp = paperRamp();
  const RgbaImage ramp = render(r);
  const ImageDifference difference = compareImages(ramp, paper, 1);
  std::size_t awayFromEdges = 0;
  for (std::size_t i = 0; i < pixelCount(paper); ++i)
    if (!near(colorAt(ramp, i), colorAt(paper, i)) && distanceToOtherColor(paper, i, 2) > 1)
      ++awayFromEdges;
  std::cout << shadingName(GetParam()) << ": " << difference.differingPixels
            << " pixels differ from the paper's\n";
  EXPECT_LE(difference.differingFraction, 0.005);
  EXPECT_EQ(awayFromEdges, 0u);
}

// A ramp changes the band colours, not the band shapes: with a three-tone ramp, three
// colours and the background, every pixel the colour of its intensity's texel.
TEST_P(CelLookupTest, RampColoursTheBands) {
  BuiltinRender r = bandRequest(GetParam());
  r.toon.ramp = true;
  r.ramp = rampFromStops({{0.0f, glm::vec3(0.2f, 0.2f, 0.4f)},
                          {0.3f, glm::vec3(0.6f, 0.5f, 0.5f)},
                          {0.8f, glm::vec3(1.0f)}});
  const std::set<Color> colors = distinctColors(render(r));
  EXPECT_EQ(colors.size(), 4u);
  const glm::vec3 c = r.light.diffuse * r.material.diffuse;
  EXPECT_TRUE(colors.contains(expectedColor(c * glm::vec3(0.2f, 0.2f, 0.4f))));
  EXPECT_TRUE(colors.contains(expectedColor(c)));
}

// With band AA, the ramp's colour changes blend over about a pixel; inside a band nothing
// changes.
TEST_P(CelLookupTest, RampBandAntialiasingBlendsOnlyAtItsEdges) {
  if (const std::string why = bandAntialiasingUntestable(GetParam()); !why.empty())
    GTEST_SKIP() << why;
  BuiltinRender r = bandRequest(GetParam());
  r.toon.ramp = true;
  r.ramp = paperRamp();
  const RgbaImage hard = render(r);
  const std::set<Color> bandColors = distinctColors(hard);
  r.toon.bandAntialiasing = true;
  const RgbaImage smooth = render(r);
  std::size_t blended = 0, farthest = 0, changedInside = 0;
  for (std::size_t i = 0; i < pixelCount(smooth); ++i) {
    const int fromEdge = distanceToOtherColor(hard, i, 8);
    if (!bandColors.contains(colorAt(smooth, i))) {
      ++blended;
      farthest = std::max<std::size_t>(farthest, std::size_t(fromEdge));
    } else if (fromEdge > 2 && colorAt(smooth, i) != colorAt(hard, i)) {
      ++changedInside;
    }
  }
  EXPECT_GT(blended, 200u);
  EXPECT_LE(farthest, 2u);
  EXPECT_EQ(changedInside, 0u);
}

// An X-Toon map that varies only along its detail axis (top row 1, bottom row 0.25) makes
// the output c times the detail's factor: by N.V, 1 in the middle of the sphere and about
// 0.25 at its silhouette; by depth, 1 at its nearest point and darker behind it.
TEST_P(CelLookupTest, XToonFollowsItsDetailAxis) {
  BuiltinRender r = bandRequest(GetParam());
  r.light.position = {0.0f, 1.5f, 4.0f};  // from the eye: the middle is lit
  r.xtoon = {.width = 2, .height = 4};
  for (const float factor : {1.0f, 0.75f, 0.5f, 0.25f})
    for (int x = 0; x < 2; ++x) r.xtoon.texels.push_back(glm::vec4(glm::vec3(factor), 1.0f));
  r.toon.xtoon = {.enabled = true, .axis = XToonAxis::NDotV, .power = 1.0f};
  const RgbaImage byOrientation = render(r);
  const Camera camera = renderCamera(r);
  const float distance = glm::length(camera.eye - camera.target);
  r.toon.xtoon = {.enabled = true,
                  .axis = XToonAxis::Depth,
                  .nearDistance = distance - 1.0f,
                  .farDistance = distance + 1.0f};
  const RgbaImage byDepth = render(r);

  const glm::vec3 c = r.light.diffuse * r.material.diffuse;
  const std::size_t middle = std::size_t(r.size.height / 2) * r.size.width + r.size.width / 2;
  EXPECT_TRUE(near(colorAt(byOrientation, middle), expectedColor(c), 4));
  EXPECT_TRUE(near(colorAt(byDepth, middle), expectedColor(c), 4));
  // Along the middle row, the last sphere pixel before the background.
  std::size_t edge = middle;
  while (colorAt(byOrientation, edge + 1) != Color{0, 0, 255, 255}) ++edge;
  EXPECT_LT(colorAt(byOrientation, edge)[0], int(0.45f * 255.0f * c.r));
  EXPECT_LT(colorAt(byDepth, edge)[0], int(0.9f * 255.0f * c.r));
  EXPECT_GT(distinctColors(byDepth).size(), 20u) << "bilinear along the detail axis";
}

INSTANTIATE_TEST_SUITE_P(CelPipelines, CelLookupTest,
                         ::testing::Values(Shading::Cel, Shading::CelPixel),
                         [](const ::testing::TestParamInfo<Shading>& param) {
                           return param.param == Shading::Cel ? "cel" : "cel_pixel";
                         });

}  // namespace
}  // namespace celvk::test
