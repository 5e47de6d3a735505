// The shadow maps' projections on the CPU: which lights get which maps, that every caster
// lands inside its map, that the directional fit does not move as the camera orbits (no
// shimmering) and moves by whole texels when it pans, and that the cube faces' matrices are
// the mapping shaders/shadows.glsl computes from the direction.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/shadow_projection.h"

namespace celvk {
namespace {

const Bounds kCasters{{-4.0f, -0.5f, -4.0f}, {4.0f, 2.5f, 4.0f}};

Camera cameraAt(const glm::vec3& eye, const glm::vec3& target = glm::vec3(0.0f)) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.nearPlane = 0.5f;
  camera.farPlane = 50.0f;
  return camera;
}

Light light(LightType type, float cutoff = 30.0f) {
  Light result;
  result.type = type;
  result.position = {1.0f, 6.0f, 0.5f};
  result.direction = {0.3f, -1.0f, 0.2f};
  result.cutoffDegrees = cutoff;
  return result;
}

ShadowSettings on() {
  ShadowSettings settings;
  settings.enabled = true;
  return settings;
}

glm::vec3 ndc(const glm::mat4& clipFromWorld, const glm::vec3& world) {
  const glm::vec4 clip = clipFromWorld * glm::vec4(world, 1.0f);
  return glm::vec3(clip) / clip.w;
}

// The lighting and the maps share one direction: huge but finite vectors normalize, zero and
// infinite ones fall back to (0, 0, -1).
TEST(ShadowProjection, LightDirectionsNormalizeWhateverTheirSize) {
  Light sun = light(LightType::Directional);
  sun.direction = {3e30f, -4e30f, 0.0f};
  const glm::vec3 huge = lightDirection(sun);
  EXPECT_NEAR(huge.x, 0.6f, 1e-6f);
  EXPECT_NEAR(huge.y, -0.8f, 1e-6f);
  for (const glm::vec3 bad : {glm::vec3(0.0f), glm::vec3(INFINITY, 0.0f, 0.0f)}) {
    sun.direction = bad;
    EXPECT_EQ(lightDirection(sun), glm::vec3(0.0f, 0.0f, -1.0f));
  }
}

TEST(ShadowProjection, EachLightTypeGetsItsMaps) {
  const Camera camera = cameraAt({0, 6, 9});
  const ShadowPlan plan = planShadowMaps(
      std::vector<Light>{light(LightType::Directional), light(LightType::Spot, 40.0f),
                         light(LightType::Spot, 75.0f), light(LightType::Point)},
      on(), kCasters, camera, 1.0f);
  ASSERT_EQ(plan.lights.size(), 4u);
  const uint32_t expectedLayers[] = {1, 1, kCubeFaces, kCubeFaces};
  uint32_t next = 0;
  for (uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(plan.lights[i].light, i);
    EXPECT_EQ(plan.lights[i].firstLayer, next) << "layers are handed out in light order";
    EXPECT_EQ(plan.lights[i].layerCount, expectedLayers[i]);
    EXPECT_EQ(plan.lights[i].perspective, i > 0);
    EXPECT_GT(plan.lights[i].bias, 0.0f);
    next += expectedLayers[i];
  }
  EXPECT_EQ(plan.layers.size(), next);
}

TEST(ShadowProjection, NothingWhenOffOrNotCasting) {
  const Camera camera = cameraAt({0, 6, 9});
  EXPECT_TRUE(
      planShadowMaps(std::vector<Light>{light(LightType::Point)}, {}, kCasters, camera, 1.0f)
          .layers.empty());
  Light quiet = light(LightType::Directional);
  quiet.castShadows = false;
  const ShadowPlan plan = planShadowMaps(std::vector<Light>{quiet, light(LightType::Point)}, on(),
                                         kCasters, camera, 1.0f);
  ASSERT_EQ(plan.lights.size(), 1u);
  EXPECT_EQ(plan.lights[0].light, 1u);
  EXPECT_EQ(plan.layers.size(), kCubeFaces);
}

// With the whole box in view every caster lies inside the map, depth in 0..1.
TEST(ShadowProjection, DirectionalMapHoldsEveryCaster) {
  const ShadowPlan plan = planShadowMaps(std::vector<Light>{light(LightType::Directional)}, on(),
                                         kCasters, cameraAt({0, 8, 14}), 16.0f / 9.0f);
  ASSERT_EQ(plan.layers.size(), 1u);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = ndc(plan.layers[0], kCasters.corner(corner));
    EXPECT_LE(std::abs(p.x), 1.0f) << corner;
    EXPECT_LE(std::abs(p.y), 1.0f) << corner;
    EXPECT_GE(p.z, 0.0f) << corner;
    EXPECT_LE(p.z, 1.0f) << corner;
  }
}

// Orbiting around a scene it keeps in view, the camera sees the same part of the box: the
// map does not change at all, so its texels cannot shimmer.
TEST(ShadowProjection, DirectionalMapStaysPutAsTheCameraOrbits) {
  const glm::mat4 first = planShadowMaps(std::vector<Light>{light(LightType::Directional)}, on(),
                                         kCasters, cameraAt({0, 8, 14}), 1.0f)
                              .layers[0];
  for (const float degrees : {10.0f, 45.0f, 90.0f, 200.0f}) {
    const float a = glm::radians(degrees);
    const Camera orbit = cameraAt({14.0f * std::sin(a), 8.0f, 14.0f * std::cos(a)});
    const glm::mat4 moved = planShadowMaps(std::vector<Light>{light(LightType::Directional)}, on(),
                                           kCasters, orbit, 1.0f)
                                .layers[0];
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 4; ++row)
        EXPECT_FLOAT_EQ(moved[column][row], first[column][row]) << degrees << " degrees";
  }
}

// 1 / the map's half-size: the length of its x row.
float rowScale(const glm::mat4& map) {
  return glm::length(glm::vec3(map[0][0], map[1][0], map[2][0]));
}

// Close up the map covers only what the camera sees; panning moves it by whole texels, so
// a world point keeps its place within its texel (no crawling edges).
TEST(ShadowProjection, DirectionalMapMovesByWholeTexelsWhenPanning) {
  ShadowSettings settings = on();
  settings.resolution = 1024;
  const glm::vec3 probe{0.7f, 0.2f, -0.3f};
  std::optional<glm::vec2> firstFraction;
  float firstScale = 0.0f;
  for (const float pan : {0.0f, 0.013f, 0.05f, 0.11f}) {
    // Looking down at the floor from close by: a small part of the box in view.
    const Camera camera = cameraAt({pan, 1.0f, 0.0f}, {pan, -0.5f, -0.4f});
    const glm::mat4 map = planShadowMaps(std::vector<Light>{light(LightType::Directional)},
                                         settings, kCasters, camera, 1.0f)
                              .layers[0];
    const glm::vec2 texel = (glm::vec2(ndc(map, probe)) * 0.5f + 0.5f) * 1024.0f;
    const glm::vec2 fraction = texel - glm::floor(texel);
    if (!firstFraction) {
      firstFraction = fraction;
      firstScale = rowScale(map);
      // A smaller map than the box's bounding sphere: more texels on what is seen.
      EXPECT_GT(firstScale, 2.0f / kCasters.radius());
      continue;
    }
    ASSERT_FLOAT_EQ(rowScale(map), firstScale) << "the size changed within one step";
    EXPECT_NEAR(fraction.x, firstFraction->x, 2e-3f) << pan;
    EXPECT_NEAR(fraction.y, firstFraction->y, 2e-3f) << pan;
  }
}

// shaders/shadows.glsl's shadowCubeCoordinates, line for line: the face of the major axis
// and its coordinates from written-out right and up axes.
glm::vec3 shaderCubeCoordinates(const glm::vec3& d, float near, float far, uint32_t& face) {
  const glm::vec3 a = glm::abs(d);
  const bool xMajor = a.x >= a.y && a.x >= a.z;
  const bool yMajor = !xMajor && a.y >= a.z;
  const float m = std::max(xMajor ? a.x : (yMajor ? a.y : a.z), 1e-20f);
  const glm::vec2 xy = xMajor ? glm::vec2(glm::sign(d.x) * d.z, d.y)
                              : (yMajor ? glm::vec2(glm::sign(d.y) * d.x, d.z)
                                        : glm::vec2(-glm::sign(d.z) * d.x, d.y));
  face = xMajor ? (d.x > 0 ? 0 : 1) : (yMajor ? (d.y > 0 ? 2 : 3) : (d.z > 0 ? 4 : 5));
  return {xy / m, far * (m - near) / ((far - near) * m)};
}

// The cube faces' matrices, which the shadow pass draws with, give what the shaders compute
// from the direction, and the face the shaders pick holds the point.
TEST(ShadowProjection, CubeFacesMatchTheShadersMapping) {
  const Light point = light(LightType::Point);
  const ShadowPlan plan =
      planShadowMaps(std::vector<Light>{point}, on(), kCasters, cameraAt({0, 6, 9}), 1.0f);
  ASSERT_EQ(plan.layers.size(), kCubeFaces);
  const LightShadowMaps& maps = plan.lights[0];
  const glm::vec3 directions[] = {{1, 0.2f, -0.3f},  {-1, 0.5f, 0.1f}, {0.2f, 1, 0.4f},
                                  {0.3f, -1, -0.6f}, {-0.1f, 0.4f, 1}, {0.7f, -0.2f, -1}};
  for (uint32_t expectedFace = 0; expectedFace < kCubeFaces; ++expectedFace) {
    const glm::vec3 d = directions[expectedFace] * 2.0f;
    uint32_t face = 99;
    const glm::vec3 shader = shaderCubeCoordinates(d, maps.nearPlane, maps.farPlane, face);
    ASSERT_EQ(face, expectedFace);
    EXPECT_GT(glm::dot(d, cubeFaceAxes(face).forward), 0.0f);
    const glm::vec3 matrix = ndc(plan.layers[face], point.position + d);
    EXPECT_NEAR(matrix.x, shader.x, 1e-5f) << face;
    EXPECT_NEAR(matrix.y, shader.y, 1e-5f) << face;
    EXPECT_NEAR(matrix.z, shader.z, 1e-5f) << face;
    EXPECT_LE(std::abs(matrix.x), 1.0f);
    EXPECT_LE(std::abs(matrix.y), 1.0f);
  }
}

TEST(ShadowProjection, SpotMapCoversTheCone) {
  Light spot = light(LightType::Spot, 40.0f);
  spot.direction = {0.0f, -1.0f, 0.0f};
  const ShadowPlan plan =
      planShadowMaps(std::vector<Light>{spot}, on(), kCasters, cameraAt({0, 6, 9}), 1.0f);
  ASSERT_EQ(plan.layers.size(), 1u);
  // A point on the cone's edge, 4 units below the light, is inside the map.
  const float r = 4.0f * std::tan(glm::radians(40.0f));
  for (const glm::vec3 offset : {glm::vec3(r, -4, 0), glm::vec3(0, -4, -r), glm::vec3(-r, -4, 0)}) {
    const glm::vec3 p = ndc(plan.layers[0], spot.position + offset);
    EXPECT_LT(std::abs(p.x), 1.0f);
    EXPECT_LT(std::abs(p.y), 1.0f);
    EXPECT_GT(p.z, 0.0f);
    EXPECT_LT(p.z, 1.0f);
  }
}

}  // namespace
}  // namespace celvk
