// Posing a rig: local transforms from the rest pose with the animation's channels applied,
// world transforms parents first, then per object its transform, joint matrices (joint
// world * inverse bind, glTF 3.7.3) and morph weights.
#include "engine/scene/rig.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/scene.h"

namespace celvk {
namespace {

struct LocalPose {
  glm::vec3 translation;
  glm::quat rotation;
  glm::vec3 scale;
  std::vector<float> weights;
};

glm::mat4 composeTransform(const LocalPose& pose) {
  return glm::translate(glm::mat4(1.0f), pose.translation) * glm::mat4_cast(pose.rotation) *
         glm::scale(glm::mat4(1.0f), pose.scale);
}

// Applies every channel of `animation` at `time` to the poses of the nodes it targets
// (all visits of that file node).
void applyAnimation(const Rig& rig, const Animation& animation, float time,
                    std::vector<LocalPose>& poses, std::vector<char>& animated) {
  // The visits of each file node the clip moves, found once rather than per channel.
  std::vector<std::vector<std::uint32_t>> visits;
  for (const AnimationChannel& channel : animation.channels)
    if (channel.node >= visits.size()) visits.resize(std::size_t(channel.node) + 1);
  for (std::size_t n = 0; n < rig.nodes.size(); ++n)
    if (rig.nodes[n].source < visits.size())
      visits[rig.nodes[n].source].push_back(std::uint32_t(n));
  std::vector<float> value;
  for (const AnimationChannel& channel : animation.channels) {
    const AnimationSampler& sampler = animation.samplers[channel.sampler];
    value.resize(sampler.components);
    sampleAnimation(sampler, time, channel.property == AnimatedProperty::Rotation, value.data());
    // Finite keys can still interpolate past float's range (CUBICSPLINE's tangents, LINEAR
    // between keys near its limits): such a value is not applied, the node keeps its rest.
    if (!std::all_of(value.begin(), value.end(), [](float v) { return std::isfinite(v); }))
      continue;
    for (const std::uint32_t n : visits[channel.node]) {
      LocalPose& pose = poses[n];
      // Weights leave a matrix node's transform alone (only its TRS may be animated).
      if (channel.property != AnimatedProperty::Weights) animated[n] = 1;
      switch (channel.property) {
        case AnimatedProperty::Translation:
          pose.translation = {value[0], value[1], value[2]};
          break;
        case AnimatedProperty::Rotation:  // glTF order x, y, z, w
          pose.rotation = glm::quat(value[3], value[0], value[1], value[2]);
          break;
        case AnimatedProperty::Scale:
          pose.scale = {value[0], value[1], value[2]};
          break;
        case AnimatedProperty::Weights:
          pose.weights.assign(value.begin(), value.end());
          break;
      }
    }
  }
}

}  // namespace

void poseRig(const Rig& rig, std::optional<std::uint32_t> animation, float time,
             const glm::mat4& placement, std::span<SceneObject> objects,
             std::vector<glm::mat4>* nodeWorld) {
  std::vector<LocalPose> poses;
  poses.reserve(rig.nodes.size());
  for (const RigNode& node : rig.nodes)
    poses.push_back({node.translation, node.rotation, node.scale, node.weights});
  std::vector<char> animated(rig.nodes.size(), 0);
  if (animation && *animation < rig.animations.size())
    applyAnimation(rig, rig.animations[*animation], time, poses, animated);

  std::vector<glm::mat4> world(rig.nodes.size());
  for (std::size_t n = 0; n < rig.nodes.size(); ++n) {
    const RigNode& node = rig.nodes[n];
    // A node given by a matrix keeps it unless a channel moves it (glTF forbids both).
    const glm::mat4 local = node.matrix && !animated[n] ? *node.matrix : composeTransform(poses[n]);
    world[n] = node.parent >= 0 ? world[std::size_t(node.parent)] * local : local;
  }

  for (const RigObject& bound : rig.objects) {
    if (bound.object >= objects.size()) continue;
    SceneObject& object = objects[bound.object];
    object.morphWeights = poses[bound.node].weights;
    if (bound.skin < 0) {
      object.transform = placement * world[bound.node];
      object.joints.clear();
      continue;
    }
    const Skin& skin = rig.skins[std::size_t(bound.skin)];
    object.transform = placement;
    object.joints.resize(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      object.joints[j] = world[skin.joints[j]] * skin.inverseBind[j];
  }
  if (nodeWorld) *nodeWorld = std::move(world);
}

void poseModel(Scene& scene, std::uint32_t model, std::optional<std::uint32_t> animation,
               float time) {
  Model& entry = scene.models.at(model);
  if (!entry.rig) return;
  std::vector<glm::mat4> world;
  poseRig(*entry.rig, animation, time, entry.placement,
          std::span(scene.objects).subspan(entry.firstObject, entry.objectCount),
          entry.nodes.empty() ? nullptr : &world);
  // A file node's first visit stands for it, as its rest transform does (ModelNode).
  std::vector<char> done(entry.nodes.size(), 0);
  for (std::size_t n = 0; n < world.size(); ++n) {
    const std::uint32_t source = entry.rig->nodes[n].source;
    if (source >= entry.nodes.size() || done[source]) continue;
    done[source] = 1;
    entry.nodes[source].world = entry.placement * world[n];
  }
}

std::optional<std::uint32_t> findAnimation(const Rig& rig, const std::string& name) {
  for (std::size_t i = 0; i < rig.animations.size(); ++i)
    if (rig.animations[i].name == name) return std::uint32_t(i);
  std::uint32_t index = 0;
  const char* end = name.data() + name.size();
  const auto [ptr, error] = std::from_chars(name.data(), end, index);
  if (error == std::errc() && ptr == end && !name.empty() && index < rig.animations.size())
    return index;
  return std::nullopt;
}

Bounds deformedBounds(const Mesh& mesh, const Bounds& rest, const SceneObject& object) {
  Bounds box = rest;
  for (std::size_t t = 0; t < mesh.targets.size() && t < object.morphWeights.size(); ++t) {
    const float weight = object.morphWeights[t];
    if (weight == 0.0f) continue;
    glm::vec3 low(0.0f), high(0.0f);
    for (const glm::vec3& offset : mesh.targets[t].positions) {
      low = glm::min(low, offset * weight);
      high = glm::max(high, offset * weight);
    }
    box.min += low;
    box.max += high;
  }
  if (mesh.skin.empty() || object.joints.empty()) return box;
  Bounds skinned{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const glm::mat4& joint : object.joints) {
    const Bounds moved = transformedBounds(joint, box);
    skinned.min = glm::min(skinned.min, moved.min);
    skinned.max = glm::max(skinned.max, moved.max);
  }
  return skinned;
}

glm::vec3 deformedPosition(const Mesh& mesh, const SceneObject& object, std::uint32_t vertex) {
  glm::vec3 position = mesh.vertices.at(vertex).position;
  for (std::size_t t = 0; t < mesh.targets.size() && t < object.morphWeights.size(); ++t)
    if (!mesh.targets[t].positions.empty())
      position += object.morphWeights[t] * mesh.targets[t].positions[vertex];
  if (mesh.skin.empty() || object.joints.empty()) return position;
  const SkinInfluence& influence = mesh.skin.at(vertex);
  glm::mat4 blended(0.0f);
  for (int k = 0; k < 4; ++k)
    blended += influence.weights[k] *
               object.joints[std::min<std::size_t>(influence.joints[k], object.joints.size() - 1)];
  return glm::vec3(blended * glm::vec4(position, 1.0f));
}

}  // namespace celvk
