// Upload of the ramp (float texels as they are) and the X-Toon map (rounded to bytes).
#include "engine/render/toon_textures.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace celvk {

ToonTextures uploadToonTextures(const Context& context, const Scene& scene) {
  const ToonLookup ramp = scene.toonRamp.empty() ? defaultRamp() : scene.toonRamp;
  const ToonLookup xtoon = scene.xtoonMap.empty() ? defaultXToon() : scene.xtoonMap;
  ToonTextures textures;
  textures.ramp.image =
      uploadImage(context, {ramp.width, ramp.height}, VK_FORMAT_R32G32B32A32_SFLOAT,
                  ramp.texels.data(), ramp.texels.size() * sizeof(glm::vec4), "toon ramp");
  textures.ramp.sampler = createSampler(context, TextureFilter::Nearest, TextureFilter::Nearest,
                                        TextureWrap::ClampToEdge, TextureWrap::ClampToEdge);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(xtoon.texels.size() * 4);
  for (const glm::vec4& texel : xtoon.texels)
    for (int c = 0; c < 4; ++c)
      bytes.push_back(std::uint8_t(std::clamp(texel[c], 0.0f, 1.0f) * 255.0f + 0.5f));
  textures.xtoon.image = uploadImage(context, {xtoon.width, xtoon.height}, VK_FORMAT_R8G8B8A8_UNORM,
                                     bytes.data(), bytes.size(), "X-Toon map");
  textures.xtoon.sampler = createSampler(context, TextureFilter::Linear, TextureFilter::Linear,
                                         TextureWrap::ClampToEdge, TextureWrap::ClampToEdge);
  return textures;
}

}  // namespace celvk
