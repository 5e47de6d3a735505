// glTF alpha modes, emission and unlit materials. MASK in the six pipelines: a quad whose texture
// is transparent on its left half and opaque on its right draws nothing of the left half (in colour
// and in the Sobel outline's normal-depth input alike, so the outline runs along the cut), and what
// it draws is opaque in the PNG.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "engine/io/model_file.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/test_output.h"
#include "tests/support/textured_quad.h"

namespace celvk::test {
namespace {

constexpr VkExtent2D kSize{128, 128};

Scene maskedScene(std::optional<float> cutoff) {
  Material material{.diffuse = glm::vec3(1.0f)};
  material.texture(MaterialTexture::BaseColor).texture = 0;
  material.alphaCutoff = cutoff;
  // The quad uses material 1, so that a shader reading no material index (0) fails.
  Mesh quad = texturedQuad();
  for (Vertex& vertex : quad.vertices) vertex.material = 1;
  Scene scene = makeSingleModelScene(quad, Material{}, Light{.position = {0, 0, 3}});
  scene.materials.push_back(material);
  scene.camera = Camera{.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.background = {0.0f, 0.0f, 1.0f};
  // 2x1 texels: the left one white with alpha 0.2, the right one white and opaque.
  Texture texture{.name = "half",
                  .image = {2, 1, {255, 255, 255, 51, 255, 255, 255, 255}},
                  .magFilter = TextureFilter::Nearest,
                  .minFilter = TextureFilter::Nearest,
                  .mipmap = TextureMipmap::None,
                  .wrapU = TextureWrap::ClampToEdge,
                  .wrapV = TextureWrap::ClampToEdge};
  scene.textures.push_back(texture);
  return scene;
}

struct Halves {
  std::size_t leftDrawn = 0, rightDrawn = 0, notOpaque = 0;
  // Left-half pixels drawn that are not black outline within 3 pixels of the cut.
  std::size_t leftBeyondTheLine = 0;
};

Halves measure(const RgbaImage& image) {
  Halves halves;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const bool background = p[0] == 0 && p[1] == 0 && p[2] == 255;
      if (!background) (x < image.width / 2 ? halves.leftDrawn : halves.rightDrawn)++;
      const bool line = p[0] == 0 && p[1] == 0 && p[2] == 0 && x + 3 >= image.width / 2;
      if (!background && x < image.width / 2 && !line) halves.leftBeyondTheLine++;
      if (!background && p[3] != 255) halves.notOpaque++;
    }
  return halves;
}

class AlphaMaskTest : public GpuTest, public ::testing::WithParamInterface<Shading> {};

TEST_P(AlphaMaskTest, TheTransparentHalfIsCutOutAndTheRestIsOpaque) {
  GpuEnvironment& environment = gpu();
  for (const bool outline : {false, true}) {
    const Scene scene = maskedScene(0.5f);
    GpuScene gpuScene(environment.context, environment.pipelines, scene);
    Renderer renderer(environment.context, environment.pipelines, kSize);
    FrameSettings settings{.shading = GetParam(), .levels = 4};
    settings.outline.enabled = outline;
    const Halves masked = measure(renderer.renderToImage(gpuScene, scene, settings));
    // The Sobel outline follows the cut-out: its line runs along the cut, on both sides.
    if (outline)
      EXPECT_GT(masked.leftDrawn, 50u);
    else
      EXPECT_EQ(masked.leftDrawn, 0u);
    EXPECT_EQ(masked.leftBeyondTheLine, 0u) << "outline " << outline;
    EXPECT_GT(masked.rightDrawn, 2000u) << "outline " << outline;
    EXPECT_EQ(masked.notOpaque, 0u) << "outline " << outline;
  }
  // Break-check: without the cutoff (BLEND's alpha, drawn unsorted) the left half shows.
  const Scene plain = maskedScene(std::nullopt);
  GpuScene gpuScene(environment.context, environment.pipelines, plain);
  Renderer renderer(environment.context, environment.pipelines, kSize);
  EXPECT_GT(measure(renderer.renderToImage(gpuScene, plain, {.shading = GetParam(), .levels = 4}))
                .leftDrawn,
            2000u);
}

INSTANTIATE_TEST_SUITE_P(Pipelines, AlphaMaskTest,
                         ::testing::Values(Shading::Flat, Shading::Gouraud, Shading::Phong,
                                           Shading::Cel, Shading::CelVertex, Shading::CelPixel),
                         [](const ::testing::TestParamInfo<Shading>& parameter) {
                           return std::string(shadingName(parameter.param)) == "cel-vertex"
                                      ? std::string("CelVertex")
                                  : std::string(shadingName(parameter.param)) == "cel-pixel"
                                      ? std::string("CelPixel")
                                      : std::string(shadingName(parameter.param));
                         });

// The inverted hull cuts out with its surface: a sphere whose every texel is below the
// cutoff draws nothing, hull included (without the cut, the hull's ring would show).
TEST_F(GpuTest, TheInvertedHullOfACutOutSurfaceIsCutOutToo) {
  GpuEnvironment& environment = gpu();
  for (const std::optional<float> cutoff : {std::optional<float>(0.5f), std::optional<float>()}) {
    Scene scene = maskedScene(cutoff);
    scene.meshes[0] = *makeBuiltinMesh("sphere");
    for (Vertex& vertex : scene.meshes[0].vertices) {
      vertex.material = 1;
      vertex.texcoord = glm::vec2(0.25f, 0.5f);  // the transparent texel
    }
    GpuScene gpuScene(environment.context, environment.pipelines, scene);
    Renderer renderer(environment.context, environment.pipelines, kSize);
    FrameSettings settings{.shading = Shading::Cel, .levels = 4};
    settings.outline.enabled = true;
    settings.outline.mode = OutlineMode::Hull;
    const Halves drawn = measure(renderer.renderToImage(gpuScene, scene, settings));
    if (cutoff)
      EXPECT_EQ(drawn.leftDrawn + drawn.rightDrawn, 0u);
    else
      EXPECT_GT(drawn.leftDrawn + drawn.rightDrawn, 1000u);
  }
}

// A glTF quad over x, y in -1..1 whose 2x1 texture (nearest) is red with alpha 0.2 on the
// left and opaque green on the right, with `material` (JSON members) as its material.
Scene gltfQuad(const std::string& name, const std::string& material) {
  const std::filesystem::path file = testOutputDir() / (name + ".gltf");
  std::ofstream(file) << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_texture_transform"],
 "buffers":[{"byteLength":140,"uri":"data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAACAPwAAgD8AAAAAAACAvwAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAgD8AAIA/AACAPwAAgD8AAAAAAAAAAAAAAAAAAAEAAgAAAAIAAwA="}],
 "bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
                {"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":12}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
              {"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},
              {"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
              {"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"}],
 "images":[{"uri":"data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8BgzPCf4T8ADPwDMQPc6PAAAAAASUVORK5CYII="}],
 "samplers":[{"magFilter":9728,"minFilter":9728}],
 "textures":[{"source":0,"sampler":0}],
 "materials":[{)" + material +
                             R"(}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"material":0}]}],
 "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
  Scene scene;
  addModel(scene, loadModelFile(file), glm::mat4(1.0f));
  scene.lights.push_back(Light{});
  scene.camera = Camera{.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.background = {0.0f, 0.0f, 1.0f};
  return scene;
}

// glTF's alpha modes and a texture offset end to end, from the file to the PNG: OPAQUE
// draws the faint texel opaque, MASK cuts it out, BLEND mixes it over the background, and
// an offset of half the texture swaps the halves.
TEST_F(GpuTest, GltfAlphaModesAndATextureOffsetReachThePng) {
  GpuEnvironment& environment = gpu();
  const std::string texture = R"("pbrMetallicRoughness":{"baseColorTexture":{"index":0)";
  struct Case {
    const char* name;
    std::string material;
    std::array<int, 4> left, right;  // RGBA at the left and right quarter; -1: background
  };
  const std::vector<Case> cases{
      {"opaque", texture + "}}", {255, 0, 0, 255}, {0, 255, 0, 255}},
      {"mask", texture + R"(}},"alphaMode":"MASK")", {-1, -1, -1, -1}, {0, 255, 0, 255}},
      {"blend", texture + R"(}},"alphaMode":"BLEND")", {51, 0, 204, 255}, {0, 255, 0, 255}},
      {"offset",
       texture + R"(,"extensions":{"KHR_texture_transform":{"offset":[0.5,0]}}}})",
       {0, 255, 0, 255},
       {255, 0, 0, 255}},
  };
  for (const Case& test : cases) {
    const Scene scene = gltfQuad(std::string("alpha-") + test.name, test.material);
    GpuScene gpuScene(environment.context, environment.pipelines, scene);
    Renderer renderer(environment.context, environment.pipelines, kSize);
    const RgbaImage image =
        renderer.renderToImage(gpuScene, scene, {.shading = Shading::Flat, .levels = 4});
    for (const auto& [x, expected] :
         {std::pair(kSize.width * 3 / 8, test.left), std::pair(kSize.width * 5 / 8, test.right)}) {
      const std::uint8_t* p = image.pixel(x, kSize.height / 2);
      const std::array<int, 4> background{0, 0, 255, 255};
      const std::array<int, 4> want = expected[0] < 0 ? background : expected;
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(p[c], want[c], 2) << test.name << " x " << x << " channel " << c;
    }
  }
}

// A flat quad at depth z, in `colour` with `alpha`, BLEND or not.
Mesh quadAt(float z, std::uint32_t material) {
  Mesh mesh;
  mesh.name = "quad";
  for (const glm::vec2 corner :
       {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
    Vertex vertex = makeVertex({corner.x, corner.y, z}, {0, 0, 1});
    vertex.material = material;
    mesh.vertices.push_back(vertex);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

// BLEND: two half-transparent quads, red behind green, over the blue background, drawn
// back to front whatever their order in the scene, "over" each other; the PNG is opaque.
TEST_F(GpuTest, BlendedSurfacesMixOverWhatIsBehindThemBackToFront) {
  GpuEnvironment& environment = gpu();
  for (const bool nearFirst : {false, true}) {
    Scene scene = makeSingleModelScene(quadAt(-0.5f, 0), Material{}, Light{});
    scene.camera = Camera{.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
    scene.background = {0.0f, 0.0f, 1.0f};
    scene.materials = {Material{.diffuse = {1, 0, 0}, .alpha = 0.5f},
                       Material{.diffuse = {0, 1, 0}, .alpha = 0.5f}};
    for (Material& material : scene.materials) material.blend = true;
    scene.meshes.push_back(quadAt(0.5f, 1));  // the green one, nearer the eye
    scene.objects.push_back({.mesh = 1});
    scene.models[0].objectCount = 2;
    if (nearFirst) std::swap(scene.objects[0], scene.objects[1]);
    GpuScene gpuScene(environment.context, environment.pipelines, scene);
    Renderer renderer(environment.context, environment.pipelines, kSize);
    const RgbaImage image =
        renderer.renderToImage(gpuScene, scene, {.shading = Shading::Flat, .levels = 4});
    // Red over blue: (0.5, 0, 0.5); green over that: (0.25, 0.5, 0.25), alpha 1.
    const std::uint8_t* centre = image.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_NEAR(centre[0], 64, 2) << "near first " << nearFirst;
    EXPECT_NEAR(centre[1], 128, 2) << "near first " << nearFirst;
    EXPECT_NEAR(centre[2], 64, 2) << "near first " << nearFirst;
    EXPECT_EQ(centre[3], 255) << "near first " << nearFirst;
    // The corner pixel is background only.
    const std::uint8_t* corner = image.pixel(0, 0);
    EXPECT_EQ(corner[2], 255);
  }
}

// emissiveFactor is added after the bands in every pipeline: a black quad that glows red
// is that red wherever it is drawn, whatever its lighting (band 0 of cel included).
TEST_F(GpuTest, EmissionIsAddedAfterTheBandsInEveryPipeline) {
  GpuEnvironment& environment = gpu();
  for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Cel,
                                Shading::CelVertex, Shading::CelPixel}) {
    Scene scene = makeSingleModelScene(quadAt(0.0f, 0), Material{}, Light{});
    scene.camera = Camera{.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
    scene.materials[0] = Material{.ambient = glm::vec3(0.0f),
                                  .diffuse = glm::vec3(0.0f),
                                  .specular = glm::vec3(0.0f),
                                  .emissive = {0.5f, 0.0f, 0.0f}};
    GpuScene gpuScene(environment.context, environment.pipelines, scene);
    Renderer renderer(environment.context, environment.pipelines, kSize);
    const RgbaImage image =
        renderer.renderToImage(gpuScene, scene, {.shading = shading, .levels = 4});
    const std::uint8_t* centre = image.pixel(kSize.width / 2, kSize.height / 2);
    EXPECT_NEAR(centre[0], 128, 1) << shadingName(shading);
    EXPECT_EQ(centre[1], 0) << shadingName(shading);
    EXPECT_EQ(centre[2], 0) << shadingName(shading);
  }
}

// KHR_materials_unlit: the base colour as it is in every pipeline, whatever the light.
TEST_F(GpuTest, AnUnlitMaterialIsItsBaseColourInEveryPipeline) {
  GpuEnvironment& environment = gpu();
  for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Cel,
                                Shading::CelVertex, Shading::CelPixel}) {
    for (const bool unlit : {true, false}) {
      Scene scene = makeSingleModelScene(quadAt(0.0f, 0), Material{}, Light{});
      scene.camera = Camera{.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
      scene.lights[0].position = {3.0f, 0.0f, 0.5f};  // grazing: lit, it is far from its colour
      scene.materials[0] = Material{.diffuse = {0.2f, 0.6f, 0.4f}};
      scene.materials[0].unlit = unlit;
      GpuScene gpuScene(environment.context, environment.pipelines, scene);
      Renderer renderer(environment.context, environment.pipelines, kSize);
      const RgbaImage image =
          renderer.renderToImage(gpuScene, scene, {.shading = shading, .levels = 4});
      const std::uint8_t* centre = image.pixel(kSize.width / 2, kSize.height / 2);
      const bool base = std::abs(centre[0] - 51) <= 1 && std::abs(centre[1] - 153) <= 1 &&
                        std::abs(centre[2] - 102) <= 1;
      if (shading == Shading::Flat || unlit)
        EXPECT_TRUE(base) << shadingName(shading) << " unlit " << unlit << ": " << int(centre[0])
                          << "," << int(centre[1]) << "," << int(centre[2]);
      else
        EXPECT_FALSE(base) << shadingName(shading) << " is lit";
    }
  }
}

}  // namespace
}  // namespace celvk::test
