// libFuzzer target: glTF 2.0 through loadGltf, as text (.gltf) or binary (.glb): the
// CMake file builds this source twice, with CELVK_FUZZ_EXTENSION ".gltf" and ".glb".
// External buffer and image URIs resolve next to the input, inside the scratch folder.
// An accepted model that can move is posed too (scene/rig.h): at rest and every clip at a
// few times, each pose's objects deformed on the CPU, with the rig's indices checked first
// and every deformed vertex required inside deformedBounds. The work is capped per input.
// The same input is described as celvk-render --info describes it (io/model_info.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/model_info.h"
#include "engine/scene/rig.h"
#include "tests/fuzz/fuzz_support.h"

#ifndef CELVK_FUZZ_EXTENSION
#error "CELVK_FUZZ_EXTENSION must be defined by the build"
#endif

namespace celvk::fuzz {
namespace {

constexpr std::uint32_t kMaxDeformedVertices = 1000;  // per object and pose
constexpr std::size_t kMaxPosedAnimations = 8;
// Roughly one unit per node per channel posed, per vertex per target or joint deformed:
// enough for every seed, small enough that an input stays far below the 10 s timeout.
constexpr std::size_t kWorkBudget = std::size_t(1) << 22;

std::string str(std::size_t n) {
  return std::to_string(n);
}

// The indices poseRig, sampleAnimation and deformedPosition follow without checking.
void checkRigIndices(const Rig& rig, const LoadedModel& model) {
  for (std::size_t n = 0; n < rig.nodes.size(); ++n)
    if (rig.nodes[n].parent < -1 || rig.nodes[n].parent >= static_cast<std::int64_t>(n))
      finding("rig node " + str(n) + " has parent " + std::to_string(rig.nodes[n].parent));
  for (const Skin& skin : rig.skins) {
    if (skin.joints.empty() || skin.inverseBind.size() != skin.joints.size())
      finding("a skin of " + str(skin.joints.size()) + " joints has " +
              str(skin.inverseBind.size()) + " inverse bind matrices");
    for (const std::uint32_t joint : skin.joints)
      if (joint >= rig.nodes.size()) finding("a skin joint is not a rig node");
  }
  for (const RigObject& bound : rig.objects) {
    if (bound.object >= model.objects.size() || bound.node >= rig.nodes.size() || bound.skin < -1 ||
        bound.skin >= static_cast<std::int64_t>(rig.skins.size()))
      finding("a rig object's object, node or skin is out of range");
    if (model.objects[bound.object].mesh >= model.meshes.size())
      finding("an object's mesh index is out of range");
    const Mesh& mesh = model.meshes[model.objects[bound.object].mesh];
    if (bound.skin >= 0 && mesh.skin.empty()) finding("a mesh without JOINTS_0 is skinned");
  }
  for (const Animation& animation : rig.animations)
    for (const AnimationChannel& channel : animation.channels) {
      if (channel.sampler >= animation.samplers.size())
        finding("clip '" + animation.name + "' has a channel without its sampler");
      const AnimationSampler& sampler = animation.samplers[channel.sampler];
      const std::size_t rows = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
      const std::uint32_t components = channel.property == AnimatedProperty::Rotation ? 4
                                       : channel.property == AnimatedProperty::Weights
                                           ? sampler.components
                                           : 3;
      if (sampler.times.empty() || sampler.components != components || components == 0 ||
          sampler.values.size() != sampler.times.size() * rows * components)
        finding("clip '" + animation.name + "' has a sampler of " + str(sampler.times.size()) +
                " keys, " + str(sampler.values.size()) + " values of " + str(sampler.components) +
                " components");
      if (sampler.times.back() > animation.duration) finding("a key after the clip's duration");
    }
  for (const Mesh& mesh : model.meshes) {
    const std::size_t n = mesh.vertices.size();
    if (!mesh.skin.empty() && mesh.skin.size() != n) finding("a skin not one per vertex");
    for (const MorphTarget& target : mesh.targets)
      if ((!target.positions.empty() && target.positions.size() != n) ||
          (!target.normals.empty() && target.normals.size() != n))
        finding("a morph target not one offset per vertex");
  }
}

float largest(const glm::vec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

bool finite(const Bounds& box) {
  return fuzz::finite(box.min) && fuzz::finite(box.max);
}

// The object's first vertices deformed must lie in deformedBounds, up to float rounding:
// a generous multiple of the magnitudes that enter the sums (positions and offsets before
// skinning, joint matrix entries), so that a far-off model moved back near the origin
// does not count its rounding as a finding. Skipped where anything is not finite (huge
// animated values may overflow; that is not what this checks).
void checkDeformed(const Mesh& mesh, const SceneObject& object, std::uint32_t vertices) {
  const Bounds rest = computeBounds(mesh);
  const Bounds box = deformedBounds(mesh, rest, object);
  SceneObject unskinned;
  unskinned.morphWeights = object.morphWeights;
  const Bounds morphed = deformedBounds(mesh, rest, unskinned);
  if (!finite(box) || !finite(morphed)) return;
  const bool skinned = !mesh.skin.empty() && !object.joints.empty();
  float jointScale = 1.0f;  // the largest row sum of |entries| of a joint matrix
  if (skinned)
    for (const glm::mat4& joint : object.joints)
      for (int row = 0; row < 3; ++row)
        jointScale = std::max(jointScale, std::abs(joint[0][row]) + std::abs(joint[1][row]) +
                                              std::abs(joint[2][row]) + std::abs(joint[3][row]));
  const float magnitude = 1.0f + std::max(largest(morphed.min), largest(morphed.max));
  const float slack = 1e-4f * magnitude * jointScale +
                      1e-4f * (1.0f + std::max(largest(box.min), largest(box.max)));
  if (!std::isfinite(slack)) return;
  for (std::uint32_t v = 0; v < vertices; ++v) {
    if (skinned) {
      const SkinInfluence& influence = mesh.skin[v];
      float sum = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const float weight = influence.weights[k];
        if (!std::isfinite(weight) || weight < 0.0f) finding("a skin weight is negative or NaN");
        if (weight > 0.0f && influence.joints[k] >= object.joints.size())
          finding("vertex " + str(v) + " of mesh '" + mesh.name + "' uses joint " +
                  str(influence.joints[k]) + " of " + str(object.joints.size()));
        sum += weight;
      }
      if (std::abs(sum - 1.0f) > 1e-3f) finding("a vertex's skin weights do not sum to 1");
    }
    const glm::vec3 position = deformedPosition(mesh, object, v);
    if (!fuzz::finite(position)) continue;
    for (int axis = 0; axis < 3; ++axis)
      if (position[axis] < box.min[axis] - slack || position[axis] > box.max[axis] + slack)
        finding("vertex " + str(v) + " of mesh '" + mesh.name +
                "' deformed lies outside deformedBounds on axis " + std::to_string(axis));
  }
}

// Poses `objects` and checks them, while `budget` lasts.
void poseAndCheck(const LoadedModel& model, std::optional<std::uint32_t> clip, float time,
                  std::vector<SceneObject>& objects, std::size_t& budget) {
  const Rig& rig = *model.rig;
  const std::size_t channels = clip ? rig.animations[*clip].channels.size() : 0;
  const std::size_t poseCost = rig.nodes.size() * (channels + 1) + rig.objects.size();
  if (poseCost > budget) return;
  budget -= poseCost;
  poseRig(rig, clip, time, glm::mat4(1.0f), objects);
  for (const RigObject& bound : rig.objects) {
    const SceneObject& object = objects[bound.object];
    const Mesh& mesh = model.meshes[object.mesh];
    if (bound.skin >= 0 &&
        object.joints.size() != rig.skins[static_cast<std::size_t>(bound.skin)].joints.size())
      finding("a skinned object has " + str(object.joints.size()) + " joint matrices for " +
              str(rig.skins[static_cast<std::size_t>(bound.skin)].joints.size()) + " joints");
    for (const float weight : object.morphWeights)
      if (!std::isfinite(weight)) finding("a posed morph weight is not finite");
    const auto vertices = static_cast<std::uint32_t>(
        std::min<std::size_t>(mesh.vertices.size(), kMaxDeformedVertices));
    const std::size_t cost = (2 * mesh.targets.size() + 1) * mesh.vertices.size() +
                             16 * object.joints.size() +
                             std::size_t(vertices) * (mesh.targets.size() + 8);
    if (cost > budget) return;
    budget -= cost;
    checkDeformed(mesh, object, vertices);
  }
}

// At rest, then each of the first clips at its start, middle, end, far past the end and
// at a NaN time (sampleAnimation holds the first key).
void checkRig(const LoadedModel& model) {
  if (!model.rig) return;
  checkRigIndices(*model.rig, model);
  std::vector<SceneObject> objects = model.objects;
  std::size_t budget = kWorkBudget;
  try {
    poseAndCheck(model, std::nullopt, 0.0f, objects, budget);
    const std::size_t clips = std::min(model.rig->animations.size(), kMaxPosedAnimations);
    for (std::uint32_t clip = 0; clip < clips; ++clip) {
      const float duration = model.rig->animations[clip].duration;
      for (const float time :
           {0.0f, 0.5f * duration, duration, 1e30f, std::numeric_limits<float>::quiet_NaN()})
        poseAndCheck(model, clip, time, objects, budget);
    }
  } catch (const std::exception& error) {
    finding(std::string("posing an accepted model threw: ") + error.what());
  }
}

}  // namespace
}  // namespace celvk::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celvk;
  const std::filesystem::path path =
      fuzz::writeInput(std::string("input") + CELVK_FUZZ_EXTENSION,
                       std::string_view(reinterpret_cast<const char*>(data), size));
  fuzz::loadAndCheck(path, [](const std::filesystem::path& file) {
    LoadedModel model = loadGltf(file);
    fuzz::checkRig(model);
    return model;
  });
  // celvk-render --info reads the same bytes as plain JSON, a VRM's extensions included: it
  // may refuse them only with one line naming the file.
  try {
    const std::string description = describeModelFile(path);
    if (description.rfind(path.string() + ": ", 0) != 0)
      fuzz::finding("a description that does not start with the file's name");
  } catch (const Error& error) {
    fuzz::checkRefusal(error, path.string() + ": ");
  } catch (const std::exception& error) {
    fuzz::finding(std::string("--info: an exception other than celvk::Error: ") + error.what());
  }
  return 0;
}
