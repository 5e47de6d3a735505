// The mip chain of a colour texture, made on the CPU at upload: each level half the one above
// (rounded down, at least 1), every texel the mean of the 2x2 texels above it (1x2 or 2x1
// once a side is 1; an odd side's last row or column is left out, as a box filter does), the
// colour averaged in linear light (the texels are sRGB-encoded, and averaging the encoded
// values would darken every edge between light and dark) and alpha as it is. Colour is not
// weighted by alpha: for the alpha modes that read it (MASK, BLEND) the smaller levels of a
// cut-out may pick up the colour of its transparent texels. On the CPU rather than by blits on the
// device: the same bytes on every driver, so the goldens of minified textures do not depend on a
// blit's filter.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/scene/rgba_image.h"

namespace celvk {

// floor(log2(max(width, height))) + 1: the levels down to 1x1.
std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height);

// Levels 1 .. mipLevelCount - 1 of `image` (level 0 is `image` itself), largest first.
// `srgb`: colour texels, averaged in linear light; false: data (Texture::srgb), averaged as
// the bytes are.
std::vector<RgbaImage> mipChain(const RgbaImage& image, bool srgb = true);

}  // namespace celvk
