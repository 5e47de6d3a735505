// Pixel helpers of the toon picture tests (tests/gpu/toon*_test.cpp, mtoon_test.cpp): a
// pixel as an RGBA array, the set of colours of a picture, and the sphere request they
// share, whose band colours have no rounding ties.
#pragma once

#include <array>
#include <cstddef>
#include <set>

#include "engine/io/image_file.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {

using Color = std::array<int, 4>;

inline std::size_t pixelCount(const RgbaImage& image) {
  return std::size_t(image.width) * image.height;
}

inline Color colorAt(const RgbaImage& image, std::size_t i) {
  return {image.pixels[i * 4], image.pixels[i * 4 + 1], image.pixels[i * 4 + 2],
          image.pixels[i * 4 + 3]};
}

inline std::set<Color> distinctColors(const RgbaImage& image) {
  std::set<Color> colors;
  for (std::size_t i = 0; i < pixelCount(image); ++i) colors.insert(colorAt(image, i));
  return colors;
}

// The built-in sphere in `shading` at M = 4 on a blue background, lit from the upper right.
inline BuiltinRender bandRequest(Shading shading) {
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

}  // namespace celvk::test
