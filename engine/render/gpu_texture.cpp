// Texture upload through a staging buffer, and sampler creation.
#include "engine/render/gpu_texture.h"

#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/out_of_memory.h"
#include "engine/scene/mipmaps.h"

namespace celvk {
namespace {

VkFilter toVulkan(TextureFilter filter) {
  return filter == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

VkSamplerAddressMode toVulkan(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::ClampToEdge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case TextureWrap::MirroredRepeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case TextureWrap::Repeat:
      break;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

}  // namespace

Texture whiteTexture() {
  Texture texture;
  texture.name = "white";
  texture.image.width = 1;
  texture.image.height = 1;
  texture.image.pixels = {255, 255, 255, 255};
  texture.magFilter = texture.minFilter = TextureFilter::Nearest;
  return texture;
}

namespace {

struct LevelBytes {
  VkExtent2D extent;
  const void* data;
  std::size_t bytes;
};

// Every level through one staging buffer and one submission.
Image uploadLevels(const Context& context, VkFormat format, std::span<const LevelBytes> levels,
                   const std::string& name) {
  const VkExtent2D extent = levels.front().extent;
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (extent.width == 0 || extent.height == 0)
    throw Error("texture '" + name + "' is empty or its pixel data does not match its size");
  if (extent.width > limit || extent.height > limit)
    throw Error("texture '" + name + "' is " + std::to_string(extent.width) + "x" +
                std::to_string(extent.height) + ", larger than the device's " +
                std::to_string(limit) + " pixels per side");
  const auto levelCount = static_cast<uint32_t>(levels.size());
  Image image = createImage(context, extent, format,
                            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                            VK_IMAGE_ASPECT_COLOR_BIT, 1, levelCount);
  std::size_t total = 0;
  for (const LevelBytes& level : levels) total += level.bytes;
  Buffer staging =
      createBuffer(context, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  std::vector<VkBufferImageCopy> regions;
  std::size_t offset = 0;
  for (uint32_t i = 0; i < levelCount; ++i) {
    std::memcpy(static_cast<unsigned char*>(staging.mapped) + offset, levels[i].data,
                levels[i].bytes);
    regions.push_back({.bufferOffset = offset,
                       .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT,
                                            .mipLevel = i,
                                            .layerCount = 1},
                       .imageExtent = {levels[i].extent.width, levels[i].extent.height, 1}});
    offset += levels[i].bytes;
  }
  context.submitAndWait([&](VkCommandBuffer commands) {
    transitionImage(commands, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, image_state::kUndefined,
                    image_state::kTransferDestination, 1, levelCount);
    vkCmdCopyBufferToImage(commands, staging.get(), image.get(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, levelCount, regions.data());
    transitionImage(commands, image.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    image_state::kTransferDestination, image_state::kFragmentShaderRead, 1,
                    levelCount);
  });
  return image;
}

}  // namespace

Image uploadImage(const Context& context, VkExtent2D extent, VkFormat format, const void* data,
                  std::size_t bytes, const std::string& name) {
  const std::array<LevelBytes, 1> level{{{extent, data, bytes}}};
  return uploadLevels(context, format, level, name);
}

Image uploadImage(const Context& context, VkFormat format, std::span<const RgbaImage* const> levels,
                  const std::string& name) {
  std::vector<LevelBytes> bytes;
  for (const RgbaImage* level : levels)
    bytes.push_back({{level->width, level->height}, level->pixels.data(), level->pixels.size()});
  return uploadLevels(context, format, bytes, name);
}

SamplerHandle createSampler(const Context& context, TextureFilter magFilter,
                            TextureFilter minFilter, TextureWrap wrapU, TextureWrap wrapV,
                            TextureMipmap mipmap) {
  const VkSamplerCreateInfo samplerInfo{
      .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
      .magFilter = toVulkan(magFilter),
      .minFilter = toVulkan(minFilter),
      .mipmapMode = mipmap == TextureMipmap::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                    : VK_SAMPLER_MIPMAP_MODE_NEAREST,
      .addressModeU = toVulkan(wrapU),
      .addressModeV = toVulkan(wrapV),
      .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
      .maxLod = mipmap == TextureMipmap::None ? 0.0f : VK_LOD_CLAMP_NONE};
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(context.device(), &samplerInfo, nullptr, &sampler));
  return SamplerHandle(context.device(), sampler);
}

GpuTexture uploadTexture(const Context& context, const Texture& texture) {
  const RgbaImage& image = texture.image;
  if (image.pixels.size() != std::size_t(image.width) * image.height * 4)
    throw Error("texture '" + texture.name +
                "' is empty or its pixel data does not match its size");
  GpuTexture result;
  // Level 0 is the texture's own image; the rest only when the sampler reads them.
  std::vector<RgbaImage> mips;
  std::vector<const RgbaImage*> levels{&image};
  std::size_t bytes = image.pixels.size();
  if (texture.mipmap != TextureMipmap::None) {
    mips = explainOutOfMemory("making the mip levels of texture '" + texture.name + "'",
                              formatBytes(image.pixels.size() / 3) + " for its smaller levels",
                              [&] { return mipChain(image, texture.srgb); });
    for (const RgbaImage& level : mips) {
      levels.push_back(&level);
      bytes += level.pixels.size();
    }
  }
  // The staging buffer and the image: two copies of the pixels on a CPU device (lavapipe).
  result.image = explainOutOfMemory(
      "uploading texture '" + texture.name + "' (" + std::to_string(image.width) + "x" +
          std::to_string(image.height) + ")",
      formatBytes(2 * bytes) + " for its staging and device copies", [&] {
        return uploadImage(context,
                           texture.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                           levels, texture.name);
      });
  result.sampler = createSampler(context, texture.magFilter, texture.minFilter, texture.wrapU,
                                 texture.wrapV, texture.mipmap);
  return result;
}

}  // namespace celvk
