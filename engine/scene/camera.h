// The paper's virtual camera and the eye-space transforms every shader relies on.
// Vulkan conventions: right-handed world, depth 0..1, clip-space y pointing down, so a
// counter-clockwise triangle in world space stays counter-clockwise on screen.
#pragma once

#include <glm/glm.hpp>

namespace celvk {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 4.0f};
  glm::vec3 target{0.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float verticalFovDegrees = 45.0f;
  float nearPlane = 0.1f;
  float farPlane = 100.0f;

  glm::mat4 view() const;
  // `aspect` is width / height of the target.
  glm::mat4 projection(float aspect) const;
  bool operator==(const Camera&) const = default;
};

// `camera` with its eye turned `degrees` about the axis through its target along its up
// vector (counter-clockwise seen from above: +90 takes an eye on +z to +x), at the same
// distance and height; target, up and lens unchanged. A turntable's camera at each time.
Camera orbitAboutUp(const Camera& camera, float degrees);

// A turntable's camera `time` seconds in: `start` turned 360 * time / secondsPerTurn
// degrees by orbitAboutUp, the angle taken from the fraction of a turn so that whole turns
// land exactly on `start`. celvk-render's --turntable, the demo's and the golden animation
// all compute it here, so their frames agree to the bit.
Camera turntableCamera(const Camera& start, float secondsPerTurn, float time);

// A world-space point in eye coordinates.
glm::vec3 toEyeSpace(const glm::mat4& view, const glm::vec3& worldPosition);

// The matrix that takes object-space normals to eye space: the inverse transpose of the
// upper 3x3 of view * model, correct under non-uniform scale.
glm::mat3 eyeNormalMatrix(const glm::mat4& view, const glm::mat4& model);

}  // namespace celvk
