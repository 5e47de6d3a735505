// Memory-type choice and dedicated allocations for buffers and images.
#include "engine/core/memory.h"

#include <cstring>
#include <string>

#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/out_of_memory.h"

namespace celvk {
namespace {

struct MemoryFlags {
  VkMemoryPropertyFlags required;
  VkMemoryPropertyFlags preferred;
};

MemoryFlags flagsFor(MemoryUse use) {
  switch (use) {
    case MemoryUse::GpuOnly:
      return {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0};
    case MemoryUse::Upload:
      // Coherent so that writes need no flush; device local too where the device has a
      // host-visible VRAM window (on lavapipe every type is both).
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
    case MemoryUse::Readback:
      // Cached makes CPU reads of the image fast; coherent saves an invalidate.
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
  }
  return {0, 0};
}

MemoryHandle allocate(const Context& context, const VkMemoryRequirements& requirements,
                      MemoryUse use) {
  const MemoryFlags flags = flagsFor(use);
  const VkMemoryAllocateInfo allocateInfo{
      .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
      .allocationSize = requirements.size,
      .memoryTypeIndex = chooseMemoryType(context.memoryProperties(), requirements.memoryTypeBits,
                                          flags.required, flags.preferred)};
  VkDeviceMemory memory = VK_NULL_HANDLE;
  if (VkResult result = vkAllocateMemory(context.device(), &allocateInfo, nullptr, &memory);
      result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw OutOfMemoryError("allocating " + formatBytes(requirements.size) +
                           " of device memory: out of memory (" + resultName(result) + ")");
  else
    VK_CHECK(result);
  return MemoryHandle(context.device(), memory, requirements.size);
}

}  // namespace

uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t typeBits,
                          VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
  const VkMemoryPropertyFlags wanted = required | preferred;
  for (VkMemoryPropertyFlags mask : {wanted, required}) {
    for (uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
      if ((typeBits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & mask) == mask)
        return i;
    }
  }
  throw Error("no Vulkan memory type has the properties 0x" + std::to_string(required) +
              " for this resource");
}

Buffer createBuffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryUse use) {
  Buffer result;
  result.size = size;
  const VkBufferCreateInfo bufferInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                      .size = size,
                                      .usage = usage,
                                      .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(context.device(), &bufferInfo, nullptr, &buffer));
  BufferHandle bufferOwner(context.device(), buffer);

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(context.device(), buffer, &requirements);
  result.memory = allocate(context, requirements, use);
  result.buffer = std::move(bufferOwner);
  VK_CHECK(vkBindBufferMemory(context.device(), buffer, result.memory.get(), 0));
  if (use != MemoryUse::GpuOnly)
    VK_CHECK(
        vkMapMemory(context.device(), result.memory.get(), 0, VK_WHOLE_SIZE, 0, &result.mapped));
  return result;
}

Buffer createBufferWithData(const Context& context, const void* bytes, VkDeviceSize size,
                            VkBufferUsageFlags usage) {
  Buffer staging = createBuffer(context, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  std::memcpy(staging.mapped, bytes, size);
  Buffer target =
      createBuffer(context, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::GpuOnly);
  // The fence wait in submitAndWait makes the copy visible to every later submission.
  context.submitAndWait([&](VkCommandBuffer commands) {
    const VkBufferCopy region{.size = size};
    vkCmdCopyBuffer(commands, staging.get(), target.get(), 1, &region);
  });
  return target;
}

Image createImage(const Context& context, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t layers,
                  uint32_t levels) {
  Image result;
  result.format = format;
  result.extent = extent;
  result.aspect = aspect;
  const VkImageCreateInfo imageInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                                    .imageType = VK_IMAGE_TYPE_2D,
                                    .format = format,
                                    .extent = {extent.width, extent.height, 1},
                                    .mipLevels = levels,
                                    .arrayLayers = layers,
                                    .samples = VK_SAMPLE_COUNT_1_BIT,
                                    .tiling = VK_IMAGE_TILING_OPTIMAL,
                                    .usage = usage,
                                    .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                    .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(context.device(), &imageInfo, nullptr, &image));
  ImageHandle imageOwner(context.device(), image);

  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(context.device(), image, &requirements);
  result.memory = allocate(context, requirements, MemoryUse::GpuOnly);
  result.image = std::move(imageOwner);
  VK_CHECK(vkBindImageMemory(context.device(), image, result.memory.get(), 0));

  const VkImageViewCreateInfo viewInfo{
      .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
      .image = image,
      .viewType = layers == 1 ? VK_IMAGE_VIEW_TYPE_2D : VK_IMAGE_VIEW_TYPE_2D_ARRAY,
      .format = format,
      .subresourceRange = {.aspectMask = aspect, .levelCount = levels, .layerCount = layers}};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(context.device(), &viewInfo, nullptr, &view));
  result.view = ImageViewHandle(context.device(), view);
  return result;
}

}  // namespace celvk
