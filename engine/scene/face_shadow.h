// SDF face shadows: an anime face's shadow drawn from a painted threshold map and the light's
// angle about the head instead of from its normals (docs/rendering.md "Face shadows").
//
// The rule, for a material of FaceShadow `s`, per light: F and R are the head's forward and
// right axes in world space (the node's, posed; R made orthogonal to F), L the unit vector
// towards the light projected onto the plane of F and R and normalized (shorter than 1e-4
// before that: F.L = R.L = 0). Then
//   t = (1 - F.L) / 2                                 0 with the light in front, 1 behind
//   sdf = the map's red at (u, v) when R.L >= 0, at (1 - u, v) when R.L < 0, (u, v) being
//         TEXCOORD_0 after the base colour texture's transform
//   lit = sdf >= t                                    softness w > 0: clamp((sdf - t) / w + 0.5)
// and `lit` replaces that light's N.L before quantization (shaders/face_shadow.glsl).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace celvk {

// The rule's threshold for the unit axes F, R and the unit direction towards the light L,
// and whether the map is read mirrored, at (1 - u, v).
struct FaceShadowThreshold {
  float t = 0.5f;
  bool mirrored = false;
};
FaceShadowThreshold faceShadowThreshold(glm::vec3 forward, glm::vec3 right, glm::vec3 toLight);

// The rule's verdict for a map value `sdf` against threshold `t`: 1 lit, 0 shadowed, and a
// linear ramp of width `softness` around t.
float faceShadowLit(float sdf, float t, float softness);

// Why `forward` and `right` cannot be a head's axes: which of the two ("forward", "right")
// and what ("is zero", "is parallel to forward"); both empty when they can.
struct FaceShadowAxesProblem {
  std::string axis;
  std::string problem;
};
FaceShadowAxesProblem faceShadowAxesProblem(glm::vec3 forward, glm::vec3 right);

// `shadow`'s axes in world space as its node stands now: unit, R orthogonal to F.
std::pair<glm::vec3, glm::vec3> faceShadowAxes(const Scene& scene, const FaceShadow& shadow);

// A face shadow of model `model` with the defaults: the VRM humanoid's head (else the
// model's root), the head's forward and right (a VRM 1.0 avatar and a glTF model face +Z,
// their right side towards -X) expressed in that node's space at rest, every material of
// the model, no softness. Its texture is still to be set.
FaceShadow defaultFaceShadow(const Scene& scene, std::uint32_t model);

// Makes `shadow` follow node `node` of its model (none: the model's root), with the default
// axes there: the model's +Z and -X in the node's space at rest.
void useFaceShadowNode(const Scene& scene, FaceShadow& shadow, std::optional<std::uint32_t> node);

// The threshold map as the face shadows read it: linear data, clamped at the edges.
Texture faceShadowTexture(std::string name, RgbaImage image);

// Adds `shadow` (its texture already in scene.textures) to the scene: its map is bound to
// every material of its model (so that choosing materials later changes flags only), and
// its materials are marked. A model has one face shadow: a second replaces the first.
// Throws celvk::Error when the scene would have more than MAX_FACE_SHADOWS.
void setFaceShadow(Scene& scene, FaceShadow shadow);

// Marks every material of Scene::faceShadows' lists, and only those (after editing them).
void markFaceShadowMaterials(Scene& scene);

// The face shadow of model `model`, or null.
const FaceShadow* faceShadowOf(const Scene& scene, std::uint32_t model);

}  // namespace celvk
