// The toon options beyond the paper, measured on the cel pipelines: what each changes and
// where, against the paper's output with the option off.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <vector>

#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"
#include "tests/support/toon_pictures.h"

namespace celvk::test {
namespace {

class BandAntialiasingTest : public GpuTest, public ::testing::WithParamInterface<Shading> {};

// Off, the picture is the paper's: the background and M + 1 band colours exactly. On, the
// same colours everywhere except within about a pixel of a band edge, where intermediate
// colours blend neighbouring bands.
TEST_P(BandAntialiasingTest, BlendsOnlyWithinAPixelOrTwoOfBandEdges) {
  if (const std::string why = bandAntialiasingUntestable(GetParam()); !why.empty())
    GTEST_SKIP() << why;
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

struct Change {
  std::size_t pixels = 0;          // that differ from the picture without the option
  bool allBrighter = true;         // no channel of a changed pixel got darker
  int farthestFromSilhouette = 0;  // Chebyshev distance to the nearest background pixel
  std::size_t colors = 0;          // distinct colours of the picture with the option
};

// Each pixel's Chebyshev distance to the nearest background pixel (image.width where there
// is none), by the two-pass chessboard distance transform, which is exact for that metric:
// a search around every changed pixel took seconds for a highlight far from the silhouette.
std::vector<int> distancesToBackground(const RgbaImage& image, const Color& background) {
  const int width = int(image.width), height = int(image.height);
  const int none = width + height;
  std::vector<int> distance(std::size_t(width) * std::size_t(height), none);
  const auto at = [&](int x, int y) -> int& { return distance[std::size_t(y * width + x)]; };
  const auto relax = [&](int x, int y, int nx, int ny) {
    if (nx >= 0 && ny >= 0 && nx < width && ny < height)
      at(x, y) = std::min(at(x, y), at(nx, ny) + 1);
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (colorAt(image, std::size_t(y * width + x)) == background) at(x, y) = 0;
      relax(x, y, x - 1, y), relax(x, y, x - 1, y - 1), relax(x, y, x, y - 1),
          relax(x, y, x + 1, y - 1);
    }
  for (int y = height - 1; y >= 0; --y)
    for (int x = width - 1; x >= 0; --x)
      relax(x, y, x + 1, y), relax(x, y, x + 1, y + 1), relax(x, y, x, y + 1),
          relax(x, y, x - 1, y + 1);
  for (int& d : distance)
    if (d >= none) d = width;
  return distance;
}

Change changeFrom(const BuiltinRender& without, const ToonSettings& toon) {
  BuiltinRender with = without;
  with.toon = toon;
  const RgbaImage before = render(without);
  const RgbaImage after = render(with);
  const Color background{0, 0, 255, 255};
  Change change;
  change.colors = distinctColors(after).size();
  const std::vector<int> distances = distancesToBackground(after, background);
  for (std::size_t i = 0; i < std::size_t(after.width) * after.height; ++i) {
    const Color a = colorAt(after, i), b = colorAt(before, i);
    if (a == b) continue;
    ++change.pixels;
    for (int c = 0; c < 3; ++c) change.allBrighter = change.allBrighter && a[c] >= b[c];
    change.farthestFromSilhouette = std::max(change.farthestFromSilhouette, distances[i]);
  }
  return change;
}

// The highlight only adds light, grows with its size, and is one hard step (one extra
// colour per band it covers) unless softened.
TEST_F(GpuTest, ToonSpecularIsAHardHighlightThatGrowsWithItsSize) {
  for (const Shading shading : {Shading::Cel, Shading::CelPixel}) {
    const BuiltinRender request = bandRequest(shading);
    ToonSettings toon;
    toon.specular = {.enabled = true, .sizeDegrees = 8.0f, .color = {0.5f, 0.5f, 0.5f}};
    const Change small = changeFrom(request, toon);
    toon.specular.sizeDegrees = 20.0f;
    const Change large = changeFrom(request, toon);
    toon.specular.softnessDegrees = 15.0f;
    const Change soft = changeFrom(request, toon);
    std::cout << shadingName(shading) << ": highlight " << small.pixels << " px at 8 degrees, "
              << large.pixels << " at 20, " << large.colors << " colours hard, " << soft.colors
              << " softened\n";
    EXPECT_GT(small.pixels, 20u);
    EXPECT_GT(large.pixels, 3 * small.pixels);
    EXPECT_TRUE(small.allBrighter && large.allBrighter && soft.allBrighter);
    EXPECT_LE(large.colors, 2 * (request.levels + 1) + 1) << "a hard highlight adds one step";
    EXPECT_GT(soft.colors, large.colors + 10) << "softness should ramp the highlight's edge";
  }
}

// The rim light lies along the silhouette and widens with its width.
TEST_F(GpuTest, RimLightHugsTheSilhouette) {
  for (const Shading shading : {Shading::Cel, Shading::CelPixel}) {
    const BuiltinRender request = bandRequest(shading);
    ToonSettings toon;
    toon.rim = {.enabled = true, .width = 0.15f, .color = {0.3f, 0.3f, 0.0f}};
    const Change thin = changeFrom(request, toon);
    toon.rim.width = 0.4f;
    const Change wide = changeFrom(request, toon);
    std::cout << shadingName(shading) << ": rim " << thin.pixels << " px at width 0.15 (at most "
              << thin.farthestFromSilhouette << " px inside), " << wide.pixels << " at 0.4 ("
              << wide.farthestFromSilhouette << " px)\n";
    EXPECT_GT(thin.pixels, 100u);
    EXPECT_GT(wide.pixels, 2 * thin.pixels);
    EXPECT_TRUE(thin.allBrighter && wide.allBrighter);
    EXPECT_LE(thin.farthestFromSilhouette, 6);
    EXPECT_LE(wide.farthestFromSilhouette, 20);
  }
}

// The debug views show what they name: normals facing the viewer are (0.5, 0.5, 1) at the
// sphere's centre and x grows to the right; N.L is brighter towards the light (up right);
// the band view has exactly the M + 1 grey levels k / M; depth is brighter nearer the eye.
TEST_F(GpuTest, DebugViewsShowWhatTheyName) {
  for (const Shading shading : {Shading::Cel, Shading::CelPixel}) {
    BuiltinRender request = bandRequest(shading);
    auto view = [&](DebugView debugView) {
      request.toon.debugView = debugView;
      return render(request);
    };
    const std::size_t w = request.size.width, centre = (w / 2) * w + w / 2;
    const std::size_t left = (w / 2) * w + w / 4, right = (w / 2) * w + 3 * w / 4;
    const RgbaImage normals = view(DebugView::Normals);
    EXPECT_NEAR(colorAt(normals, centre)[0], 128, 12);
    EXPECT_NEAR(colorAt(normals, centre)[2], 255, 12);
    EXPECT_LT(colorAt(normals, left)[0], 100);
    EXPECT_GT(colorAt(normals, right)[0], 156);

    const RgbaImage nDotL = view(DebugView::NDotL);
    EXPECT_GT(colorAt(nDotL, right)[0], colorAt(nDotL, left)[0] + 60);
    EXPECT_EQ(colorAt(nDotL, right)[0], colorAt(nDotL, right)[1]) << "grey";

    const RgbaImage band = view(DebugView::Band);
    std::set<Color> expected{{0, 0, 255, 255}};
    for (uint32_t k = 0; k <= request.levels; ++k) {
      const int grey = int(std::lround(255.0 * k / request.levels));
      expected.insert({grey, grey, grey, 255});
    }
    EXPECT_EQ(distinctColors(band), expected) << shadingName(shading);

    const RgbaImage depth = view(DebugView::Depth);
    // Near the left silhouette the sphere is about a radius farther than at its centre.
    std::size_t silhouette = (w / 2) * w;
    while (colorAt(depth, silhouette) == Color{0, 0, 255, 255}) ++silhouette;
    EXPECT_GT(colorAt(depth, centre)[0], colorAt(depth, silhouette + 2)[0] + 30)
        << shadingName(shading);
  }
  // A pipeline without the toon options shows the view through cel.
  BuiltinRender phong = bandRequest(Shading::Phong);
  phong.toon.debugView = DebugView::Band;
  BuiltinRender cel = bandRequest(Shading::Cel);
  cel.toon.debugView = DebugView::Band;
  EXPECT_EQ(render(phong).pixels, render(cel).pixels);
}

}  // namespace
}  // namespace celvk::test
