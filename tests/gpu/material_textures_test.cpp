// The material textures beyond the base colour, on quads built in the test: the emissive
// texture in every pipeline, through its own KHR_texture_transform and coordinate set, and
// MToon's six (shade multiply, shading shift, matcap, rim multiply, outline width multiply
// and the UV animation with its mask) on the cel pipelines with the MToon option.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/textured_quad.h"

namespace celvk::test {
namespace {

constexpr VkExtent2D kTexturedSize{128, 128};

// 2x1 texels, nearest and repeating: `left` for u in 0..0.5, `right` for 0.5..1.
Texture halves(std::array<std::uint8_t, 4> left, std::array<std::uint8_t, 4> right,
               bool srgb = true) {
  Texture texture{
      .name = "halves",
      .image = {2, 1, {left[0], left[1], left[2], left[3], right[0], right[1], right[2], right[3]}},
      .srgb = srgb,
      .magFilter = TextureFilter::Nearest,
      .minFilter = TextureFilter::Nearest,
      .mipmap = TextureMipmap::None};
  return texture;
}

constexpr std::array<std::uint8_t, 4> kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255},
    kWhite{255, 255, 255, 255}, kBlack{0, 0, 0, 255};

// The quad seen face on from z = 3, lit from `light`, drawn with `material` (material 0).
Scene quadScene(const Material& material, glm::vec3 light = {0.0f, 0.0f, 3.0f}) {
  Scene scene = makeSingleModelScene(texturedQuad(), material, Light{.position = light});
  scene.camera = Camera{.eye = {0.0f, 0.0f, 3.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.background = {0.0f, 0.0f, 1.0f};
  return scene;
}

struct Picture {
  RgbaImage image;
  // The quad's pixels a quarter of the width in from either side, on the middle row.
  glm::ivec3 left() const { return at(image.width / 2 - image.width / 8); }
  glm::ivec3 right() const { return at(image.width / 2 + image.width / 8); }
  glm::ivec3 at(std::uint32_t x) const {
    const std::uint8_t* p = image.pixel(x, image.height / 2);
    return {p[0], p[1], p[2]};
  }
};

Picture draw(const Scene& scene, FrameSettings settings) {
  GpuEnvironment& environment = gpu();
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, kTexturedSize);
  return {renderer.renderToImage(gpuScene, scene, settings)};
}

// A black material that gives off white light through its emissive texture.
Material emissiveMaterial() {
  Material material{.ambient = glm::vec3(0.0f),
                    .diffuse = glm::vec3(0.0f),
                    .specular = glm::vec3(0.0f),
                    .emissive = glm::vec3(1.0f)};
  material.texture(MaterialTexture::Emissive).texture = 0;
  return material;
}

constexpr Shading kAllShadings[] = {Shading::Flat, Shading::Gouraud,   Shading::Phong,
                                    Shading::Cel,  Shading::CelVertex, Shading::CelPixel};

// The emissive texture multiplies the emission in every pipeline; its own transform (an offset
// of half the texture) and its own coordinate set (the mirrored one) each swap the halves.
TEST_F(GpuTest, TheEmissiveTextureReadsThroughItsOwnTransformAndSet) {
  for (const Shading shading : kAllShadings) {
    SCOPED_TRACE(std::string(shadingName(shading)));
    Scene scene = quadScene(emissiveMaterial());
    scene.textures.push_back(halves(kRed, kGreen));
    const Picture plain = draw(scene, {.shading = shading});
    EXPECT_EQ(plain.left(), glm::ivec3(255, 0, 0));
    EXPECT_EQ(plain.right(), glm::ivec3(0, 255, 0));
    Scene offset = scene;
    offset.materials[0].texture(MaterialTexture::Emissive).transform[2] = {0.5f, 0.0f, 1.0f};
    const Picture moved = draw(offset, {.shading = shading});
    EXPECT_EQ(moved.left(), glm::ivec3(0, 255, 0));
    EXPECT_EQ(moved.right(), glm::ivec3(255, 0, 0));
    Scene second = scene;
    second.materials[0].texture(MaterialTexture::Emissive).texcoord = 1;
    const Picture mirrored = draw(second, {.shading = shading});
    EXPECT_EQ(mirrored.left(), glm::ivec3(0, 255, 0));
    EXPECT_EQ(mirrored.right(), glm::ivec3(255, 0, 0));
  }
}

class MToonTexturesTest : public GpuTest, public ::testing::WithParamInterface<Shading> {
 protected:
  // A white MToon material with a hard step (toony 1), the shade colour white too.
  static Material mtoonMaterial() {
    Material material{.diffuse = glm::vec3(1.0f), .specular = glm::vec3(0.0f)};
    material.shadeColor = glm::vec3(1.0f);
    material.mtoon = MToonMaterial{.shadingToony = 1.0f};
    return material;
  }
  FrameSettings settings() const {
    FrameSettings settings{.shading = GetParam()};
    settings.toon.mtoon = true;
    return settings;
  }
};

// Lit from behind, the quad is all shade: the shade colour times the shade multiply texture.
TEST_P(MToonTexturesTest, TheShadeMultiplyTextureColoursTheShade) {
  Material material = mtoonMaterial();
  material.texture(MaterialTexture::ShadeMultiply).texture = 0;
  Scene scene = quadScene(material, {0.0f, 0.0f, -3.0f});
  scene.textures.push_back(halves(kRed, kGreen));
  const Picture picture = draw(scene, settings());
  EXPECT_GT(picture.left().r, 20);
  EXPECT_EQ(picture.left().g, 0);
  EXPECT_EQ(picture.right().r, 0);
  EXPECT_GT(picture.right().g, 20);
  // Break-check: without the texture both halves are the same shade.
  scene.materials[0].texture(MaterialTexture::ShadeMultiply).texture = -1;
  const Picture plain = draw(scene, settings());
  EXPECT_EQ(plain.left(), plain.right());
  EXPECT_GT(plain.left().g, 20);
}

// The shading shift texture's red times its scale joins the shift: where it is 1 (scale 2.5)
// N.L = -1 + 2.5 is lit, where it is 0 the back-lit quad stays in the shade.
TEST_P(MToonTexturesTest, TheShadingShiftTextureMovesTheStep) {
  Material material = mtoonMaterial();
  material.shadeColor = glm::vec3(0.0f, 0.0f, 0.0f);
  material.mtoon->shadingShiftTextureScale = 2.5f;
  material.texture(MaterialTexture::ShadingShift).texture = 0;
  Scene scene = quadScene(material, {0.0f, 0.0f, -3.0f});
  scene.textures.push_back(halves(kWhite, kBlack, false));
  const Picture picture = draw(scene, settings());
  EXPECT_GT(picture.left().r, 100) << "shifted into the light";
  EXPECT_EQ(picture.right(), glm::ivec3(0, 0, 0)) << "in the (black) shade";
}

// The matcap adds its texel by the normal (face on: the middle of the image) times the matcap
// factor; the rim multiply texture then masks the whole rim, here its right half.
TEST_P(MToonTexturesTest, TheMatcapAddsByTheNormalAndTheRimMultiplyMasksIt) {
  Material material = mtoonMaterial();
  material.diffuse = glm::vec3(1.0f, 0.0f, 0.0f);
  material.mtoon->rimLightingMix = 0.0f;
  material.mtoon->matcapFactor = glm::vec3(0.0f, 0.0f, 1.0f);
  material.texture(MaterialTexture::Matcap).texture = 0;
  Scene scene = quadScene(material);
  // 1x1 white: the matcap is the factor, blue.
  scene.textures.push_back(Texture{.name = "white", .image = {1, 1, {255, 255, 255, 255}}});
  const Picture picture = draw(scene, settings());
  EXPECT_EQ(picture.left().b, 255);
  EXPECT_EQ(picture.right().b, 255);
  scene.materials[0].texture(MaterialTexture::RimMultiply).texture = 1;
  scene.textures.push_back(halves(kWhite, kBlack));
  const Picture masked = draw(scene, settings());
  EXPECT_EQ(masked.left().b, 255);
  EXPECT_EQ(masked.right().b, 0);
  // Break-check: no matcap texture, no matcap (the specification's black).
  scene.materials[0].texture(MaterialTexture::Matcap).texture = -1;
  EXPECT_EQ(draw(scene, settings()).left().b, 0);
}

// UV animation by the scene's clock: a scroll of half the texture per second swaps the halves
// at 1 s, as half a turn per second does (about the middle); where the mask's blue is 0
// nothing moves.
TEST_P(MToonTexturesTest, TheUvAnimationScrollsAndTurnsByTheClockUnderItsMask) {
  Material material = mtoonMaterial();
  material.texture(MaterialTexture::BaseColor).texture = 0;
  Scene scene = quadScene(material);
  Texture colours = halves(kRed, kGreen);
  colours.wrapU = TextureWrap::Repeat;
  scene.textures.push_back(colours);
  const auto swapped = [](const Picture& p) { return p.left().g > 100 && p.right().r > 100; };
  const auto kept = [](const Picture& p) { return p.left().r > 100 && p.right().g > 100; };
  scene.materials[0].mtoon->uvScrollSpeed = {0.5f, 0.0f};
  EXPECT_TRUE(kept(draw(scene, settings()))) << "0 s";
  scene.seconds = 1.0f;
  EXPECT_TRUE(swapped(draw(scene, settings()))) << "1 s of scrolling";
  scene.materials[0].mtoon->uvScrollSpeed = {0.0f, 0.0f};
  scene.materials[0].mtoon->uvRotationSpeed = std::numbers::pi_v<float>;
  EXPECT_TRUE(swapped(draw(scene, settings()))) << "half a turn";
  scene.materials[0].texture(MaterialTexture::UvAnimationMask).texture = 1;
  scene.textures.push_back(
      Texture{.name = "still", .image = {1, 1, {255, 255, 0, 255}}, .srgb = false});
  EXPECT_TRUE(kept(draw(scene, settings()))) << "masked";
  // Without the MToon option the material is drawn still, as its other MToon parts are not.
  scene.materials[0].texture(MaterialTexture::UvAnimationMask).texture = -1;
  EXPECT_TRUE(kept(draw(scene, {.shading = GetParam()})));
}

INSTANTIATE_TEST_SUITE_P(CelPipelines, MToonTexturesTest,
                         ::testing::Values(Shading::Cel, Shading::CelPixel),
                         [](const ::testing::TestParamInfo<Shading>& param) {
                           return param.param == Shading::Cel ? "cel" : "cel_pixel";
                         });

// The outline width multiply texture's green scales an MToon outline: 0 draws none.
TEST_F(GpuTest, TheOutlineWidthTextureScalesTheMToonOutline) {
  std::size_t ringPixels[2] = {};
  for (const std::uint8_t green : {std::uint8_t(0), std::uint8_t(255)}) {
    Material material;
    material.mtoon = MToonMaterial{.outlineWidthMode = MToonOutlineWidth::Screen,
                                   .outlineWidth = 6.0f / 128.0f,
                                   .outlineColor = {1.0f, 0.0f, 1.0f}};
    material.texture(MaterialTexture::OutlineWidthMultiply).texture = 0;
    Scene scene = makeSingleModelScene(*makeBuiltinMesh("sphere"), material, Light{});
    scene.background = {0.0f, 0.0f, 1.0f};
    scene.textures.push_back(
        Texture{.name = "width", .image = {1, 1, {0, green, 0, 255}}, .srgb = false});
    FrameSettings settings{.shading = Shading::Flat};
    settings.outline = {.enabled = true, .mode = OutlineMode::Hull};
    const Picture picture = draw(scene, settings);
    for (std::size_t i = 0; i < picture.image.pixels.size(); i += 4)
      ringPixels[green ? 1 : 0] += picture.image.pixels[i] == 255 &&
                                   picture.image.pixels[i + 1] == 0 &&
                                   picture.image.pixels[i + 2] == 255;
  }
  EXPECT_EQ(ringPixels[0], 0u);
  EXPECT_GT(ringPixels[1], 500u);
}

}  // namespace
}  // namespace celvk::test
