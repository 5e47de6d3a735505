// The paper's promise, measured: a cel-shaded sphere shows exactly M + 1 colours of the
// form c * k / M (k = 0..M) besides the background, written unchanged into the UNORM target,
// so every pixel is the background or round(255 * c * k / M). cel-pixel keeps the promise.
#include <cmath>
#include <set>
#include <sstream>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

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

  for (const Shading shading : {Shading::Cel, Shading::CelPixel}) {
    request.shading = shading;
    const std::set<Color> actual = distinctColors(render(request));
    EXPECT_EQ(actual, expected) << shadingName(shading) << ", M = " << levels
                                << "\n  actual:   " << describe(actual)
                                << "\n  expected: " << describe(expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, CelColorsTest, ::testing::Values(1u, 2u, 3u, 4u, 6u, 8u));

// The several-light rule (docs/rendering.md, "Pipelines") must reduce to one light: two
// lights at the same place with half the diffuse colour each are one light of the full
// colour, so both scenes render the same picture (up to float rounding at band edges).
// The light sits at the eye so that no visible vertex faces away from it: there the rules
// differ by design (one light interpolates the paper's raw L.N and clamps per fragment;
// several lights must clamp each light per vertex, or a light behind would cancel another).
TEST_F(GpuTest, TwoHalfLightsAtOnePlaceAreOneLight) {
  GpuEnvironment& environment = gpu();
  Light light;
  light.position = {3.0f, 1.0f, 2.0f};
  light.diffuse = {0.8f, 0.6f, 1.0f};
  Material material;
  material.diffuse = {0.7f, 0.5f, 0.3f};
  Scene one = makeSingleModelScene(*makeBuiltinMesh("sphere"), material, light);
  one.lights[0].position = one.camera.eye;
  Scene two = one;
  two.lights[0].diffuse *= 0.5f;
  two.lights.push_back(two.lights[0]);

  auto draw = [&](const Scene& scene) {
    GpuScene gpuScene(environment.context, environment.pipelines, scene);
    Renderer renderer(environment.context, environment.pipelines, {128, 128});
    return renderer.renderToImage(gpuScene, scene, {.shading = Shading::Cel, .levels = 4});
  };
  const ImageDifference difference = compareImages(draw(two), draw(one), 1);
  EXPECT_TRUE(difference.sizesMatch);
  EXPECT_LE(difference.differingFraction, 0.002)
      << difference.differingPixels << " pixels differ by more than 1/255";
}

}  // namespace
}  // namespace celvk::test
