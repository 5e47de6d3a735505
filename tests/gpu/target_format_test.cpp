// The colour target may be in the window's BGRA order (the demo renders in it so that
// presenting is a copy, not a converting blit): every pipeline and both outline modes then
// draw the same picture, and it reads back as RGBA like the default target's.
#include "engine/core/shader_module.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"

namespace celvk::test {
namespace {

class TargetFormatTest : public GpuTest {};

TEST_F(TargetFormatTest, BgraTargetDrawsAndReadsBackTheRgbaPicture) {
  GpuEnvironment& environment = gpu();
  const ShadingPipelines bgra(environment.context, resolveShaderDirectory(),
                              {.color = VK_FORMAT_B8G8R8A8_UNORM});
  std::optional<Mesh> mesh = makeBuiltinMesh("knot", 0);
  ASSERT_TRUE(mesh);
  Material material{};
  material.diffuse = {0.9f, 0.3f, 0.1f};  // red and blue far apart: a swap would show
  Scene scene = makeSingleModelScene(std::move(*mesh), material, Light{});
  scene.background = {0.1f, 0.2f, 0.7f};
  GpuScene rgbaScene(environment.context, environment.pipelines, scene);
  GpuScene bgraScene(environment.context, bgra, scene);
  Renderer rgbaRenderer(environment.context, environment.pipelines, {160, 120});
  Renderer bgraRenderer(environment.context, bgra, {160, 120});

  for (const Shading shading : {Shading::Flat, Shading::Phong, Shading::Cel})
    for (const OutlineMode mode : {OutlineMode::Sobel, OutlineMode::Hull}) {
      SCOPED_TRACE(std::string(shadingName(shading)) +
                   (mode == OutlineMode::Sobel ? " sobel" : " hull"));
      const FrameSettings settings{
          .shading = shading,
          .outline = {.enabled = true, .mode = mode, .color = {1.0f, 0.8f, 0.0f}}};
      const RgbaImage expected = rgbaRenderer.renderToImage(rgbaScene, scene, settings);
      const RgbaImage actual = bgraRenderer.renderToImage(bgraScene, scene, settings);
      ASSERT_EQ(actual.width, expected.width);
      EXPECT_TRUE(actual.pixels == expected.pixels) << "the BGRA target drew another picture";
      // The background's blue channel dominates in the readback, as it was cleared.
      EXPECT_GT(actual.pixels[2], actual.pixels[0]) << "red and blue swapped";
    }
}

}  // namespace
}  // namespace celvk::test
