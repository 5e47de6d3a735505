// glTF animations to scene/animation.h, checked by the rules of the specification's section
// 3.11 ("Animations"), Appendix C and the animation.sampler schema, as the glTF-Validator
// applies them: a file that breaks one fails to load with a one-line message naming the
// animation, the sampler or channel and the accessor, instead of playing something else.
#include "engine/io/gltf_animation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/check.h"
#include "engine/io/gltf_accessors.h"

namespace celvk::gltf {
namespace {

// Section 3.11's table of output accessors; inputs are SCALAR float (the sampler schema).
const AttributeRule kInputRule{"input", {TINYGLTF_TYPE_SCALAR}, {{kFloat, false}}};
const std::vector<Encoding> kFloatOrNormalized{
    {kFloat, false}, {kByte, true}, {kUnsignedByte, true}, {kShort, true}, {kUnsignedShort, true}};
const AttributeRule kTranslationRule{"translation output", {TINYGLTF_TYPE_VEC3}, {{kFloat, false}}};
const AttributeRule kRotationRule{"rotation output", {TINYGLTF_TYPE_VEC4}, kFloatOrNormalized};
const AttributeRule kScaleRule{"scale output", {TINYGLTF_TYPE_VEC3}, {{kFloat, false}}};
const AttributeRule kWeightsRule{"weights output", {TINYGLTF_TYPE_SCALAR}, kFloatOrNormalized};

// What the channels using a sampler make of its output.
struct OutputUse {
  AnimatedProperty property = AnimatedProperty::Translation;
  std::uint32_t components = 0;  // 3, 4 or the target mesh's morph target count
  std::size_t channel = 0;       // the first channel that uses it, for messages
};

const char* propertyName(AnimatedProperty property) {
  switch (property) {
    case AnimatedProperty::Translation:
      return "translation";
    case AnimatedProperty::Rotation:
      return "rotation";
    case AnimatedProperty::Scale:
      return "scale";
    case AnimatedProperty::Weights:
      return "weights";
  }
  return "?";
}

const char* interpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Step:
      return "STEP";
    case Interpolation::Linear:
      return "LINEAR";
    case Interpolation::CubicSpline:
      return "CUBICSPLINE";
  }
  return "?";
}

std::optional<AnimatedProperty> propertyFromPath(const std::string& path) {
  for (const AnimatedProperty property : {AnimatedProperty::Translation, AnimatedProperty::Rotation,
                                          AnimatedProperty::Scale, AnimatedProperty::Weights})
    if (path == propertyName(property)) return property;
  return std::nullopt;
}

std::optional<Interpolation> interpolationFromName(const std::string& name) {
  for (const Interpolation interpolation :
       {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline})
    if (name == interpolationName(interpolation)) return interpolation;
  return std::nullopt;
}

const AttributeRule& outputRule(AnimatedProperty property) {
  switch (property) {
    case AnimatedProperty::Rotation:
      return kRotationRule;
    case AnimatedProperty::Scale:
      return kScaleRule;
    case AnimatedProperty::Weights:
      return kWeightsRule;
    case AnimatedProperty::Translation:
      break;
  }
  return kTranslationRule;
}

// Names and paths from the file, quoted; control characters would break the message's line.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  return out + "\"";
}

// The shortest text that reads back as the same float ("0.1", "1.0000001", "nan", "-inf"):
// two times that differ in the last bit must not both print as "1".
std::string number(float value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

// "animation 2 "Walk"", or "animation 2" for an unnamed one.
std::string describeAnimation(const tinygltf::Animation& animation, std::size_t index) {
  std::string text = "animation " + std::to_string(index);
  // Appended piecewise: `" " + quoted(...)` makes GCC 12's -Wrestrict misfire.
  if (!animation.name.empty()) text.append(" ").append(quoted(animation.name));
  return text;
}

// The morph target count of the mesh of node `nodeIndex`, the length of a weights key.
// Section 3.11: "Nodes that do not contain a mesh with morph targets MUST NOT be targeted
// with "weights" path". Every primitive of a mesh has the same count (the validator's
// MESH_PRIMITIVES_UNEQUAL_TARGETS_COUNT), so the first one's is the mesh's.
std::uint32_t morphTargetCount(const tinygltf::Model& model, int nodeIndex,
                               const std::string& where) {
  const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(nodeIndex)];
  const std::string target = where + " targets the weights of node " + std::to_string(nodeIndex);
  if (node.mesh < 0) throw Error(target + ", which has no mesh");
  if (static_cast<std::size_t>(node.mesh) >= model.meshes.size())
    throw Error(target + ", whose mesh " + std::to_string(node.mesh) + " does not exist (" +
                std::to_string(model.meshes.size()) + " meshes)");
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
  const std::size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
  if (targets == 0)
    throw Error(target + ", whose mesh " + std::to_string(node.mesh) + " has no morph targets");
  return static_cast<std::uint32_t>(targets);
}

// Keyframe times of accessor `index`: at least one, finite, >= 0 and strictly increasing.
// animation.sampler.schema.json on "input": the accessor "MUST be of scalar type with
// floating-point components. The values represent time in seconds with time[0] >= 0.0,
// and strictly increasing values, i.e., time[n + 1] > time[n]". Section 3.11 adds that it
// "MUST have its min and max properties defined" and that sampler data "MUST NOT contain
// infinite or NaN values" (the validator's ACCESSOR_ANIMATION_INPUT_NEGATIVE, _NON_INCREASING).
std::vector<float> readTimes(const tinygltf::Model& model, int index) {
  const std::string what = "input accessor " + std::to_string(index);
  FloatArray input = readFloats(model, index, kInputRule);
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.minValues.size() != 1 || accessor.maxValues.size() != 1)
    throw Error(what + " has no min and max, which animation inputs must declare");
  std::vector<float> times = std::move(input.values);
  if (times.empty()) throw Error(what + " has no keys");
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto key = [&] { return what + " key " + std::to_string(k) + " is " + number(times[k]); };
    if (!std::isfinite(times[k])) throw Error(key());
    if (times[k] < 0.0f) throw Error(key() + ", before time 0");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw Error(key() + ", not after key " + std::to_string(k - 1) + " (" + number(times[k - 1]) +
                  "); times must increase strictly");
  }
  return times;
}

// "in-tangent", "value" or "out-tangent" for CUBICSPLINE rows, "" for the others'.
std::string rowName(const AnimationSampler& sampler, std::size_t row) {
  if (sampler.interpolation != Interpolation::CubicSpline) return "";
  static const char* const kRows[] = {" in-tangent", " value", " out-tangent"};
  return kRows[row % 3];
}

// Output values: as many keys as times (three rows each for CUBICSPLINE) of `components`
// floats, all finite; rotation values scaled to unit quaternions. Normalized integers arrive
// off unit length by their quantization and float exporters by their rounding; a zero
// quaternion is no rotation at all. Tangents are derivatives, not rotations: left as written.
void readValues(const tinygltf::Model& model, int index, const OutputUse& use,
                AnimationSampler& sampler) {
  const std::string what = "output accessor " + std::to_string(index);
  FloatArray output = readFloats(model, index, outputRule(use.property));
  const std::size_t rows = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
  // A weights key is one SCALAR element per morph target, the others one VEC3/VEC4 element.
  const bool weights = use.property == AnimatedProperty::Weights;
  const std::size_t expected = sampler.times.size() * rows * (weights ? use.components : 1);
  if (output.count != expected) {
    const bool oneKey = sampler.times.size() == 1;
    throw Error(what + " has " + std::to_string(output.count) + " elements; " +
                std::to_string(sampler.times.size()) + " " +
                interpolationName(sampler.interpolation) + (oneKey ? " key of " : " keys of ") +
                propertyName(use.property) +
                (weights ? " for " + std::to_string(use.components) + " morph targets" : "") +
                (oneKey ? " needs " : " need ") + std::to_string(expected));
  }
  sampler.values = std::move(output.values);
  sampler.components = use.components;

  const std::size_t c = use.components;
  for (std::size_t row = 0; row * c < sampler.values.size(); ++row) {
    float* values = sampler.values.data() + row * c;
    const auto key = [&] {
      return what + " key " + std::to_string(row / rows) + rowName(sampler, row);
    };
    for (std::size_t i = 0; i < c; ++i)
      if (!std::isfinite(values[i]))
        throw Error(key() + " component " + std::to_string(i) + " is " + number(values[i]));
    const bool valueRow = rows == 1 || row % 3 == 1;
    if (use.property != AnimatedProperty::Rotation || !valueRow) continue;
    // In double: float components near 1e-20 would square to 0 in float.
    double squared = 0.0;
    for (std::size_t i = 0; i < 4; ++i) squared += double(values[i]) * values[i];
    if (squared == 0.0) throw Error(key() + " is the zero quaternion, which is no rotation");
    const double length = std::sqrt(squared);
    for (std::size_t i = 0; i < 4; ++i) values[i] = static_cast<float>(values[i] / length);
  }
}

// One sampler for the channels that use it as `use` says.
AnimationSampler readSampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& source,
                             Interpolation interpolation, const OutputUse& use) {
  AnimationSampler sampler;
  sampler.interpolation = interpolation;
  sampler.times = readTimes(model, source.input);
  // Appendix C: "An animation sampler that uses cubic spline interpolation MUST have at least
  // 2 keyframes."
  if (interpolation == Interpolation::CubicSpline && sampler.times.size() < 2)
    throw Error("CUBICSPLINE needs at least 2 keys; input accessor " +
                std::to_string(source.input) + " has " + std::to_string(sampler.times.size()));
  readValues(model, source.output, use, sampler);
  return sampler;
}

// One sampler may drive several channels (section 3.11's "Animate two nodes with the same
// sampler"), but its output is read once: translation and scale share a format; rotations
// are normalized and weights sized by their mesh, so those cannot share with anything else.
bool compatible(const OutputUse& a, const OutputUse& b) {
  const auto vec3 = [](AnimatedProperty p) {
    return p == AnimatedProperty::Translation || p == AnimatedProperty::Scale;
  };
  if (a.property != b.property && !(vec3(a.property) && vec3(b.property))) return false;
  return a.components == b.components;
}

// The channels of an animation, checked, and what each used sampler must be read as.
// `uses` is by file sampler index; AnimationChannel::sampler is still the file's index.
std::vector<AnimationChannel> readChannels(const tinygltf::Model& model,
                                           const tinygltf::Animation& animation,
                                           const std::string& name,
                                           std::map<std::size_t, OutputUse>& uses) {
  std::vector<AnimationChannel> channels;
  std::map<std::pair<int, AnimatedProperty>, std::size_t> targets;  // to the first channel
  for (std::size_t i = 0; i < animation.channels.size(); ++i) {
    const tinygltf::AnimationChannel& source = animation.channels[i];
    const std::string where = name + " channel " + std::to_string(i);
    if (source.sampler < 0 || static_cast<std::size_t>(source.sampler) >= animation.samplers.size())
      throw Error(where + " uses sampler " + std::to_string(source.sampler) +
                  ", which does not exist (" + std::to_string(animation.samplers.size()) +
                  " samplers)");
    // Section 3.11: "When the node property is not defined, the animation channel is
    // ignored unless target information is provided by other means, such as extensions"
    // (KHR_animation_pointer's "pointer" path, which celvk does not play).
    if (source.target_node < 0 || source.target_path == "pointer") continue;
    if (static_cast<std::size_t>(source.target_node) >= model.nodes.size())
      throw Error(where + " targets node " + std::to_string(source.target_node) +
                  ", which does not exist (" + std::to_string(model.nodes.size()) + " nodes)");
    const std::optional<AnimatedProperty> property = propertyFromPath(source.target_path);
    if (!property)
      throw Error(where + " targets the unknown path " + quoted(source.target_path) +
                  " (not translation, rotation, scale or weights)");
    const std::string target =
        std::string(propertyName(*property)) + " of node " + std::to_string(source.target_node);
    // Section 3.11: a node with a matrix "MUST NOT" have its TRS properties targeted.
    if (*property != AnimatedProperty::Weights &&
        !model.nodes[static_cast<std::size_t>(source.target_node)].matrix.empty())
      throw Error(where + " targets the " + target +
                  ", which has a matrix; only nodes with TRS properties may be animated");
    // Section 3.11: "Within one animation, each target (a combination of a node and a path)
    // MUST NOT be used more than once."
    const auto [first, added] = targets.emplace(std::pair(source.target_node, *property), i);
    if (!added)
      throw Error(where + " targets the " + target + ", as channel " +
                  std::to_string(first->second) + " does already");

    OutputUse use{*property, 0, i};
    switch (*property) {
      case AnimatedProperty::Translation:
      case AnimatedProperty::Scale:
        use.components = 3;
        break;
      case AnimatedProperty::Rotation:
        use.components = 4;
        break;
      case AnimatedProperty::Weights:
        use.components = morphTargetCount(model, source.target_node, where);
        break;
    }
    const auto [used, fresh] = uses.emplace(static_cast<std::size_t>(source.sampler), use);
    if (!fresh && !compatible(used->second, use))
      throw Error(where + " uses sampler " + std::to_string(source.sampler) + " for the " + target +
                  " (" + std::to_string(use.components) + " floats a key), but channel " +
                  std::to_string(used->second.channel) + " uses it for " +
                  propertyName(used->second.property) + " (" +
                  std::to_string(used->second.components) + " floats a key)");
    channels.push_back({static_cast<std::uint32_t>(source.target_node), *property,
                        static_cast<std::uint32_t>(source.sampler)});
  }
  return channels;
}

Animation readAnimation(const tinygltf::Model& model, std::size_t index) {
  const tinygltf::Animation& source = model.animations[index];
  const std::string name = describeAnimation(source, index);
  Animation animation;
  animation.name = source.name.empty() ? "animation " + std::to_string(index) : source.name;

  std::map<std::size_t, OutputUse> uses;
  animation.channels = readChannels(model, source, name, uses);

  // Only used samplers are read and kept (an unused one moves nothing and has no property
  // to check its output against), so the kept ones are renumbered.
  std::vector<std::uint32_t> renumbered(source.samplers.size(), 0);
  for (std::size_t s = 0; s < source.samplers.size(); ++s) {
    const std::string where = name + " sampler " + std::to_string(s);
    const std::string& text = source.samplers[s].interpolation;
    const std::optional<Interpolation> interpolation = interpolationFromName(text);
    if (!interpolation)
      throw Error(where + " has the unknown interpolation " + quoted(text) +
                  " (not STEP, LINEAR or CUBICSPLINE)");
    const auto use = uses.find(s);
    if (use == uses.end()) continue;
    try {
      animation.samplers.push_back(
          readSampler(model, source.samplers[s], *interpolation, use->second));
    } catch (const Error& error) {
      throw Error(where + ": " + error.what());
    }
    renumbered[s] = static_cast<std::uint32_t>(animation.samplers.size() - 1);
    animation.duration = std::max(animation.duration, animation.samplers.back().times.back());
  }
  for (AnimationChannel& channel : animation.channels)
    channel.sampler = renumbered[channel.sampler];
  return animation;
}

}  // namespace

std::vector<Animation> readAnimations(const tinygltf::Model& model) {
  std::vector<Animation> animations;
  animations.reserve(model.animations.size());
  for (std::size_t i = 0; i < model.animations.size(); ++i)
    animations.push_back(readAnimation(model, i));
  return animations;
}

}  // namespace celvk::gltf
