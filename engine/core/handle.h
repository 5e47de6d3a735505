// Move-only owners for Vulkan handles (house rule 2): each object has exactly one owner,
// and an owner destroys its handle when it dies. Declare owners in creation order so that
// reverse destruction is right by construction; the C API keeps that order visible.
// Every owner holding a handle is counted in core/live_objects.h (leak checks).
#pragma once

#include <cstdint>
#include <utility>

#include <vulkan/vulkan.h>

#include "engine/core/live_objects.h"

namespace celvk {

// Owns one handle created from a VkDevice; Destroy is the matching vkDestroy*/vkFree*.
template <typename T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
class DeviceHandle {
 public:
  DeviceHandle() = default;
  DeviceHandle(VkDevice device, T handle) : device_(device), handle_(handle) {
    if (handle_ != VK_NULL_HANDLE) live_objects::handles.fetch_add(1, std::memory_order_relaxed);
  }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  DeviceHandle(DeviceHandle&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~DeviceHandle() { reset(); }

  void reset() {
    if (handle_ != VK_NULL_HANDLE) {
      Destroy(device_, handle_, nullptr);
      live_objects::handles.fetch_sub(1, std::memory_order_relaxed);
    }
    handle_ = VK_NULL_HANDLE;
  }
  T get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using BufferHandle = DeviceHandle<VkBuffer, vkDestroyBuffer>;
using ImageHandle = DeviceHandle<VkImage, vkDestroyImage>;
using ImageViewHandle = DeviceHandle<VkImageView, vkDestroyImageView>;
using FenceHandle = DeviceHandle<VkFence, vkDestroyFence>;
using SemaphoreHandle = DeviceHandle<VkSemaphore, vkDestroySemaphore>;
using CommandPoolHandle = DeviceHandle<VkCommandPool, vkDestroyCommandPool>;
using DescriptorPoolHandle = DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool>;
using DescriptorSetLayoutHandle = DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using PipelineLayoutHandle = DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout>;
using PipelineHandle = DeviceHandle<VkPipeline, vkDestroyPipeline>;
using PipelineCacheHandle = DeviceHandle<VkPipelineCache, vkDestroyPipelineCache>;
using ShaderModuleHandle = DeviceHandle<VkShaderModule, vkDestroyShaderModule>;
using QueryPoolHandle = DeviceHandle<VkQueryPool, vkDestroyQueryPool>;
using SamplerHandle = DeviceHandle<VkSampler, vkDestroySampler>;

// Device memory with its size, so that core/live_objects.h can count live bytes as well.
class MemoryHandle {
 public:
  MemoryHandle() = default;
  MemoryHandle(VkDevice device, VkDeviceMemory memory, VkDeviceSize size)
      : memory_(device, memory), size_(memory != VK_NULL_HANDLE ? size : 0) {
    if (memory_) countAllocation(1, static_cast<std::int64_t>(size_));
  }
  MemoryHandle(MemoryHandle&& other) noexcept
      : memory_(std::move(other.memory_)), size_(std::exchange(other.size_, 0)) {}
  MemoryHandle& operator=(MemoryHandle&& other) noexcept {
    if (this != &other) {
      reset();
      memory_ = std::move(other.memory_);
      size_ = std::exchange(other.size_, 0);
    }
    return *this;
  }
  ~MemoryHandle() { reset(); }

  void reset() {
    if (memory_) countAllocation(-1, -static_cast<std::int64_t>(size_));
    memory_.reset();
    size_ = 0;
  }
  VkDeviceMemory get() const { return memory_.get(); }
  explicit operator bool() const { return static_cast<bool>(memory_); }

 private:
  static void countAllocation(std::int64_t count, std::int64_t bytes) {
    live_objects::allocations.fetch_add(count, std::memory_order_relaxed);
    live_objects::allocatedBytes.fetch_add(bytes, std::memory_order_relaxed);
  }

  DeviceHandle<VkDeviceMemory, vkFreeMemory> memory_;
  VkDeviceSize size_ = 0;
};

}  // namespace celvk
