// The outline pass, measured: on a smooth sphere the outline is a closed ring at the
// silhouette between 1 and `width` pixels thick with nothing inside; a cube's creases are
// outlined; off, it changes nothing; and goldens with it on.
#include <cmath>
#include <iostream>
#include <vector>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

struct Masks {
  std::vector<bool> object;   // pixels of the model (not background), from the render
  std::vector<bool> outline;  // pixels of the edge mask
  uint32_t width = 0, height = 0;
};

RgbaImage drawOutlined(const std::string& mesh, VkExtent2D size, const OutlineSettings& outline) {
  GpuEnvironment& environment = gpu();
  Light light;
  Scene scene = makeSingleModelScene(*makeBuiltinMesh(mesh), Material{}, light,
                                     float(size.width) / float(size.height));
  scene.background = {0.0f, 0.0f, 1.0f};
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, size);
  return renderer.renderToImage(gpuScene, scene,
                                {.shading = Shading::Flat, .levels = 4, .outline = outline});
}

Masks masksOf(const std::string& mesh, VkExtent2D size, float width) {
  OutlineSettings outline{.enabled = true, .widthPixels = width, .maskOnly = true};
  const RgbaImage mask = drawOutlined(mesh, size, outline);
  const RgbaImage shaded = drawOutlined(mesh, size, {});
  Masks masks;
  masks.width = size.width;
  masks.height = size.height;
  for (std::size_t i = 0; i < std::size_t(size.width) * size.height; ++i) {
    const uint8_t* s = &shaded.pixels[i * 4];
    masks.object.push_back(!(s[0] == 0 && s[1] == 0 && s[2] == 255));
    masks.outline.push_back(mask.pixels[i * 4] > 127);
  }
  return masks;
}

// Distance in pixels (Chebyshev-free: Euclidean over a window) from each object pixel to
// the nearest background pixel; large for pixels deep inside.
std::vector<float> distanceToBackground(const Masks& m, int window) {
  std::vector<float> distance(m.object.size(), 1e9f);
  for (int y = 0; y < int(m.height); ++y)
    for (int x = 0; x < int(m.width); ++x) {
      if (!m.object[y * m.width + x]) continue;
      for (int dy = -window; dy <= window; ++dy)
        for (int dx = -window; dx <= window; ++dx) {
          const int nx = x + dx, ny = y + dy;
          const bool outside = nx < 0 || ny < 0 || nx >= int(m.width) || ny >= int(m.height);
          if (outside || !m.object[ny * m.width + nx])
            distance[y * m.width + x] =
                std::min(distance[y * m.width + x], std::sqrt(float(dx * dx + dy * dy)));
        }
    }
  return distance;
}

class SphereRingTest : public GpuTest, public ::testing::WithParamInterface<float> {};

TEST_P(SphereRingTest, ClosedRingAtTheSilhouetteOnly) {
  const float width = GetParam();
  const Masks m = masksOf("sphere", {192, 192}, width);
  // Lines straddle the silhouette, width / 2 pixels on each side; at width 1 they lie on
  // the sphere only (outline_pass.h).
  const float perSide = width < 2.0f ? 1.0f : std::floor(width / 2.0f);
  const float backgroundSide = width < 2.0f ? 0.0f : perSide;
  const std::vector<float> inward = distanceToBackground(m, int(width) + 2);
  Masks inverted = m;
  for (std::size_t i = 0; i < inverted.object.size(); ++i) inverted.object[i] = !m.object[i];
  const std::vector<float> outward = distanceToBackground(inverted, int(width) + 2);
  std::size_t rim = 0, rimOutlined = 0, tooDeep = 0, tooFar = 0, interiorOutlined = 0;
  std::size_t outerRim = 0, outerRimOutlined = 0;
  for (std::size_t i = 0; i < m.object.size(); ++i) {
    if (!m.object[i]) {
      if (m.outline[i] && outward[i] > backgroundSide + 0.01f) tooFar++;
      const std::size_t x = i % m.width, y = i / m.width;
      const bool nearBorder = x < 4 || y < 4 || x + 4 >= m.width || y + 4 >= m.height;
      // The line's half on the background (the image border counts as "outside" above).
      if (outward[i] <= backgroundSide + 0.01f && !nearBorder) {
        outerRim++;
        outerRimOutlined += m.outline[i];
      }
      continue;
    }
    if (inward[i] <= 1.0f) {  // beside the background: the ring must cover it (closed)
      rim++;
      rimOutlined += m.outline[i];
    }
    if (m.outline[i] && inward[i] > perSide + 0.01f) tooDeep++;
    if (inward[i] > 2.0f * width + 2.0f) interiorOutlined += m.outline[i];
  }
  ASSERT_GT(rim, 100u) << "the sphere should have a long silhouette";
  EXPECT_EQ(rimOutlined, rim) << "the ring has gaps";
  EXPECT_EQ(tooDeep, 0u) << "outline pixels more than " << perSide << " px inside the sphere";
  EXPECT_EQ(tooFar, 0u) << "outline pixels more than " << backgroundSide
                        << " px out on the background";
  EXPECT_EQ(interiorOutlined, 0u) << "outline pixels in the smooth interior";
  // Width >= 2 straddles the silhouette: the background within width / 2 px is outlined.
  // Pixels a diagonal step away are not reached by the axis neighbours: allow some.
  if (width >= 2.0f) {
    ASSERT_GT(outerRim, 100u);
    EXPECT_GE(double(outerRimOutlined), 0.9 * double(outerRim)) << "no line on the background";
  }
}

INSTANTIATE_TEST_SUITE_P(Widths, SphereRingTest, ::testing::Values(1.0f, 2.0f, 4.0f));

TEST_F(GpuTest, CubeCreasesAreOutlined) {
  const Masks m = masksOf("cube", {192, 192}, 2.0f);
  const std::vector<float> distance = distanceToBackground(m, 8);
  // Pixels well inside the silhouette can only be outlined by the creases between faces.
  std::size_t interiorOutlined = 0;
  for (std::size_t i = 0; i < m.object.size(); ++i)
    if (m.object[i] && distance[i] > 6.0f) interiorOutlined += m.outline[i];
  // The framed cube shows three faces meeting in three crease lines of some 40+ px each.
  EXPECT_GT(interiorOutlined, 100u);
}

TEST_F(GpuTest, OutlineOffChangesNothing) {
  OutlineSettings off;
  off.enabled = false;
  off.widthPixels = 4.0f;  // settings without `enabled` must not matter
  const RgbaImage a = drawOutlined("knot", {128, 128}, off);
  const RgbaImage b = drawOutlined("knot", {128, 128}, {});
  EXPECT_EQ(a.pixels, b.pixels);
}

class OutlineGoldenTest : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(OutlineGoldenTest, MatchesGolden) {
  GpuEnvironment& environment = gpu();
  Light light;
  Material material;
  material.diffuse = {0.25f, 0.55f, 0.9f};
  Scene scene = makeSingleModelScene(*makeBuiltinMesh(GetParam()), material, light);
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, {256, 256});
  const RgbaImage image = renderer.renderToImage(
      gpuScene, scene,
      {.shading = Shading::Cel, .levels = 4, .outline = {.enabled = true, .widthPixels = 2.0f}});
  const ::testing::AssertionResult result =
      matchesGolden(std::string(GetParam()) + "-cel-outline", image);
  std::cout << result.message() << "\n";
  EXPECT_TRUE(result);
}

INSTANTIATE_TEST_SUITE_P(Builtins, OutlineGoldenTest,
                         ::testing::Values("sphere", "torus", "cube", "knot"));

}  // namespace
}  // namespace celvk::test
