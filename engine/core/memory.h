// Buffers and images with their memory: celvk's small allocator. Debian 12 packages no
// Vulkan Memory Allocator, and celvk makes tens of resources, not thousands, so each one
// gets its own dedicated vkAllocateMemory from an explicitly chosen memory type.
// The decision this file makes is which memory type serves which use.
#pragma once

#include <cstddef>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "engine/core/handle.h"

namespace celvk {

class Context;

enum class MemoryUse {
  GpuOnly,   // device local; filled by staging copies or rendering
  Upload,    // host visible and coherent, persistently mapped: staging and per-frame UBOs
  Readback,  // host visible, cached where possible, persistently mapped: GPU -> CPU copies
};

// Index of the first memory type in `typeBits` with all of `required`, preferring one that
// also has `preferred`. Throws celvk::Error when none has `required`.
uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t typeBits,
                          VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred);

struct Buffer {
  // Memory before buffer: the buffer is destroyed first, then its memory freed.
  MemoryHandle memory;
  BufferHandle buffer;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // non-null for Upload and Readback buffers

  VkBuffer get() const { return buffer.get(); }
};

Buffer createBuffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryUse use);

// `value` rounded up to a multiple of `alignment` (a device's offset alignment, > 0).
constexpr VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

// A GPU-only buffer filled with `bytes` through a staging buffer; waits for the copy.
Buffer createBufferWithData(const Context& context, const void* bytes, VkDeviceSize size,
                            VkBufferUsageFlags usage);

struct Image {
  MemoryHandle memory;
  ImageHandle image;
  ImageViewHandle view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  VkImageAspectFlags aspect = 0;

  VkImage get() const { return image.get(); }
};

// A 2D, single-sample, single-mip image of `layers` layers with a view of the whole image
// (a 2D view for one layer, else a 2D array view).
// `levels`: mip levels (the view covers all of them).
Image createImage(const Context& context, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t layers = 1,
                  uint32_t levels = 1);

}  // namespace celvk
