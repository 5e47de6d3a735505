// Texture upload through a staging buffer, and sampler creation.
#include "render/gpu_texture.h"

#include <cstring>
#include <string>

#include "core/barriers.h"
#include "core/check.h"
#include "core/context.h"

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

GpuTexture uploadTexture(const Context& context, const Texture& texture) {
  const RgbaImage& image = texture.image;
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (image.width == 0 || image.height == 0 ||
      image.pixels.size() != std::size_t(image.width) * image.height * 4)
    throw Error("texture '" + texture.name +
                "' is empty or its pixel data does not match its size");
  if (image.width > limit || image.height > limit)
    throw Error("texture '" + texture.name + "' is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + ", larger than the device's " +
                std::to_string(limit) + " pixels per side");

  GpuTexture result;
  result.image = createImage(context, {image.width, image.height}, VK_FORMAT_R8G8B8A8_SRGB,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT);
  Buffer staging = createBuffer(context, image.pixels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                MemoryUse::Upload);
  std::memcpy(staging.mapped, image.pixels.data(), image.pixels.size());
  context.submitAndWait([&](VkCommandBuffer commands) {
    transitionImage(commands, result.image.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    image_state::kUndefined, image_state::kTransferDestination);
    const VkBufferImageCopy region{
        .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1},
        .imageExtent = {image.width, image.height, 1}};
    vkCmdCopyBufferToImage(commands, staging.get(), result.image.get(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    transitionImage(commands, result.image.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    image_state::kTransferDestination, image_state::kFragmentShaderRead);
  });

  const VkSamplerCreateInfo samplerInfo{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                        .magFilter = toVulkan(texture.magFilter),
                                        .minFilter = toVulkan(texture.minFilter),
                                        .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                        .addressModeU = toVulkan(texture.wrapU),
                                        .addressModeV = toVulkan(texture.wrapV),
                                        .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                        .maxLod = 0.0f};
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(context.device(), &samplerInfo, nullptr, &sampler));
  result.sampler = SamplerHandle(context.device(), sampler);
  return result;
}

}  // namespace celvk
