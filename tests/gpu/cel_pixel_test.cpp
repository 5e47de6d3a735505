// cel-pixel against the paper's cel: the same bands, but the intensity comes from the
// interpolated normal per fragment instead of per vertex. Where a band covers a region both
// agree; they differ only near band edges, and less the finer the mesh (per-vertex
// intensity converges to the per-fragment one as the triangles shrink).
#include <algorithm>
#include <cmath>
#include <iostream>

#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

bool pixelsEqual(const RgbaImage& left, const RgbaImage& right, std::size_t i) {
  return std::equal(left.pixels.begin() + i * 4, left.pixels.begin() + i * 4 + 4,
                    right.pixels.begin() + i * 4);
}

struct Comparison {
  double differingFraction = 0.0;  // of all pixels
  int farthestFromEdge = 0;        // of the differing pixels, in the paper's cel image
};

Comparison compareCelWithCelPixel(std::uint32_t detail) {
  BuiltinRender request;
  request.mesh = "sphere";
  request.detail = detail;
  request.levels = 4;
  request.light.position = {3.0f, 1.0f, 2.0f};
  request.material.diffuse = {0.72f, 0.42f, 0.4f};
  request.shading = Shading::Cel;
  const RgbaImage cel = render(request);
  request.shading = Shading::CelPixel;
  const RgbaImage celPixel = render(request);
  Comparison result;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < std::size_t(cel.width) * cel.height; ++i) {
    if (pixelsEqual(cel, celPixel, i)) continue;
    ++differing;
    result.farthestFromEdge = std::max(result.farthestFromEdge, distanceToOtherColor(cel, i, 64));
  }
  result.differingFraction = double(differing) / double(std::size_t(cel.width) * cel.height);
  return result;
}

// Inside a band both pipelines give exactly the band's colour; only pixels near an edge of
// the paper's bands may change band, and some do (the two are different pipelines).
TEST_F(GpuTest, CelPixelAgreesWithCelAwayFromBandEdges) {
  const Comparison fine = compareCelWithCelPixel(0);  // the default 64 x 32 sphere
  std::cout << "default sphere: " << fine.differingFraction * 100.0
            << " % of pixels differ, farthest " << fine.farthestFromEdge
            << " px from a band edge\n";
  EXPECT_GT(fine.differingFraction, 0.0) << "cel-pixel rendered exactly what cel renders";
  // Measured: 5.6 % of the pixels, at most 5 px from an edge (band edges move by a few
  // pixels: interpolated per-vertex L.N runs below the per-fragment value between vertices).
  EXPECT_LT(fine.differingFraction, 0.08);
  EXPECT_LE(fine.farthestFromEdge, 8);
}

// On a coarse sphere the per-vertex intensity is a poor approximation: the band edges of
// cel are polygonal and move, so far more pixels differ than on the fine sphere.
TEST_F(GpuTest, CelAndCelPixelConvergeAsTheMeshGetsFiner) {
  const Comparison coarse = compareCelWithCelPixel(8);
  const Comparison fine = compareCelWithCelPixel(64);
  std::cout << "detail 8: " << coarse.differingFraction * 100.0
            << " %, detail 64: " << fine.differingFraction * 100.0 << " % of pixels differ\n";
  EXPECT_GT(coarse.differingFraction, 3.0 * fine.differingFraction);
}

}  // namespace
}  // namespace celvk::test
