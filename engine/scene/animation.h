// glTF 2.0 keyframe animation (specification section 3.11) as CPU data: samplers of keyframe
// times and values, channels that drive one property of one node, and sampling them at a
// time with the specification's STEP, LINEAR (rotations by normalized slerp) and
// CUBICSPLINE (Hermite with in and out tangents) interpolation. What the animated values
// move is scene/rig.h; reading them from a file is io/gltf_animation.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace celvk {

enum class Interpolation : std::uint8_t { Step, Linear, CubicSpline };
enum class AnimatedProperty : std::uint8_t { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;  // seconds, finite, strictly increasing, at least one key
  // `components` floats per key, row by row; CUBICSPLINE has three rows per key: the
  // in-tangent, the value, the out-tangent. Rotations are x, y, z, w.
  std::vector<float> values;
  std::uint32_t components = 0;  // 3 (translation, scale), 4 (rotation), morph target count
};

struct AnimationChannel {
  std::uint32_t node = 0;  // the node it moves (scene/rig.h: RigNode::source)
  AnimatedProperty property = AnimatedProperty::Translation;
  std::uint32_t sampler = 0;  // index into Animation::samplers
};

struct Animation {
  std::string name;  // the file's name for it, or "animation N"
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  float duration = 0.0f;  // the latest keyframe time of any sampler
};

// The sampler's value at `time` into `out` (`sampler.components` floats). Before the first
// key it holds the first value, after the last the last value. `rotation`: the values are
// unit quaternions, interpolated by normalized slerp (LINEAR, the shorter arc) and normalized
// after CUBICSPLINE. The sampler must satisfy the rules above (the loader checks them).
void sampleAnimation(const AnimationSampler& sampler, float time, bool rotation, float* out);

}  // namespace celvk
