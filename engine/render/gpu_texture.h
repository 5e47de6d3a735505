// A Scene Texture on the GPU: an sRGB image (sampling returns linear colour, as glTF's
// base colour textures need) and the sampler its filter and wrap modes ask for.
// Mipmapped as its sampler asks (scene/mipmaps.h makes the levels on the CPU).
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "engine/core/handle.h"
#include "engine/core/memory.h"
#include "engine/scene/scene.h"

namespace celvk {

class Context;

struct GpuTexture {
  Image image;
  SamplerHandle sampler;
};

// Throws celvk::Error when the image is empty or larger than the device allows.
GpuTexture uploadTexture(const Context& context, const Texture& texture);

// An image of `format` filled from `data` (`bytes`: tightly packed rows, top row first),
// left readable by fragment shaders. Throws celvk::Error naming `name` when the extent is
// empty or beyond the device's limit.
Image uploadImage(const Context& context, VkExtent2D extent, VkFormat format, const void* data,
                  std::size_t bytes, const std::string& name);

// The same with mip levels: `levels[i]` is level i, each half the one before it (rounded
// down, at least 1 texel), packed 8-bit RGBA.
Image uploadImage(const Context& context, VkFormat format, std::span<const RgbaImage* const> levels,
                  const std::string& name);

// `mipmap` None samples level 0 alone (maxLod 0).
SamplerHandle createSampler(const Context& context, TextureFilter magFilter,
                            TextureFilter minFilter, TextureWrap wrapU, TextureWrap wrapV,
                            TextureMipmap mipmap = TextureMipmap::None);

// A 1x1 white texture: what materials without a base colour texture sample.
Texture whiteTexture();

}  // namespace celvk
