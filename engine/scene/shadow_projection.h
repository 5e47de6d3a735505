// Where each shadow map looks: the matrices of the shadow pass's layers, planned on the CPU
// from the lights, the casters' bounds and the camera. glm only; GpuScene uploads the plan
// and the Renderer's shadow pass draws it (render/shadow_pass.h).
//   directional: one orthographic map over what the camera sees of the casters' box, its
//     size rounded up to quarter octaves and its centre snapped to whole texels, so it
//     neither swims nor shimmers as the camera moves; depth covers every caster.
//   spot, cutoff <= kMaxSpotMapCutoffDegrees: one perspective map over the cone.
//   point, and wider spots: a cube of six 90-degree maps along the world axes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/camera.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene.h"
#include "engine/scene/shadows.h"

namespace celvk {

// A spot light's cone up to this half-angle fits one map; a wider one gets a cube.
inline constexpr float kMaxSpotMapCutoffDegrees = 60.0f;
inline constexpr std::uint32_t kCubeFaces = 6;

// One casting light's maps.
struct LightShadowMaps {
  std::uint32_t light = 0;       // index into the scene's lights
  std::uint32_t firstLayer = 0;  // into ShadowPlan::layers
  std::uint32_t layerCount = 0;  // 1, or kCubeFaces
  bool perspective = false;
  // The constant bias (ShadowSettings::bias texels) in world units; a perspective map's
  // texels grow with the distance, so there it is per unit of distance from the light.
  float bias = 0.0f;
  float nearPlane = 0.0f;  // perspective maps
  float farPlane = 0.0f;
};

struct ShadowPlan {
  std::vector<glm::mat4> layers;  // world -> clip (Vulkan depth 0..1) of each layer
  std::vector<LightShadowMaps> lights;
};

// Face `face` (SHADOW_FACE_* of shared/interface.h) of a cube of maps: the world axis it
// looks along and its up vector; shadows.glsl builds the same.
struct CubeFaceAxes {
  glm::vec3 forward;
  glm::vec3 up;
};
CubeFaceAxes cubeFaceAxes(std::uint32_t face);

// The maps of every light of `lights` that casts (Light::castShadows), in light order; none
// when shadows are off. `casters` is the world box of what is drawn (every object can cast
// and receive); `aspect` is the target's width / height.
ShadowPlan planShadowMaps(std::span<const Light> lights, const ShadowSettings& settings,
                          const Bounds& casters, const Camera& camera, float aspect);

}  // namespace celvk
