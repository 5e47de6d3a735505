// glTF animations read into scene/animation.h's Animation, every sampler and channel checked
// against the specification (section 3.11 and its accessor rules) before anything plays.
// Private to the glTF loader; errors are celvk::Error without the file name.
#pragma once

#include <vector>

#include <tiny_gltf.h>

#include "engine/scene/animation.h"

namespace celvk::gltf {

// Every animation of the file, in file order. AnimationChannel::node is the glTF node index.
// A weights channel has as many components as its node's mesh has morph targets.
// Channels without a node (KHR_animation_pointer's among them) are skipped and samplers no
// kept channel uses are dropped, so AnimationChannel::sampler indexes Animation::samplers,
// not the file's sampler list. Throws celvk::Error on the first rule a file breaks.
std::vector<Animation> readAnimations(const tinygltf::Model& model);

}  // namespace celvk::gltf
