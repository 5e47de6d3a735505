#include "engine/scene/face_shadow.h"

#include <algorithm>
#include <cmath>

#include "engine/core/check.h"

namespace celvk {
namespace {

// The node's transform now, in the world: the model's placement for its root.
glm::mat4 nodeWorld(const Scene& scene, const FaceShadow& shadow) {
  const Model& model = scene.models.at(shadow.model);
  if (shadow.node && *shadow.node < model.nodes.size()) return model.nodes[*shadow.node].world;
  return model.placement;
}

// `forward` unit, `right` made orthogonal to it and unit; the fallbacks keep a degenerate
// pose (a node scaled to zero) finite.
std::pair<glm::vec3, glm::vec3> orthonormal(glm::vec3 forward, glm::vec3 right) {
  const float forwardLength = glm::length(forward);
  forward = forwardLength > 1e-12f ? forward / forwardLength : glm::vec3(0.0f, 0.0f, 1.0f);
  right -= glm::dot(right, forward) * forward;
  const float rightLength = glm::length(right);
  if (rightLength > 1e-12f) return {forward, right / rightLength};
  const glm::vec3 any = std::abs(forward.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return {forward, glm::normalize(glm::cross(glm::cross(forward, any), forward))};
}

}  // namespace

FaceShadowThreshold faceShadowThreshold(glm::vec3 forward, glm::vec3 right, glm::vec3 toLight) {
  float f = glm::dot(forward, toLight), r = glm::dot(right, toLight);
  const float length = std::sqrt(f * f + r * r);  // of L projected onto the plane of F and R
  if (length < 1e-4f) {
    f = 0.0f;
    r = 0.0f;
  } else {
    f /= length;
    r /= length;
  }
  return {.t = (1.0f - f) * 0.5f, .mirrored = r < 0.0f};
}

float faceShadowLit(float sdf, float t, float softness) {
  if (!(softness > 0.0f)) return sdf >= t ? 1.0f : 0.0f;
  return std::clamp((sdf - t) / softness + 0.5f, 0.0f, 1.0f);
}

FaceShadowAxesProblem faceShadowAxesProblem(glm::vec3 forward, glm::vec3 right) {
  auto finite = [](glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!finite(forward)) return {"forward", "is not finite"};
  if (!finite(right)) return {"right", "is not finite"};
  if (glm::length(forward) < 1e-6f) return {"forward", "is zero"};
  if (glm::length(right) < 1e-6f) return {"right", "is zero"};
  const float sine = glm::length(glm::cross(glm::normalize(forward), glm::normalize(right)));
  if (sine < 1e-3f) return {"right", "is parallel to forward"};
  return {};
}

std::pair<glm::vec3, glm::vec3> faceShadowAxes(const Scene& scene, const FaceShadow& shadow) {
  const glm::mat3 basis(nodeWorld(scene, shadow));
  return orthonormal(basis * shadow.forward, basis * shadow.right);
}

void useFaceShadowNode(const Scene& scene, FaceShadow& shadow, std::optional<std::uint32_t> node) {
  const Model& entry = scene.models.at(shadow.model);
  shadow.node = node && *node < entry.nodes.size() ? node : std::nullopt;
  shadow.forward = {0.0f, 0.0f, 1.0f};
  shadow.right = {-1.0f, 0.0f, 0.0f};
  if (!shadow.node) return;
  // The model's +Z and -X in the node's space at rest: whatever the bone's own axes.
  const glm::mat3 toNode = glm::inverse(glm::mat3(entry.nodes[*shadow.node].rest));
  const auto [forward, right] = orthonormal(toNode * shadow.forward, toNode * shadow.right);
  if (std::isfinite(forward.x + forward.y + forward.z + right.x + right.y + right.z)) {
    shadow.forward = forward;
    shadow.right = right;
  }
}

FaceShadow defaultFaceShadow(const Scene& scene, std::uint32_t model) {
  const Model& entry = scene.models.at(model);
  FaceShadow shadow{.model = model};
  useFaceShadowNode(scene, shadow, entry.headNode);
  for (std::uint32_t i = 0; i < entry.materialCount; ++i)
    shadow.materials.push_back(entry.firstMaterial + i);
  return shadow;
}

Texture faceShadowTexture(std::string name, RgbaImage image) {
  return Texture{.name = std::move(name),
                 .image = std::move(image),
                 .srgb = false,
                 .wrapU = TextureWrap::ClampToEdge,
                 .wrapV = TextureWrap::ClampToEdge};
}

void setFaceShadow(Scene& scene, FaceShadow shadow) {
  const Model& model = scene.models.at(shadow.model);
  if (shadow.texture < 0 || std::size_t(shadow.texture) >= scene.textures.size())
    throw Error("face shadow of " + model.name + ": its map is not one of the scene's textures");
  auto same = std::find_if(scene.faceShadows.begin(), scene.faceShadows.end(),
                           [&](const FaceShadow& s) { return s.model == shadow.model; });
  if (same == scene.faceShadows.end() && scene.faceShadows.size() >= MAX_FACE_SHADOWS)
    throw Error("face shadow of " + model.name + ": a scene has at most " +
                std::to_string(MAX_FACE_SHADOWS) + " face shadows, one a model");
  for (std::uint32_t i = 0; i < model.materialCount; ++i) {
    Material& material = scene.materials.at(model.firstMaterial + i);
    // TEXCOORD_0 through the base colour's transform: the map is painted over the face's
    // own texture layout.
    material.texture(MaterialTexture::FaceShadow) = {
        .texture = shadow.texture,
        .texcoord = 0,
        .transform = material.texture(MaterialTexture::BaseColor).transform};
  }
  if (same != scene.faceShadows.end())
    *same = std::move(shadow);
  else
    scene.faceShadows.push_back(std::move(shadow));
  markFaceShadowMaterials(scene);
}

void markFaceShadowMaterials(Scene& scene) {
  for (Material& material : scene.materials) material.faceShadow = -1;
  for (std::size_t k = 0; k < scene.faceShadows.size(); ++k)
    for (const std::uint32_t material : scene.faceShadows[k].materials)
      if (material < scene.materials.size())
        scene.materials[material].faceShadow = static_cast<std::int32_t>(k);
}

const FaceShadow* faceShadowOf(const Scene& scene, std::uint32_t model) {
  for (const FaceShadow& shadow : scene.faceShadows)
    if (shadow.model == model) return &shadow;
  return nullptr;
}

}  // namespace celvk
