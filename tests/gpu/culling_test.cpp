// Culling the back faces of closed double-sided meshes (GpuScene::draw) must change no
// pixel from outside and must not happen where the inside shows: with the eye inside the
// mesh every face is a back face, and a double-sided mesh still has to be seen.
#include <cstring>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/mesh_topology.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

constexpr VkExtent2D kCullingSize{192, 192};

RgbaImage drawMesh(const Mesh& mesh, bool doubleSided, const Camera* camera = nullptr) {
  GpuEnvironment& environment = gpu();
  Scene scene = makeSingleModelScene(mesh, Material{.doubleSided = doubleSided}, Light{},
                                     float(kCullingSize.width) / float(kCullingSize.height));
  if (camera) scene.camera = *camera;
  scene.background = {0.0f, 0.0f, 1.0f};
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, kCullingSize);
  return renderer.renderToImage(gpuScene, scene, {.shading = Shading::Gouraud, .levels = 4});
}

std::size_t backgroundPixels(const RgbaImage& image) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4)
    count += image.pixels[i] == 0 && image.pixels[i + 1] == 0 && image.pixels[i + 2] == 255;
  return count;
}

TEST_F(GpuTest, CullingAClosedDoubleSidedMeshChangesNoPixel) {
  const Mesh knot = *makeBuiltinMesh("knot");
  ASSERT_TRUE(isClosedSurface(knot));
  // The same knot with a tiny triangle hidden inside its tube (on the curve at t = 0,
  // kTorusKnotScale * (3, 0, 0)) is open, so it is drawn without culling: the reference.
  Mesh open = knot;
  const auto base = static_cast<std::uint32_t>(open.vertices.size());
  for (const glm::vec3& p :
       {glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(1.01f, 0.0f, 0.0f), glm::vec3(1.0f, 0.01f, 0.0f)})
    open.vertices.push_back(makeVertex(p, glm::vec3(0.0f, 0.0f, 1.0f)));
  open.indices.insert(open.indices.end(), {base, base + 1, base + 2});
  ASSERT_FALSE(isClosedSurface(open));

  const RgbaImage culled = drawMesh(knot, true);
  const RgbaImage reference = drawMesh(open, true);
  ASSERT_EQ(culled.pixels.size(), reference.pixels.size());
  EXPECT_LT(backgroundPixels(culled), culled.pixels.size() / 4);  // the knot is there
  EXPECT_EQ(std::memcmp(culled.pixels.data(), reference.pixels.data(), culled.pixels.size()), 0);
}

TEST_F(GpuTest, ADoubleSidedMeshSeenFromInsideShowsItsInside) {
  const Camera inside{.eye = glm::vec3(0.0f),
                      .target = glm::vec3(0.0f, 0.0f, -1.0f),
                      .nearPlane = 0.05f,
                      .farPlane = 10.0f};
  const Mesh cube = makeCube(1.0f);
  // One-sided, every face seen from inside is a back face: all culled, background only.
  EXPECT_EQ(backgroundPixels(drawMesh(cube, false, &inside)),
            kCullingSize.width * kCullingSize.height);
  // Double-sided, the inner faces must fill the view although the cube is closed.
  EXPECT_EQ(backgroundPixels(drawMesh(cube, true, &inside)), 0u);
  // Just outside the face at z = 1, closer than the near plane reaches sideways: the near
  // plane cuts the cube open, and the inside shows through the cut.
  const Camera grazing{.eye = glm::vec3(0.0f, 0.0f, 1.02f),
                       .target = glm::vec3(0.0f),
                       .nearPlane = 0.05f,
                       .farPlane = 10.0f};
  EXPECT_EQ(backgroundPixels(drawMesh(cube, true, &grazing)), 0u);
}

}  // namespace
}  // namespace celvk::test
