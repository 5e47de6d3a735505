// Descriptor sets of one combined image sampler (the Sobel outline's normal-depth input, the
// shadow maps): a pool sized for exactly that set, and the write of its one binding.
#pragma once

#include <cstdint>

#include "engine/core/handle.h"

namespace celvk {

struct SamplerSet {
  DescriptorPoolHandle pool;
  VkDescriptorSet set = VK_NULL_HANDLE;  // owned by pool
};

// A set layout of one combined image sampler at `binding`, read by `stages`.
DescriptorSetLayoutHandle createSamplerSetLayout(VkDevice device, uint32_t binding,
                                                 VkShaderStageFlags stages);

// A pool with room for one set of `layout` holding one combined image sampler, and the set.
SamplerSet createSamplerSet(VkDevice device, VkDescriptorSetLayout layout);

// Points `binding` of `set` at `view` (in SHADER_READ_ONLY_OPTIMAL) through `sampler`; the
// set must not be in use by a pending command buffer.
void writeSamplerSet(VkDevice device, VkDescriptorSet set, uint32_t binding, VkSampler sampler,
                     VkImageView view);

}  // namespace celvk
