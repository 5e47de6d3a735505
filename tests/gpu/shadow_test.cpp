// Cast shadows against geometry: a sphere floating above a floor (a flat box), a fixed
// camera, one light. Each floor pixel's expected state comes from casting a ray from the
// camera through the pixel centre onto the true floor plane and from there towards the
// light past the true sphere. Shadowed floor must be band 0 (black: the paper's cel), lit
// floor a lit band; pixels within a few percent of the sphere's radius from the shadow's
// edge (the tessellated sphere is not the true one) and near silhouettes are not judged.
#include <cmath>
#include <iostream>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/core/check.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/render/shadow_pass.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/toon.h"
#include "tests/support/gpu_environment.h"
#include "tests/support/image_compare.h"

namespace celvk::test {
namespace {

constexpr glm::vec3 kSphereCenter{0.0f, 1.5f, 0.0f};
constexpr float kSphereRadius = 1.0f;
constexpr float kFloorHalf = 4.0f;  // the floor's top is y = 0, |x|, |z| <= 4
constexpr VkExtent2D kShadowSize{256, 256};

// A square of 2 x 2 in the y = 0 plane facing +y, in n x n quads: lit per vertex (cel,
// gouraud), a floor of two triangles would take a spot light's falloff from its corners.
Mesh floorGrid(uint32_t n) {
  Mesh mesh;
  mesh.name = "floor";
  for (uint32_t j = 0; j <= n; ++j)
    for (uint32_t i = 0; i <= n; ++i)
      mesh.vertices.push_back(makeVertex(
          {2.0f * float(i) / float(n) - 1.0f, 0.0f, 2.0f * float(j) / float(n) - 1.0f}, {0, 1, 0}));
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + n + 1;  // b: the next row (+z)
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return mesh;
}

// The sphere above the floor; `floorTiltDegrees` turns the floor about the z axis and
// `withSphere` false leaves the floor alone (the acne test).
Scene sphereAboveFloor(const Light& light, bool withSphere = true, float floorTiltDegrees = 0.0f) {
  Scene scene;
  scene.meshes.push_back(*makeBuiltinMesh("sphere", 96));
  scene.meshes.push_back(floorGrid(48));
  Material material;
  material.diffuse = {0.8f, 0.8f, 0.8f};
  scene.materials.push_back(material);
  const glm::mat4 floor =
      glm::rotate(glm::mat4(1.0f), glm::radians(floorTiltDegrees), glm::vec3(0, 0, 1)) *
      glm::scale(glm::mat4(1.0f), {kFloorHalf, 1.0f, kFloorHalf});
  scene.objects.push_back({.mesh = 1, .transform = floor});
  if (withSphere)
    scene.objects.push_back(
        {.mesh = 0, .transform = glm::translate(glm::mat4(1.0f), kSphereCenter)});
  scene.models.push_back(
      {.name = "floor", .firstObject = 0, .objectCount = uint32_t(scene.objects.size())});
  scene.lights.push_back(light);
  scene.camera.eye = {0.0f, 7.0f, 7.0f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.nearPlane = 1.0f;
  scene.camera.farPlane = 30.0f;
  return scene;
}

FrameSettings shadowSettings(bool on, Shading shading = Shading::Cel) {
  FrameSettings settings{.shading = shading, .levels = 4};
  settings.shadows.enabled = on;
  return settings;
}

RgbaImage renderScene(const Scene& scene, const FrameSettings& settings) {
  GpuEnvironment& environment = gpu();
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, kShadowSize);
  return renderer.renderToImage(gpuScene, scene, settings);
}

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit
};

// The camera ray through the centre of pixel (x, y): Vulkan's y runs down, as does NDC y.
Ray pixelRay(const Camera& camera, uint32_t x, uint32_t y) {
  const glm::mat4 inverse = glm::inverse(
      camera.projection(float(kShadowSize.width) / float(kShadowSize.height)) * camera.view());
  const glm::vec2 ndc((float(x) + 0.5f) / float(kShadowSize.width) * 2.0f - 1.0f,
                      (float(y) + 0.5f) / float(kShadowSize.height) * 2.0f - 1.0f);
  const glm::vec4 near = inverse * glm::vec4(ndc, 0.0f, 1.0f);
  const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(near) / near.w, b = glm::vec3(far) / far.w;
  return {a, glm::normalize(b - a)};
}

// The distance from the sphere's centre to the nearest point of the ray, over t in
// [0, maxT]; compared with the radius it says whether the ray hits the sphere.
float passDistance(const Ray& ray, float maxT) {
  const float t = std::clamp(glm::dot(kSphereCenter - ray.origin, ray.direction), 0.0f, maxT);
  return glm::length(ray.origin + ray.direction * t - kSphereCenter);
}

enum class Expect { Unjudged, Lit, Shadowed };

// What the true geometry says of pixel (x, y) of the untilted floor scene under `light`.
Expect expectedFloorPixel(const Camera& camera, const Light& light, uint32_t x, uint32_t y) {
  const Ray view = pixelRay(camera, x, y);
  if (view.direction.y >= 0.0f) return Expect::Unjudged;
  const float t = -view.origin.y / view.direction.y;
  const glm::vec3 floor = view.origin + view.direction * t;
  if (std::abs(floor.x) > kFloorHalf * 0.97f || std::abs(floor.z) > kFloorHalf * 0.97f)
    return Expect::Unjudged;
  const float viewPass = passDistance(view, t);
  if (viewPass < kSphereRadius * 1.03f) return Expect::Unjudged;  // the sphere, or its edge
  glm::vec3 toLight = -glm::normalize(light.direction);
  float reach = INFINITY;
  if (light.type != LightType::Directional) {
    toLight = glm::normalize(light.position - floor);
    reach = glm::length(light.position - floor);
    if (light.type == LightType::Spot) {
      const float angle =
          glm::degrees(std::acos(glm::dot(-toLight, glm::normalize(light.direction))));
      if (angle > light.cutoffDegrees * 0.95f) return Expect::Unjudged;  // outside: black anyway
    }
  }
  const float shadowPass = passDistance({floor, toLight}, reach);
  if (shadowPass < kSphereRadius * 0.96f) return Expect::Shadowed;
  if (shadowPass > kSphereRadius * 1.04f) return Expect::Lit;
  return Expect::Unjudged;
}

// Band 0 of the cel pipelines is black; phong and gouraud keep the light's ambient
// (0.2 x the material's 0.1: 5 of 255) in a shadow, and light the floor above 100.
bool isShadowColor(const RgbaImage& image, std::size_t i, Shading shading) {
  const int limit = takesToonOptions(shading) || shading == Shading::CelVertex ? 0 : 8;
  return image.pixels[i * 4] <= limit && image.pixels[i * 4 + 1] <= limit &&
         image.pixels[i * 4 + 2] <= limit;
}

struct FloorCount {
  std::size_t shadowed = 0, lit = 0;            // judged pixels of each kind
  std::size_t wrongShadowed = 0, wrongLit = 0;  // shadowed not black, lit black
};

FloorCount judgeFloor(const Scene& scene, const RgbaImage& image, Shading shading) {
  FloorCount count;
  for (uint32_t y = 0; y < kShadowSize.height; ++y)
    for (uint32_t x = 0; x < kShadowSize.width; ++x) {
      const std::size_t i = std::size_t(y) * kShadowSize.width + x;
      switch (expectedFloorPixel(scene.camera, scene.lights[0], x, y)) {
        case Expect::Shadowed:
          ++count.shadowed;
          if (!isShadowColor(image, i, shading)) ++count.wrongShadowed;
          break;
        case Expect::Lit:
          ++count.lit;
          if (isShadowColor(image, i, shading)) ++count.wrongLit;
          break;
        case Expect::Unjudged:
          break;
      }
    }
  return count;
}

void expectShadowWhereGeometrySaysIt(const Light& light, Shading shading, const char* what) {
  const Scene scene = sphereAboveFloor(light);
  const FloorCount shadowed =
      judgeFloor(scene, renderScene(scene, shadowSettings(true, shading)), shading);
  std::cout << what << ": " << shadowed.shadowed << " shadowed floor pixels ("
            << shadowed.wrongShadowed << " not band 0), " << shadowed.lit << " lit ("
            << shadowed.wrongLit << " band 0)\n";
  ASSERT_GT(shadowed.shadowed, 300u) << "the test scene has too small a shadow to judge";
  ASSERT_GT(shadowed.lit, 3000u);
  EXPECT_LE(double(shadowed.wrongShadowed), 0.01 * double(shadowed.shadowed));
  EXPECT_LE(double(shadowed.wrongLit), 0.01 * double(shadowed.lit));
  // Shadows off: the same floor has no band-0 pixel where the sphere's shadow would be.
  const FloorCount off =
      judgeFloor(scene, renderScene(scene, shadowSettings(false, shading)), shading);
  EXPECT_EQ(off.shadowed - off.wrongShadowed, 0u) << "black floor with shadows off";
}

Light directionalLight() {
  Light light;
  light.type = LightType::Directional;
  light.direction = {0.35f, -1.0f, 0.25f};
  return light;
}

TEST_F(GpuTest, DirectionalShadowFallsWhereRaysSayAndIsBandZero) {
  expectShadowWhereGeometrySaysIt(directionalLight(), Shading::Cel, "cel, directional");
}

// A MASK material cuts its shadow as it cuts itself: the sphere made of a texel below its
// cutoff draws nothing and casts nothing; with the same alpha and no cutoff it shadows.
// A sphere whose texture is faint (alpha 0.2): MASK at 0.5 cuts it out of its shadow, BLEND
// casts where it is at least half opaque (here nowhere; at alpha 0.8 everywhere), and the
// same alpha without either (OPAQUE's ignored alpha) casts.
TEST_F(GpuTest, ACutOutSurfaceCastsNoShadowWhereItIsCutOut) {
  enum class Mode { Mask, FaintBlend, DenseBlend, Opaque };
  for (const Mode mode : {Mode::Mask, Mode::FaintBlend, Mode::DenseBlend, Mode::Opaque}) {
    SCOPED_TRACE(int(mode));
    Scene scene = sphereAboveFloor(directionalLight());
    Material sphere = scene.materials[0];
    sphere.texture(MaterialTexture::BaseColor).texture = 0;
    if (mode == Mode::Mask) sphere.alphaCutoff = 0.5f;
    sphere.blend = mode == Mode::FaintBlend || mode == Mode::DenseBlend;
    scene.materials.push_back(sphere);
    for (Vertex& vertex : scene.meshes[0].vertices) vertex.material = 1;
    const std::uint8_t alpha = mode == Mode::DenseBlend ? 204 : 51;
    scene.textures.push_back(Texture{.name = "faint", .image = {1, 1, {255, 255, 255, alpha}}});
    const FloorCount floor =
        judgeFloor(scene, renderScene(scene, shadowSettings(true)), Shading::Cel);
    ASSERT_GT(floor.shadowed, 300u);
    if (mode == Mode::Mask || mode == Mode::FaintBlend)
      EXPECT_EQ(floor.shadowed - floor.wrongShadowed, 0u) << "no band-0 floor: nothing casts";
    else
      EXPECT_LE(double(floor.wrongShadowed), 0.01 * double(floor.shadowed)) << "it casts";
  }
}

TEST_F(GpuTest, CelPixelShadowFallsWhereRaysSay) {
  expectShadowWhereGeometrySaysIt(directionalLight(), Shading::CelPixel, "cel-pixel, directional");
}

TEST_F(GpuTest, SpotShadowFallsWhereTheProjectionFromTheLightSays) {
  Light light;
  light.type = LightType::Spot;
  light.position = {0.6f, 5.0f, 0.4f};
  light.direction = glm::vec3(0.0f) - light.position;
  light.cutoffDegrees = 40.0f;  // one perspective map
  light.exponent = 1.0f;
  expectShadowWhereGeometrySaysIt(light, Shading::Cel, "cel, spot 40 degrees");
  light.cutoffDegrees = 75.0f;  // wider than one map: a cube
  expectShadowWhereGeometrySaysIt(light, Shading::Cel, "cel, spot 75 degrees");
}

TEST_F(GpuTest, PointShadowFallsWhereTheProjectionFromTheLightSays) {
  Light light;
  light.type = LightType::Point;
  light.position = {0.8f, 4.5f, 0.5f};
  expectShadowWhereGeometrySaysIt(light, Shading::Cel, "cel, point");
  expectShadowWhereGeometrySaysIt(light, Shading::Phong, "phong, point");
}

// gouraud and cel-vertex light their vertices, so they look the shadow up there too: the
// shadow is the floor grid's triangles that have shadowed vertices, blurred over one cell.
TEST_F(GpuTest, PerVertexPipelinesShadowTheirVertices) {
  for (const Shading shading : {Shading::Gouraud, Shading::CelVertex}) {
    const Scene scene = sphereAboveFloor(directionalLight());
    const FloorCount count =
        judgeFloor(scene, renderScene(scene, shadowSettings(true, shading)), shading);
    const FloorCount off =
        judgeFloor(scene, renderScene(scene, shadowSettings(false, shading)), shading);
    std::cout << shadingName(shading) << ": " << count.shadowed - count.wrongShadowed << " of "
              << count.shadowed << " shadowed pixels dark, " << count.wrongLit << " of "
              << count.lit << " lit pixels dark\n";
    EXPECT_GT(count.shadowed - count.wrongShadowed, count.shadowed * 4 / 5) << shadingName(shading);
    EXPECT_LT(count.wrongLit, count.lit / 50) << shadingName(shading);
    EXPECT_EQ(off.shadowed - off.wrongShadowed, 0u) << shadingName(shading);
  }
}

// The shadowed scene's pictures: the paper's cel, cel-pixel, the shade colour (a shadow in
// the shade colour, not black) and PCF 5 (soft edges: the bands in between).
TEST_F(GpuTest, ShadowedSceneMatchesGoldens) {
  const Scene scene = sphereAboveFloor(directionalLight());
  struct Case {
    const char* name;
    FrameSettings settings;
  };
  FrameSettings shade = shadowSettings(true);
  shade.toon.shade = {.enabled = true, .color = {0.25f, 0.2f, 0.45f}};
  FrameSettings pcf = shadowSettings(true);
  pcf.shadows.pcf = 5;
  pcf.shadows.resolution = 512;
  for (const Case& golden : {Case{"shadow-cel", shadowSettings(true)},
                             Case{"shadow-cel-pixel", shadowSettings(true, Shading::CelPixel)},
                             Case{"shadow-cel-shade", shade}, Case{"shadow-cel-pcf5", pcf}}) {
    const ::testing::AssertionResult result =
        matchesGolden(golden.name, renderScene(scene, golden.settings));
    std::cout << result.message() << "\n";
    EXPECT_TRUE(result) << golden.name;
  }
}

// Several lights: the intensity is their brightness-weighted mean, each light's term 0
// where it is shadowed. Two equal lights from the same direction: where both cast, the
// shadow is band 0; where only one does, the other still lights it, half as bright.
TEST_F(GpuTest, SeveralLightsShadowEachByItsOwnMap) {
  Scene scene = sphereAboveFloor(directionalLight());
  scene.lights.push_back(scene.lights[0]);
  const RgbaImage both = renderScene(scene, shadowSettings(true));
  const FloorCount bothCount = judgeFloor(scene, both, Shading::Cel);
  EXPECT_LE(double(bothCount.wrongShadowed), 0.01 * double(bothCount.shadowed));
  EXPECT_LE(double(bothCount.wrongLit), 0.01 * double(bothCount.lit));
  scene.lights[1].castShadows = false;
  const RgbaImage one = renderScene(scene, shadowSettings(true));
  std::size_t darker = 0, judged = 0;
  for (uint32_t y = 0; y < kShadowSize.height; ++y)
    for (uint32_t x = 0; x < kShadowSize.width; ++x) {
      if (expectedFloorPixel(scene.camera, scene.lights[0], x, y) != Expect::Shadowed) continue;
      const std::size_t i = (std::size_t(y) * kShadowSize.width + x) * 4;
      ++judged;
      // c is the sum of the lights' colours, 1.6 x 0.8: lit by both, the intensity 0.91 is
      // band 4 of 4 (255, clamped); by one of them half of it, band 2 (0.8: 204).
      if (one.pixels[i] > 0 && one.pixels[i] < 250) ++darker;
    }
  EXPECT_GT(judged, 300u);
  ASSERT_GT(bothCount.lit, 3000u);
  EXPECT_GE(double(darker), 0.99 * double(judged))
      << "where one of two lights is blocked, the floor is lit by the other, half as bright";
}

// What cannot be drawn is refused with one line before anything is: a resolution out of
// range, and a depth format the device cannot both draw into and sample.
TEST_F(GpuTest, ImpossibleShadowSettingsAreOneLineErrors) {
  GpuEnvironment& environment = gpu();
  ShadowSettings settings;
  settings.enabled = true;
  const auto messageOf = [&](VkFormat format, const ShadowSettings& shadows) {
    try {
      validateShadowSettings(environment.context, format, shadows);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(messageOf(VK_FORMAT_D32_SFLOAT, settings), "");
  const std::string format = messageOf(VK_FORMAT_R8G8B8A8_UNORM, settings);
  EXPECT_NE(format.find("depth format"), std::string::npos) << format;
  settings.resolution = kMaxShadowResolution + 1;
  const std::string size = messageOf(VK_FORMAT_D32_SFLOAT, settings);
  EXPECT_NE(size.find("8193"), std::string::npos) << size;
  for (const std::string& message : {format, size})
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // Through the renderer: the frame is refused, nothing is drawn.
  const Scene scene = sphereAboveFloor(directionalLight());
  FrameSettings frame = shadowSettings(true);
  frame.shadows.resolution = 9000;
  EXPECT_THROW(renderScene(scene, frame), Error);
}

// A lit plane never shadows itself (acne): the shadow debug view is white on every pixel
// of the plane's top, at several angles between the plane and the light.
TEST_F(GpuTest, LitPlaneHasNoShadowAcneAtAnyAngle) {
  Light light;
  light.type = LightType::Directional;
  for (const float tilt : {0.0f, 20.0f, 40.0f, 60.0f}) {
    for (const float lightAngle : {0.0f, 35.0f, 70.0f}) {
      // The light leans from the vertical by lightAngle, towards +x.
      const float a = glm::radians(lightAngle);
      light.direction = {std::sin(a), -std::cos(a), 0.0f};
      const Scene scene = sphereAboveFloor(light, false, tilt);
      FrameSettings settings = shadowSettings(true);
      settings.toon.debugView = DebugView::Shadow;
      const RgbaImage image = renderScene(scene, settings);
      // The plane's top: rays that hit the tilted plane inside its extent.
      const glm::mat3 rotation =
          glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(tilt), glm::vec3(0, 0, 1)));
      const glm::vec3 normal = rotation * glm::vec3(0, 1, 0);
      if (glm::dot(normal, -light.direction) <= 0.05f) continue;  // not facing the light
      std::size_t plane = 0, shadowed = 0;
      for (uint32_t y = 0; y < kShadowSize.height; ++y)
        for (uint32_t x = 0; x < kShadowSize.width; ++x) {
          const Ray ray = pixelRay(scene.camera, x, y);
          const float denominator = glm::dot(ray.direction, normal);
          if (denominator >= -1e-3f) continue;
          const glm::vec3 hit =
              ray.origin + ray.direction * (-glm::dot(ray.origin, normal) / denominator);
          const glm::vec3 local = glm::transpose(rotation) * hit;
          if (std::abs(local.x) > kFloorHalf * 0.97f || std::abs(local.z) > kFloorHalf * 0.97f)
            continue;
          ++plane;
          if (image.pixels[(std::size_t(y) * kShadowSize.width + x) * 4] != 255) ++shadowed;
        }
      EXPECT_GT(plane, 1000u);
      EXPECT_EQ(shadowed, 0u) << "acne: plane tilted " << tilt << " degrees, light " << lightAngle
                              << " degrees from the vertical";
    }
  }
}

}  // namespace
}  // namespace celvk::test
