// Skins and morph targets on the GPU (render/mesh_deformer.h) against the CPU's reference
// (scene/rig.h deformedPosition): a strip of two quads whose upper row follows a second
// joint turned 90 degrees, and a morph target that slides the upper row sideways, must
// cover exactly the pixels that the CPU's posed triangles cover (pixel centres inside).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/rig.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

constexpr VkExtent2D kSkinnedSize{160, 160};

// Rows y = 0, 1, 2 of two vertices (x = -0.5, 0.5), facing +z; two quads.
Mesh strip() {
  Mesh mesh;
  mesh.name = "strip";
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 2; ++column)
      mesh.vertices.push_back(
          makeVertex({float(column) - 0.5f, float(row), 0.0f}, {0.0f, 0.0f, 1.0f}));
  mesh.indices = {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4};
  return mesh;
}

Scene sceneOf(const Mesh& mesh) {
  Scene scene = makeSingleModelScene(mesh, Material{.doubleSided = true}, Light{}, 1.0f);
  scene.camera = Camera{.eye = {0.0f, 1.0f, 5.0f}, .target = {0.0f, 1.0f, 0.0f}};
  scene.background = {0.0f, 0.0f, 0.0f};
  return scene;
}

// Which pixels the GPU drew (anything but the black background).
std::vector<char> drawnPixels(const Scene& scene) {
  GpuEnvironment& environment = gpu();
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, kSkinnedSize);
  const RgbaImage image =
      renderer.renderToImage(gpuScene, scene, {.shading = Shading::Flat, .levels = 4});
  std::vector<char> drawn(std::size_t(kSkinnedSize.width) * kSkinnedSize.height);
  for (std::size_t i = 0; i < drawn.size(); ++i)
    drawn[i] = image.pixels[i * 4] | image.pixels[i * 4 + 1] | image.pixels[i * 4 + 2];
  return drawn;
}

// The pixels whose centres lie inside a triangle of the mesh as the CPU poses it.
std::vector<char> expectedPixels(const Scene& scene) {
  const SceneObject& object = scene.objects[0];
  const Mesh& mesh = scene.meshes[object.mesh];
  const glm::mat4 clip =
      scene.camera.projection(float(kSkinnedSize.width) / float(kSkinnedSize.height)) *
      scene.camera.view() * object.transform;
  std::vector<glm::vec2> screen;
  for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
    const glm::vec4 p = clip * glm::vec4(deformedPosition(mesh, object, v), 1.0f);
    screen.push_back({(p.x / p.w + 1.0f) * 0.5f * float(kSkinnedSize.width),
                      (p.y / p.w + 1.0f) * 0.5f * float(kSkinnedSize.height)});
  }
  auto edge = [](glm::vec2 a, glm::vec2 b, glm::vec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  };
  std::vector<char> inside(std::size_t(kSkinnedSize.width) * kSkinnedSize.height, 0);
  for (std::uint32_t y = 0; y < kSkinnedSize.height; ++y)
    for (std::uint32_t x = 0; x < kSkinnedSize.width; ++x) {
      const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec2 a = screen[mesh.indices[t]], b = screen[mesh.indices[t + 1]],
                        c = screen[mesh.indices[t + 2]];
        const float e0 = edge(a, b, centre), e1 = edge(b, c, centre), e2 = edge(c, a, centre);
        if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))
          inside[std::size_t(y) * kSkinnedSize.width + x] = 1;
      }
    }
  return inside;
}

struct CoverageComparison {
  std::size_t expected = 0;  // pixels the CPU covers
  std::size_t differing = 0;
};

CoverageComparison compare(const std::vector<char>& drawn, const std::vector<char>& expected) {
  CoverageComparison result;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    result.expected += expected[i] != 0;
    result.differing += (drawn[i] != 0) != (expected[i] != 0);
  }
  return result;
}

// Rasterization rules decide pixels whose centre lies on an edge exactly; the edges of
// this picture are a few hundred pixels long, so a handful may go either way.
constexpr std::size_t kEdgeAllowance = 8;

TEST_F(GpuTest, ASkinnedStripCoversThePixelsOfItsCpuPose) {
  Mesh mesh = strip();
  mesh.skin.resize(mesh.vertices.size());
  for (std::size_t v = 4; v < 6; ++v) mesh.skin[v].joints = glm::uvec4(1, 0, 0, 0);
  Scene scene = sceneOf(mesh);
  // Joint 1 turns the upper row 90 degrees about z around (0, 1, 0): the top quad folds
  // over to the left.
  const glm::mat4 turn = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)) *
                         glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                         glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f));
  scene.objects[0].joints = {glm::mat4(1.0f), turn};

  const std::vector<char> drawn = drawnPixels(scene);
  const CoverageComparison posed = compare(drawn, expectedPixels(scene));
  EXPECT_GT(posed.expected, 1000u);
  EXPECT_LE(posed.differing, kEdgeAllowance) << "of " << posed.expected << " covered pixels";

  // Break-check: the bind pose covers other pixels, many of them.
  Scene bind = scene;
  bind.objects[0].joints = {glm::mat4(1.0f), glm::mat4(1.0f)};
  EXPECT_GT(compare(drawn, expectedPixels(bind)).differing, 1000u);
}

// A skeleton scaled by -1 in x mirrors the strip: its triangles wind clockwise on screen, so
// a one-sided material is drawn only if the front face flips with the skin.
TEST_F(GpuTest, AMirroringSkinFlipsTheWinding) {
  Mesh mesh = strip();
  mesh.skin.resize(mesh.vertices.size());
  Scene scene = makeSingleModelScene(mesh, Material{}, Light{}, 1.0f);
  scene.camera = Camera{.eye = {0.0f, 1.0f, 5.0f}, .target = {0.0f, 1.0f, 0.0f}};
  scene.background = {0.0f, 0.0f, 0.0f};
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)) *
                           glm::translate(glm::mat4(1.0f), glm::vec3(0.25f, 0.0f, 0.0f));
  scene.objects[0].joints = {mirror};
  const CoverageComparison mirrored = compare(drawnPixels(scene), expectedPixels(scene));
  EXPECT_GT(mirrored.expected, 1000u);
  EXPECT_LE(mirrored.differing, kEdgeAllowance) << "of " << mirrored.expected << " pixels";
}

TEST_F(GpuTest, AMorphTargetMovesTheStripAsItsWeightSays) {
  Mesh mesh = strip();
  MorphTarget slide;
  slide.positions.assign(mesh.vertices.size(), glm::vec3(0.0f));
  slide.positions[4] = slide.positions[5] = glm::vec3(1.0f, 0.0f, 0.0f);
  mesh.targets = {slide};
  for (const float weight : {0.0f, 0.5f, 1.0f}) {
    Scene scene = sceneOf(mesh);
    scene.objects[0].morphWeights = {weight};
    const CoverageComparison result = compare(drawnPixels(scene), expectedPixels(scene));
    EXPECT_GT(result.expected, 1000u);
    EXPECT_LE(result.differing, kEdgeAllowance) << "weight " << weight;
  }
}

TEST_F(GpuTest, PosingARigMovesTheGpuPictureFrameByFrame) {
  // One GpuScene, re-posed between frames as the demo does: the picture follows the
  // scene's objects, not what was uploaded.
  Mesh mesh = strip();
  mesh.skin.resize(mesh.vertices.size());
  for (std::size_t v = 4; v < 6; ++v) mesh.skin[v].joints = glm::uvec4(1, 0, 0, 0);
  Scene scene = sceneOf(mesh);
  scene.objects[0].joints = {glm::mat4(1.0f), glm::mat4(1.0f)};
  GpuEnvironment& environment = gpu();
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, kSkinnedSize);
  const FrameSettings settings{.shading = Shading::Flat, .levels = 4};
  const RgbaImage rest = renderer.renderToImage(gpuScene, scene, settings);
  scene.objects[0].joints[1] =
      glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 0.0f, 0.0f));  // the top row slides
  const RgbaImage moved = renderer.renderToImage(gpuScene, scene, settings);
  scene.objects[0].joints[1] = glm::mat4(1.0f);
  const RgbaImage back = renderer.renderToImage(gpuScene, scene, settings);
  EXPECT_NE(rest.pixels, moved.pixels);
  EXPECT_EQ(rest.pixels, back.pixels);
}

}  // namespace
}  // namespace celvk::test
