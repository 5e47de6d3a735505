// View and projection matrices for Vulkan's clip space.
#include "engine/scene/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace celvk {

glm::mat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
  // GLM_FORCE_DEPTH_ZERO_TO_ONE (set by the build) gives Vulkan's 0..1 depth; flipping y
  // turns OpenGL's y-up clip space into Vulkan's y-down framebuffer.
  glm::mat4 projection =
      glm::perspective(glm::radians(verticalFovDegrees), aspect, nearPlane, farPlane);
  projection[1][1] *= -1.0f;
  return projection;
}

Camera orbitAboutUp(const Camera& camera, float degrees) {
  Camera turned = camera;
  const glm::vec3 axis = glm::normalize(camera.up);
  const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis);
  turned.eye = camera.target + glm::vec3(rotation * glm::vec4(camera.eye - camera.target, 0.0f));
  return turned;
}

Camera turntableCamera(const Camera& start, float secondsPerTurn, float time) {
  const float turns = time / secondsPerTurn;
  return orbitAboutUp(start, 360.0f * (turns - std::floor(turns)));
}

glm::vec3 toEyeSpace(const glm::mat4& view, const glm::vec3& worldPosition) {
  return glm::vec3(view * glm::vec4(worldPosition, 1.0f));
}

glm::mat3 eyeNormalMatrix(const glm::mat4& view, const glm::mat4& model) {
  return glm::transpose(glm::inverse(glm::mat3(view * model)));
}

}  // namespace celvk
