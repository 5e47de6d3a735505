// Queries over a whole Scene: the world-space bounds of a range of its objects (camera
// framing, scene files). The Scene types themselves are plain data in scene.h.
#include "engine/scene/scene.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <glm/common.hpp>

namespace celvk {

namespace {
constexpr std::array<std::string_view, 3> kLightTypeNames{"point", "spot", "directional"};
}  // namespace

glm::vec3 lightDirection(const Light& light) {
  // Scaled by its largest component first, so that a finite but huge vector normalizes too.
  const glm::vec3 d = light.direction;
  const float largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(largest > 0.0f) || !std::isfinite(largest)) return {0.0f, 0.0f, -1.0f};
  return glm::normalize(d / largest);
}

std::string_view lightTypeName(LightType type) {
  return kLightTypeNames.at(static_cast<std::size_t>(type));
}

std::optional<LightType> findLightType(std::string_view name) {
  for (std::size_t i = 0; i < kLightTypeNames.size(); ++i)
    if (kLightTypeNames[i] == name) return static_cast<LightType>(i);
  return std::nullopt;
}

// Exact: every vertex of every object is transformed, so a rotated object gets its tight
// box, not the box of its rotated local box (which grows by up to sqrt(3) and would push
// the framed camera back). The cost is one matrix-vector product per vertex per object,
// milliseconds for a million vertices, paid once when a scene is framed. Objects whose mesh
// has no vertices add nothing; with none at all the result is the zero box at the origin,
// as computeBounds gives for an empty mesh.
Bounds objectBounds(const Scene& scene, std::uint32_t firstObject, std::uint32_t count) {
  assert(std::size_t(firstObject) + count <= scene.objects.size());
  const std::size_t end = std::min(std::size_t(firstObject) + count, scene.objects.size());
  bool empty = true;
  Bounds bounds;
  for (std::size_t i = firstObject; i < end; ++i) {
    const SceneObject& object = scene.objects[i];
    assert(object.mesh < scene.meshes.size());
    if (object.mesh >= scene.meshes.size()) continue;
    const Mesh& mesh = scene.meshes[object.mesh];
    for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
      // As posed (scene/rig.h); object transforms are affine (w stays 1).
      const glm::vec3 local =
          mesh.deformable() ? deformedPosition(mesh, object, v) : mesh.vertices[v].position;
      const glm::vec3 point = glm::vec3(object.transform * glm::vec4(local, 1.0f));
      bounds.min = empty ? point : glm::min(bounds.min, point);
      bounds.max = empty ? point : glm::max(bounds.max, point);
      empty = false;
    }
  }
  return bounds;
}

bool hasShadeColors(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(),
                     [](const Material& material) { return material.shadeColor.has_value(); });
}

bool hasMToonMaterials(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(),
                     [](const Material& material) { return material.mtoon.has_value(); });
}

bool hasMToonOutlines(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& material) {
    return material.mtoon && material.mtoon->outlineWidthMode != MToonOutlineWidth::None;
  });
}

bool hasUvAnimation(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& material) {
    return material.mtoon && material.textured() && material.mtoon->animatesUv();
  });
}

}  // namespace celvk
