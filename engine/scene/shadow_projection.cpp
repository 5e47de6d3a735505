// The shadow maps' projections. Every matrix takes world space to Vulkan clip space with
// depth 0..1; rows are written out where glm has no ready-made form, so the orthographic
// fit's snapping is explicit.
#include "engine/scene/shadow_projection.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace celvk {
namespace {

glm::vec3 normalizedOr(const glm::vec3& v, const glm::vec3& fallback) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

// An up vector that is not parallel to `forward`.
glm::vec3 upFor(const glm::vec3& forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

// The part of the casters' box inside the camera's view: the box of the frustum's corners
// (its far end pulled in to the box's farthest point) clipped to the casters' box. Empty
// intersections (nothing in view) give the whole box.
Bounds visibleBounds(const Bounds& casters, const Camera& camera, float aspect) {
  const glm::vec3 forward = normalizedOr(camera.target - camera.eye, {0.0f, 0.0f, -1.0f});
  const glm::vec3 right = normalizedOr(glm::cross(forward, camera.up), glm::vec3(1, 0, 0));
  const glm::vec3 up = glm::cross(right, forward);
  float reach = camera.nearPlane;
  for (int i = 0; i < 8; ++i)
    reach = std::max(reach, glm::dot(casters.corner(i) - camera.eye, forward));
  reach = std::min(reach, camera.farPlane);
  const float tanHalf = std::tan(glm::radians(camera.verticalFovDegrees) * 0.5f);
  Bounds frustum{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const float distance : {camera.nearPlane, reach})
    for (const float x : {-1.0f, 1.0f})
      for (const float y : {-1.0f, 1.0f}) {
        const glm::vec3 corner = camera.eye + forward * distance +
                                 right * (x * distance * tanHalf * aspect) +
                                 up * (y * distance * tanHalf);
        frustum.min = glm::min(frustum.min, corner);
        frustum.max = glm::max(frustum.max, corner);
      }
  const Bounds visible{glm::max(frustum.min, casters.min), glm::min(frustum.max, casters.max)};
  if (glm::any(glm::greaterThan(visible.min, visible.max))) return casters;
  return visible;
}

LightShadowMaps directionalMap(const Light& light, const ShadowSettings& settings,
                               const Bounds& casters, const Bounds& visible, ShadowPlan& plan) {
  const glm::vec3 w = lightDirection(light);
  const glm::vec3 u = glm::normalize(glm::cross(upFor(w), w));
  const glm::vec3 v = glm::cross(w, u);
  // The half-size: the visible part's bounding radius, rounded up to a quarter octave of the
  // whole box's, so it changes in steps, not with every camera move.
  const float whole = std::max(casters.radius(), 1e-4f);
  const float needed = std::max(visible.radius(), whole * 1e-3f);
  const float steps = std::ceil(std::log2(needed / whole) * 4.0f - 1e-4f);
  const float stepped = std::min(whole * std::exp2(steps / 4.0f), whole) * 1.01f;
  // Snapping moves the centre by up to a texel: one more on each side keeps what is seen in.
  const float resolution = float(settings.resolution);
  const float half = stepped * resolution / (resolution - 2.0f);
  const float texel = 2.0f * half / resolution;
  const glm::vec3 center = visible.center();
  const float cu = std::floor(glm::dot(center, u) / texel) * texel;
  const float cv = std::floor(glm::dot(center, v) / texel) * texel;
  float low = INFINITY, high = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    low = std::min(low, glm::dot(casters.corner(i), w));
    high = std::max(high, glm::dot(casters.corner(i), w));
  }
  const float pad = 0.01f * (high - low) + 1e-4f;
  low -= pad;
  high += pad;
  glm::mat4 m(0.0f);  // m[column][row]
  for (int axis = 0; axis < 3; ++axis) {
    m[axis][0] = u[axis] / half;
    m[axis][1] = v[axis] / half;
    m[axis][2] = w[axis] / (high - low);
  }
  m[3] = glm::vec4(-cu / half, -cv / half, -low / (high - low), 1.0f);
  LightShadowMaps maps{.firstLayer = std::uint32_t(plan.layers.size()),
                       .layerCount = 1,
                       .perspective = false,
                       .bias = settings.bias * texel};
  plan.layers.push_back(m);
  return maps;
}

// Near and far planes of perspective maps at `position` that hold every caster.
void perspectiveRange(const glm::vec3& position, const Bounds& casters, float& nearPlane,
                      float& farPlane) {
  float farthest = 0.0f;
  for (int i = 0; i < 8; ++i)
    farthest = std::max(farthest, glm::length(casters.corner(i) - position));
  farPlane = farthest * 1.01f + 1e-3f;
  const glm::vec3 closest = glm::clamp(position, casters.min, casters.max);
  nearPlane = std::max(glm::length(closest - position) * 0.95f, farPlane * 1e-3f);
}

}  // namespace

CubeFaceAxes cubeFaceAxes(std::uint32_t face) {
  const std::uint32_t axis = face / 2;
  glm::vec3 forward(0.0f);
  forward[int(axis)] = face % 2 == 0 ? 1.0f : -1.0f;
  const glm::vec3 up = axis == 1 ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  return {forward, up};
}

ShadowPlan planShadowMaps(std::span<const Light> lights, const ShadowSettings& settings,
                          const Bounds& casters, const Camera& camera, float aspect) {
  ShadowPlan plan;
  if (!settings.enabled) return plan;
  const Bounds visible = visibleBounds(casters, camera, aspect);
  for (std::uint32_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    if (!light.castShadows) continue;
    LightShadowMaps maps;
    if (light.type == LightType::Directional) {
      maps = directionalMap(light, settings, casters, visible, plan);
    } else {
      maps.firstLayer = std::uint32_t(plan.layers.size());
      maps.perspective = true;
      perspectiveRange(light.position, casters, maps.nearPlane, maps.farPlane);
      const float cutoff = std::clamp(light.cutoffDegrees, 0.0f, 90.0f);
      if (light.type == LightType::Spot && cutoff <= kMaxSpotMapCutoffDegrees) {
        // A little wider than the cone, so its edge never falls on the map's border.
        const float fov = glm::radians(2.0f * cutoff + 2.0f);
        const glm::vec3 forward = lightDirection(light);
        plan.layers.push_back(
            glm::perspectiveRH_ZO(fov, 1.0f, maps.nearPlane, maps.farPlane) *
            glm::lookAtRH(light.position, light.position + forward, upFor(forward)));
        maps.layerCount = 1;
        maps.bias = settings.bias * 2.0f * std::tan(fov * 0.5f) / float(settings.resolution);
      } else {
        const glm::mat4 projection =
            glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, maps.nearPlane, maps.farPlane);
        for (std::uint32_t face = 0; face < kCubeFaces; ++face) {
          const CubeFaceAxes axes = cubeFaceAxes(face);
          plan.layers.push_back(
              projection * glm::lookAtRH(light.position, light.position + axes.forward, axes.up));
        }
        maps.layerCount = kCubeFaces;
        maps.bias = settings.bias * 2.0f / float(settings.resolution);
      }
    }
    maps.light = i;
    plan.lights.push_back(maps);
  }
  return plan;
}

}  // namespace celvk
