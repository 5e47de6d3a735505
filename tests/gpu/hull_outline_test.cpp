// The inverted-hull outline, measured: around the cube the rim is closed, corners included
// (the tear that welded normals prevent), and as wide as asked; inside the sphere it draws
// nothing; mask and world-unit widths behave; goldens on the cube and the sphere.
#include <cmath>
#include <iostream>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

constexpr glm::vec3 kBackground{0.0f, 0.0f, 1.0f};
constexpr glm::vec3 kLineColor{1.0f, 0.0f, 1.0f};  // no flat-shaded pixel is magenta

RgbaImage draw(const std::string& mesh, VkExtent2D size, const OutlineSettings& outline,
               const glm::mat4& transform = glm::mat4(1.0f)) {
  GpuEnvironment& environment = gpu();
  Scene scene = makeSingleModelScene(*makeBuiltinMesh(mesh), Material{}, Light{},
                                     float(size.width) / float(size.height));
  scene.objects.front().transform = transform;
  scene.background = kBackground;
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, size);
  return renderer.renderToImage(gpuScene, scene,
                                {.shading = Shading::Flat, .levels = 4, .outline = outline});
}

OutlineSettings hull(float widthPixels) {
  OutlineSettings outline{.enabled = true, .mode = OutlineMode::Hull, .color = kLineColor};
  outline.widthPixels = widthPixels;
  return outline;
}

bool isColor(const RgbaImage& image, std::size_t pixel, const glm::vec3& color) {
  for (int c = 0; c < 3; ++c)
    if (image.pixels[pixel * 4 + c] != uint8_t(std::lround(color[c] * 255.0f))) return false;
  return true;
}

// For each pixel, the Euclidean distance (up to `window`) to the nearest pixel where
// `inside` is false; 0 where `inside` is false, `window + 1` when none is that close.
std::vector<float> distanceToOutside(const std::vector<bool>& inside, VkExtent2D size, int window) {
  std::vector<float> distance(inside.size(), 0.0f);
  const int w = int(size.width), h = int(size.height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!inside[y * w + x]) continue;
      float best = float(window + 1);
      for (int dy = -window; dy <= window; ++dy)
        for (int dx = -window; dx <= window; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < w && ny < h && !inside[ny * w + nx])
            best = std::min(best, std::sqrt(float(dx * dx + dy * dy)));
        }
      distance[y * w + x] = best;
    }
  return distance;
}

struct Rim {
  std::size_t ring = 0;  // background pixels within `cover` px of the object
  std::size_t ringOutlined = 0;
  std::size_t tooFar = 0;           // outline pixels farther out than the width allows
  std::size_t interiorChanged = 0;  // object pixels more than 1 px inside that changed
};

Rim measure(const std::string& mesh, float width, float cover, const glm::mat4& transform) {
  const VkExtent2D size{160, 160};
  const RgbaImage plain = draw(mesh, size, {}, transform);
  const RgbaImage outlined = draw(mesh, size, hull(width), transform);
  std::vector<bool> object(std::size_t(size.width) * size.height);
  for (std::size_t i = 0; i < object.size(); ++i) object[i] = !isColor(plain, i, kBackground);
  std::vector<bool> background(object.size());
  for (std::size_t i = 0; i < object.size(); ++i) background[i] = !object[i];
  const int window = int(width) + 3;
  const std::vector<float> outward = distanceToOutside(background, size, window);
  const std::vector<float> inward = distanceToOutside(object, size, window);
  Rim rim;
  for (std::size_t i = 0; i < object.size(); ++i) {
    const bool line = isColor(outlined, i, kLineColor);
    if (background[i]) {
      if (outward[i] <= cover) {
        rim.ring++;
        rim.ringOutlined += line;
      }
      if (line && outward[i] > width + 1.0f) rim.tooFar++;
    } else if (inward[i] > 1.5f) {
      for (int c = 0; c < 4; ++c)
        if (plain.pixels[i * 4 + c] != outlined.pixels[i * 4 + c]) {
          rim.interiorChanged++;
          break;
        }
    }
  }
  return rim;
}

// Turned so that corners of the cube point sideways, up and down on screen: where face
// normals would pull the hull's faces apart and leave a notch in the rim.
class CubeHullTest : public GpuTest, public ::testing::WithParamInterface<int> {};

TEST_P(CubeHullTest, RimIsClosedAtTheCorners) {
  const float angle = float(GetParam());
  const glm::mat4 turn =
      glm::rotate(glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::vec3(0.0f, 1.0f, 0.0f)),
                  glm::radians(angle * 0.7f), glm::vec3(1.0f, 0.0f, 0.0f));
  // At 4 pixels, every background pixel within 1.5 of the cube (diagonal neighbours at a
  // corner included) must be covered.
  const Rim rim = measure("cube", 4.0f, 1.5f, turn);
  ASSERT_GT(rim.ring, 200u) << "the cube should have a long silhouette";
  EXPECT_EQ(rim.ringOutlined, rim.ring) << "the rim has gaps";
  EXPECT_EQ(rim.tooFar, 0u) << "outline pixels more than 5 px out";
  EXPECT_EQ(rim.interiorChanged, 0u) << "the hull shows inside the cube";
}

INSTANTIATE_TEST_SUITE_P(Turns, CubeHullTest, ::testing::Values(0, 30, 45, 60));

class SphereHullTest : public GpuTest, public ::testing::WithParamInterface<float> {};

TEST_P(SphereHullTest, RingAroundTheSilhouetteAndNothingInside) {
  const float width = GetParam();
  const Rim rim = measure("sphere", width, width - 1.0f, glm::mat4(1.0f));
  ASSERT_GT(rim.ring, 100u);
  EXPECT_EQ(rim.ringOutlined, rim.ring) << "the ring is thinner than " << width - 1.0f << " px";
  EXPECT_EQ(rim.tooFar, 0u) << "outline pixels more than " << width + 1.0f << " px out";
  EXPECT_EQ(rim.interiorChanged, 0u) << "outline pixels inside the sphere";
}

INSTANTIATE_TEST_SUITE_P(Widths, SphereHullTest, ::testing::Values(2.0f, 4.0f, 8.0f));

TEST_F(GpuTest, HullWidthInWorldUnitsGrowsWithTheWidth) {
  // The framed sphere has radius 1: 0.05 and 0.1 world units are a few pixels at 160x160.
  auto outlined = [](float widthWorld) {
    OutlineSettings outline = hull(2.0f);
    outline.widthUnits = OutlineWidthUnits::World;
    outline.widthWorld = widthWorld;
    const RgbaImage image = draw("sphere", {160, 160}, outline);
    std::size_t count = 0;
    for (std::size_t i = 0; i < std::size_t(160) * 160; ++i) count += isColor(image, i, kLineColor);
    return count;
  };
  const std::size_t thin = outlined(0.05f), thick = outlined(0.1f);
  EXPECT_GT(thin, 200u);
  // Twice the width: about twice the ring's area (the ring is thin against the radius).
  EXPECT_GT(double(thick), 1.8 * double(thin));
  EXPECT_LT(double(thick), 2.3 * double(thin));
}

TEST_F(GpuTest, HullMaskIsTheRimAloneWhiteOnBlack) {
  OutlineSettings outline = hull(3.0f);
  outline.maskOnly = true;
  const RgbaImage mask = draw("sphere", {128, 128}, outline);
  const RgbaImage plain = draw("sphere", {128, 128}, {});
  std::size_t white = 0, other = 0, whiteOnObject = 0;
  for (std::size_t i = 0; i < std::size_t(128) * 128; ++i) {
    if (isColor(mask, i, glm::vec3(1.0f))) {
      white++;
      whiteOnObject += !isColor(plain, i, kBackground);
    } else if (!isColor(mask, i, glm::vec3(0.0f))) {
      other++;
    }
  }
  EXPECT_GT(white, 100u);
  EXPECT_EQ(other, 0u) << "the mask has pixels neither black nor white";
  EXPECT_EQ(whiteOnObject, 0u) << "the rim lies outside the silhouette";
}

class HullGoldenTest : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(HullGoldenTest, MatchesGolden) {
  GpuEnvironment& environment = gpu();
  Material material;
  material.diffuse = {0.25f, 0.55f, 0.9f};
  Scene scene = makeSingleModelScene(*makeBuiltinMesh(GetParam()), material, Light{});
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, {256, 256});
  OutlineSettings outline{.enabled = true, .mode = OutlineMode::Hull, .color = {0.95f, 0.9f, 0.8f}};
  outline.widthPixels = 3.0f;
  const RgbaImage image = renderer.renderToImage(
      gpuScene, scene, {.shading = Shading::Cel, .levels = 4, .outline = outline});
  const ::testing::AssertionResult result =
      matchesGolden(std::string(GetParam()) + "-cel-hull", image);
  std::cout << result.message() << "\n";
  EXPECT_TRUE(result);
}

INSTANTIATE_TEST_SUITE_P(Builtins, HullGoldenTest, ::testing::Values("cube", "sphere"));

}  // namespace
}  // namespace celvk::test
