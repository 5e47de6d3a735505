// The toon options beyond the paper, measured on the cel pipelines: what each changes and
// where, against the paper's output with the option off.
#include <iostream>
#include <set>

#include "support/gpu_environment.h"
#include "support/image_compare.h"

namespace celvk::test {
namespace {

using Color = std::array<int, 4>;

Color colorAt(const RgbaImage& image, std::size_t i) {
  return {image.pixels[i * 4], image.pixels[i * 4 + 1], image.pixels[i * 4 + 2],
          image.pixels[i * 4 + 3]};
}

std::set<Color> distinctColors(const RgbaImage& image) {
  std::set<Color> colors;
  for (std::size_t i = 0; i < std::size_t(image.width) * image.height; ++i)
    colors.insert(colorAt(image, i));
  return colors;
}

BuiltinRender bandRequest(Shading shading) {
  BuiltinRender request;
  request.mesh = "sphere";
  request.shading = shading;
  request.levels = 4;
  request.light.position = {3.0f, 1.0f, 2.0f};
  request.light.diffuse = {1.0f, 0.9f, 0.8f};  // as CelColorsTest: no rounding ties
  request.material.diffuse = {0.72f, 0.42f, 0.4f};
  request.background = {0.0f, 0.0f, 1.0f};
  return request;
}

class BandAntialiasingTest : public GpuTest, public ::testing::WithParamInterface<Shading> {};

// Off, the picture is the paper's: the background and M + 1 band colours exactly. On, the
// same colours everywhere except within about a pixel of a band edge, where intermediate
// colours blend neighbouring bands.
TEST_P(BandAntialiasingTest, BlendsOnlyWithinAPixelOrTwoOfBandEdges) {
  BuiltinRender request = bandRequest(GetParam());
  const RgbaImage hard = render(request);
  const std::set<Color> bandColors = distinctColors(hard);
  EXPECT_EQ(bandColors.size(), request.levels + 2u) << "M + 1 bands and the background";

  request.toon.bandAntialiasing = true;
  const RgbaImage smooth = render(request);
  std::size_t blended = 0, farthest = 0, changedAwayFromEdges = 0;
  for (std::size_t i = 0; i < std::size_t(smooth.width) * smooth.height; ++i) {
    const int fromEdge = distanceToOtherColor(hard, i, 8);
    if (!bandColors.contains(colorAt(smooth, i))) {
      ++blended;
      farthest = std::max<std::size_t>(farthest, std::size_t(fromEdge));
    } else if (fromEdge > 2 && colorAt(smooth, i) != colorAt(hard, i)) {
      ++changedAwayFromEdges;
    }
  }
  std::cout << shadingName(GetParam()) << ": " << blended << " blended pixels, the farthest "
            << farthest << " px from a band edge\n";
  EXPECT_GT(blended, 200u) << "band anti-aliasing left every band edge hard";
  EXPECT_LE(farthest, 2u) << "intermediate colours farther than 2 pixels from a band edge";
  EXPECT_EQ(changedAwayFromEdges, 0u) << "pixels inside a band changed colour";
}

INSTANTIATE_TEST_SUITE_P(CelPipelines, BandAntialiasingTest,
                         ::testing::Values(Shading::Cel, Shading::CelPixel),
                         [](const ::testing::TestParamInfo<Shading>& param) {
                           return param.param == Shading::Cel ? "cel" : "cel_pixel";
                         });

}  // namespace
}  // namespace celvk::test
