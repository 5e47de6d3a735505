// The paper's promise, measured: a cel-shaded sphere shows exactly M + 1 colours of the
// form c * k / M (k = 0..M) besides the background, written unchanged into the UNORM target,
// so every pixel is the background or round(255 * c * k / M).
#include <cmath>
#include <set>
#include <sstream>

#include "support/gpu_environment.h"

namespace celvk::test {
namespace {

using Color = std::array<int, 4>;

std::set<Color> distinctColors(const RgbaImage& image) {
  std::set<Color> colors;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4)
    colors.insert({image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], image.pixels[i + 3]});
  return colors;
}

std::string describe(const std::set<Color>& colors) {
  std::ostringstream text;
  for (const Color& c : colors)
    text << "(" << c[0] << "," << c[1] << "," << c[2] << "," << c[3] << ") ";
  return text.str();
}

int toUnorm(float value) {
  return int(std::lround(255.0f * value));
}

class CelColorsTest : public GpuTest, public ::testing::WithParamInterface<uint32_t> {};

TEST_P(CelColorsTest, SphereShowsExactlyTheQuantizedColors) {
  const uint32_t levels = GetParam();
  BuiltinRender request;
  request.mesh = "sphere";
  request.shading = Shading::Cel;
  request.levels = levels;
  // Light to the side, so both the lit band k = M and the unlit band k = 0 face the camera.
  request.light.position = {3.0f, 1.0f, 2.0f};
  request.light.diffuse = {1.0f, 0.9f, 0.8f};
  request.material.diffuse = {0.72f, 0.42f, 0.4f};
  request.background = {0.0f, 0.0f, 1.0f};  // pure blue: no k * c can produce it
  request.size = {256, 256};

  const glm::vec3 c = request.light.diffuse * request.material.diffuse;
  std::set<Color> expected{{0, 0, 255, 255}};
  for (uint32_t k = 0; k <= levels; ++k) {
    const float band = float(k) / float(levels);
    for (int channel = 0; channel < 3; ++channel) {
      // The test is only exact when no expected value sits on a rounding tie.
      const float scaled = 255.0f * c[channel] * band;
      ASSERT_GT(std::abs(scaled - std::floor(scaled) - 0.5f), 0.01f)
          << "choose colours without rounding ties for M = " << levels;
    }
    expected.insert({toUnorm(c.r * band), toUnorm(c.g * band), toUnorm(c.b * band), 255});
  }

  const std::set<Color> actual = distinctColors(render(request));
  EXPECT_EQ(actual, expected) << "M = " << levels << "\n  actual:   " << describe(actual)
                              << "\n  expected: " << describe(expected);
}

INSTANTIATE_TEST_SUITE_P(Levels, CelColorsTest, ::testing::Values(1u, 2u, 3u, 4u, 6u, 8u));

}  // namespace
}  // namespace celvk::test
