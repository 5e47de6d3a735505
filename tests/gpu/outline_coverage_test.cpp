// The Sobel outline pass shades only the tiles near the objects (GpuScene::markCoverage,
// scene/tile_cover.h). Skipping the rest must change no pixel: on scenes with several
// overlapping objects, thin geometry, objects cut by the near plane or partly off screen,
// at widths 1 to 4 and odd resolutions, the tiled pass gives the same bytes as the pass
// over the whole target, in the overlay and in the mask view.
#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

glm::mat4 place(const glm::vec3& at, const glm::vec3& scale, float angle = 0.0f,
                const glm::vec3& axis = {0.0f, 1.0f, 0.0f}) {
  return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), at), angle, axis), scale);
}

// The built-in meshes placed by `transforms` (mesh name, transform), one material, one light.
Scene sceneOf(const std::vector<std::pair<std::string, glm::mat4>>& objects) {
  Scene scene;
  for (const auto& [mesh, transform] : objects) {
    scene.meshes.push_back(*makeBuiltinMesh(mesh));
    scene.objects.push_back(
        {.mesh = std::uint32_t(scene.meshes.size() - 1), .transform = transform});
  }
  scene.materials.push_back(Material{.diffuse = {0.3f, 0.6f, 0.9f}});
  scene.lights.push_back(Light{});
  scene.models.push_back(
      {.name = "test", .firstObject = 0, .objectCount = std::uint32_t(objects.size())});
  scene.background = {0.9f, 0.85f, 0.2f};
  return scene;
}

struct CoverageCase {
  const char* name;
  Scene scene;
  VkExtent2D size;
  bool mostlyBackground;  // the tiles must then skip a good part of the target
};

std::vector<CoverageCase> cases() {
  std::vector<CoverageCase> all;
  {  // several objects, overlapping on screen, one partly off its left edge
    Scene scene = sceneOf({{"sphere", place({0.0f, 0.0f, 0.0f}, glm::vec3(0.6f))},
                           {"torus", place({0.7f, 0.3f, -0.8f}, glm::vec3(0.8f), 1.0f)},
                           {"knot", place({-0.6f, -0.4f, 0.5f}, glm::vec3(0.7f), 0.5f)},
                           {"cube", place({-2.4f, 0.6f, -0.5f}, glm::vec3(0.4f), 0.7f)}});
    scene.camera = {.eye = {0.3f, 0.8f, 4.0f}, .nearPlane = 1.0f, .farPlane = 9.0f};
    all.push_back({"several", std::move(scene), {397, 263}, true});
  }
  {  // thin geometry: a pole, a plate seen nearly edge-on, a small far sphere
    Scene scene =
        sceneOf({{"cube", place({-0.8f, 0.0f, 0.0f}, {0.012f, 1.2f, 0.012f}, 0.3f, {0, 0, 1})},
                 {"cube", place({0.4f, 0.1f, 0.0f}, {1.0f, 0.01f, 0.6f}, 0.08f, {1, 0, 0})},
                 {"sphere", place({1.2f, 0.9f, -3.0f}, glm::vec3(0.04f))}});
    scene.camera = {.eye = {0.0f, 0.2f, 4.0f}, .nearPlane = 0.5f, .farPlane = 12.0f};
    all.push_back({"thin", std::move(scene), {333, 97}, true});
  }
  {  // the near plane cuts a floor that runs under and behind the eye, and a torus
    Scene scene = sceneOf({{"cube", place({0.0f, -0.6f, 2.0f}, {3.0f, 0.05f, 4.0f})},
                           {"torus", place({0.3f, -0.2f, 3.1f}, glm::vec3(0.5f), 1.2f, {1, 0, 0})},
                           {"knot", place({-0.3f, 0.1f, 0.0f}, glm::vec3(0.8f))}});
    scene.camera = {.eye = {0.0f, 0.0f, 3.5f}, .nearPlane = 0.3f, .farPlane = 20.0f};
    all.push_back({"near-plane", std::move(scene), {64, 251}, false});
  }
  {  // a cube face-on: its box's screen rectangle is its silhouette, so only the margin
     // holds the lines on the background side
    Scene scene = sceneOf({{"cube", place({0.0f, 0.0f, 0.0f}, glm::vec3(1.0f))}});
    scene.camera = {.eye = {0.0f, 0.0f, 6.0f}, .nearPlane = 1.0f, .farPlane = 12.0f};
    all.push_back({"face-on", std::move(scene), {151, 149}, true});
  }
  return all;
}

TEST_F(GpuTest, TiledOutlineEqualsTheOutlineOverTheWholeTarget) {
  GpuEnvironment& environment = gpu();
  for (const CoverageCase& c : cases()) {
    GpuScene gpuScene(environment.context, environment.pipelines, c.scene);
    Renderer renderer(environment.context, environment.pipelines, c.size);
    for (const float width : {1.0f, 2.0f, 3.0f, 4.0f}) {
      for (const bool mask : {false, true}) {
        SCOPED_TRACE(std::string(c.name) + ", width " + std::to_string(width) +
                     (mask ? ", mask" : ", overlay"));
        OutlineSettings outline{
            .enabled = true, .color = {0.8f, 0.2f, 0.2f}, .widthPixels = width, .maskOnly = mask};
        FrameSettings settings{.shading = Shading::Cel, .levels = 4, .outline = outline};
        const RgbaImage tiled = renderer.renderToImage(gpuScene, c.scene, settings);
        TileCover cover(c.size.width, c.size.height, kOutlineTileSize);
        gpuScene.markCoverage(0, {}, outlineMargin(outline), cover);
        // The same coverage at one pixel a tile: what the 16-pixel tiles hide, a margin
        // or a screen rectangle too small, shows here (a line pixel left out).
        TileCover exact(c.size.width, c.size.height, 1);
        gpuScene.markCoverage(0, {}, outlineMargin(outline), exact);
        settings.outline.coverage = OutlineCoverage::Target;
        const RgbaImage full = renderer.renderToImage(gpuScene, c.scene, settings);
        ASSERT_EQ(tiled.pixels.size(), full.pixels.size());
        std::size_t differing = 0, lines = 0, linesOutside = 0;
        for (std::size_t i = 0; i < full.pixels.size(); i += 4) {
          differing += !std::equal(&full.pixels[i], &full.pixels[i + 4], &tiled.pixels[i]);
          const bool line =
              mask ? full.pixels[i] > 127 : full.pixels[i] == 204 && full.pixels[i + 1] == 51;
          lines += line;
          const std::size_t pixel = i / 4;
          linesOutside += line && !exact.marked(std::uint32_t(pixel % c.size.width),
                                                std::uint32_t(pixel / c.size.width));
        }
        EXPECT_EQ(differing, 0u) << "pixels the tiles lost";
        EXPECT_EQ(linesOutside, 0u) << "line pixels outside the pixel-exact coverage";
        EXPECT_GT(lines, 100u) << "the scene should have outlines";
        const std::size_t tiles = std::size_t(cover.columns()) * cover.rows();
        EXPECT_GT(cover.markedTiles(), 0u);
        if (c.mostlyBackground) {
          EXPECT_LT(double(cover.markedTiles()), 0.8 * double(tiles)) << "the tiles skip nothing";
        }
      }
    }
  }
}

}  // namespace
}  // namespace celvk::test
