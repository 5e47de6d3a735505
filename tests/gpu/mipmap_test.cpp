// Mipmaps as the sampler asks: a fine black and white checker seen from far away (16 repeats
// of 64 texels across about 40 pixels) is an even grey through its mip levels, and aliases
// into black and white specks without them (a glTF sampler's plain LINEAR minification).
#include <cmath>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

class MipmapTest : public GpuTest {};

Mesh repeatedQuad(float repeats) {
  Mesh mesh;
  mesh.name = "quad";
  const glm::vec3 normal(0.0f, 0.0f, 1.0f);
  for (const auto& [x, y] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}}) {
    Vertex vertex = makeVertex({x, y, 0.0f}, normal);
    vertex.texcoord = glm::vec2(x + 1.0f, y + 1.0f) * 0.5f * repeats;
    mesh.vertices.push_back(vertex);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

struct Spread {
  double mean = 0.0;
  double deviation = 0.0;
  std::size_t pixels = 0;
};

// The red channel over the pixels of the middle of the picture, well inside the quad.
Spread middleSpread(const RgbaImage& image) {
  double sum = 0.0, squares = 0.0;
  std::size_t count = 0;
  for (std::uint32_t y = image.height * 3 / 8; y < image.height * 5 / 8; ++y)
    for (std::uint32_t x = image.width * 3 / 8; x < image.width * 5 / 8; ++x) {
      const double red = image.pixels[(std::size_t(y) * image.width + x) * 4];
      sum += red;
      squares += red * red;
      ++count;
    }
  const double mean = sum / double(count);
  return {mean, std::sqrt(std::max(0.0, squares / double(count) - mean * mean)), count};
}

RgbaImage renderChecker(TextureMipmap mipmap) {
  GpuEnvironment& environment = gpu();
  Scene scene = makeSingleModelScene(repeatedQuad(16.0f), Material{}, Light{});
  scene.camera.eye = {0.0f, 0.0f, 5.0f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.materials[0].diffuse = glm::vec4(1.0f);
  Texture checker;
  checker.name = "checker";
  checker.image.width = checker.image.height = 64;
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      const std::uint8_t v = (x + y) % 2 ? 255 : 0;
      checker.image.pixels.insert(checker.image.pixels.end(), {v, v, v, 255});
    }
  checker.mipmap = mipmap;
  scene.textures.push_back(checker);
  scene.materials[0].texture(MaterialTexture::BaseColor).texture = 0;
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, {96, 96});
  return renderer.renderToImage(gpuScene, scene, {.shading = Shading::Flat});
}

TEST_F(MipmapTest, AMinifiedCheckerIsGreyThroughItsMipLevelsAndSpecklesWithout) {
  const Spread mipmapped = middleSpread(renderChecker(TextureMipmap::Linear));
  const Spread single = middleSpread(renderChecker(TextureMipmap::None));
  ASSERT_GT(mipmapped.pixels, 100u);
  // Linear-light grey 0.5, written as it is into the UNORM target: 128 of 255.
  EXPECT_NEAR(mipmapped.mean, 128.0, 8.0);
  EXPECT_LT(mipmapped.deviation, 10.0) << mipmapped.deviation;
  // Level 0 alone: each pixel's bilinear footprint lands on a few texels of the checker at
  // random, between black and white (a deviation of 39 of 255 here, 0 through the levels).
  EXPECT_GT(single.deviation, 25.0) << "level 0 alone aliases (mean " << single.mean << ")";
  EXPECT_GT(single.deviation, 10.0 * mipmapped.deviation);
}

}  // namespace
}  // namespace celvk::test
