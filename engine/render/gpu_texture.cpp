// Texture upload through a staging buffer, and sampler creation.
#include "render/gpu_texture.h"

#include <cstring>
#include <string>

#include "core/barriers.h"
#include "core/check.h"
#include "core/context.h"
#include "core/out_of_memory.h"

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

Image uploadImage(const Context& context, VkExtent2D extent, VkFormat format, const void* data,
                  std::size_t bytes, const std::string& name) {
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (extent.width == 0 || extent.height == 0)
    throw Error("texture '" + name + "' is empty or its pixel data does not match its size");
  if (extent.width > limit || extent.height > limit)
    throw Error("texture '" + name + "' is " + std::to_string(extent.width) + "x" +
                std::to_string(extent.height) + ", larger than the device's " +
                std::to_string(limit) + " pixels per side");
  Image image = createImage(context, extent, format,
                            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                            VK_IMAGE_ASPECT_COLOR_BIT);
  Buffer staging =
      createBuffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  std::memcpy(staging.mapped, data, bytes);
  context.submitAndWait([&](VkCommandBuffer commands) {
    transitionImage(commands, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, image_state::kUndefined,
                    image_state::kTransferDestination);
    const VkBufferImageCopy region{
        .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1},
        .imageExtent = {extent.width, extent.height, 1}};
    vkCmdCopyBufferToImage(commands, staging.get(), image.get(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    transitionImage(commands, image.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    image_state::kTransferDestination, image_state::kFragmentShaderRead);
  });
  return image;
}

SamplerHandle createSampler(const Context& context, TextureFilter magFilter,
                            TextureFilter minFilter, TextureWrap wrapU, TextureWrap wrapV) {
  const VkSamplerCreateInfo samplerInfo{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                        .magFilter = toVulkan(magFilter),
                                        .minFilter = toVulkan(minFilter),
                                        .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                        .addressModeU = toVulkan(wrapU),
                                        .addressModeV = toVulkan(wrapV),
                                        .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                        .maxLod = 0.0f};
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
  // The staging buffer and the image: two copies of the pixels on a CPU device (lavapipe).
  result.image = explainOutOfMemory(
      "uploading texture '" + texture.name + "' (" + std::to_string(image.width) + "x" +
          std::to_string(image.height) + ")",
      formatBytes(2 * image.pixels.size()) + " for its staging and device copies", [&] {
        return uploadImage(context, {image.width, image.height}, VK_FORMAT_R8G8B8A8_SRGB,
                           image.pixels.data(), image.pixels.size(), texture.name);
      });
  result.sampler =
      createSampler(context, texture.magFilter, texture.minFilter, texture.wrapU, texture.wrapV);
  return result;
}

}  // namespace celvk
