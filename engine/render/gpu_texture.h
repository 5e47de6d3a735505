// A Scene Texture on the GPU: an sRGB image (sampling returns linear colour, as glTF's
// base colour textures need) and the sampler its filter and wrap modes ask for.
// One mip level: minification beyond 2:1 aliases; mipmaps are left for later.
#pragma once

#include "core/handle.h"
#include "core/memory.h"
#include "scene/scene.h"

namespace celvk {

class Context;

struct GpuTexture {
  Image image;
  SamplerHandle sampler;
};

// Throws celvk::Error when the image is empty or larger than the device allows.
GpuTexture uploadTexture(const Context& context, const Texture& texture);

// A 1x1 white texture: what materials without a base colour texture sample.
Texture whiteTexture();

}  // namespace celvk
