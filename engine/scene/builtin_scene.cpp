// Camera framing from bounds and the one-model scene.
#include "engine/scene/builtin_scene.h"

#include <algorithm>
#include <cmath>

namespace celvk {

float boundingRadius(const Mesh& mesh, const glm::vec3& center) {
  float radius = 0.0f;
  for (const Vertex& vertex : mesh.vertices)
    radius = std::max(radius, glm::length(vertex.position - center));
  return radius;
}

void frameSphere(Camera& camera, const glm::vec3& center, float sphereRadius, float aspect) {
  const float radius = std::max(sphereRadius, 1e-3f);
  glm::vec3 direction = camera.eye - camera.target;
  if (glm::length(direction) < 1e-6f) direction = {0.0f, 0.0f, 1.0f};
  direction = glm::normalize(direction);
  constexpr float kMargin = 1.08f;
  const float halfFovY = glm::radians(camera.verticalFovDegrees) * 0.5f;
  const float halfFovX = std::atan(std::tan(halfFovY) * aspect);
  const float halfFov = std::min(halfFovY, halfFovX);
  const float distance = kMargin * radius / std::sin(halfFov);
  camera.target = center;
  camera.eye = camera.target + direction * distance;
  // Depth precision comes from the near/far ratio, so keep both tight around the sphere.
  camera.nearPlane = std::max(distance - 2.0f * radius, distance * 1e-3f);
  camera.farPlane = distance + 2.0f * radius;
}

Scene makeSingleModelScene(Mesh mesh, const Material& material, const Light& light, float aspect) {
  Scene scene;
  const glm::vec3 center = computeBounds(mesh).center();
  const float radius = boundingRadius(mesh, center);
  scene.meshes.push_back(std::move(mesh));
  scene.materials.push_back(material);
  scene.lights.push_back(light);
  scene.objects.push_back({.mesh = 0, .transform = glm::mat4(1.0f)});
  scene.models.push_back({.name = scene.meshes.front().name,
                          .firstObject = 0,
                          .objectCount = 1,
                          .firstMaterial = 0,
                          .materialCount = 1});
  // Slightly from above, so flat models lying in the XZ plane (the torus, the knot) show
  // their shape instead of their edge.
  scene.camera.eye = glm::vec3(0.0f, 1.5f, 4.0f);
  frameSphere(scene.camera, center, radius, aspect);
  return scene;
}

}  // namespace celvk
