// The pool, allocation and write of a one-sampler descriptor set.
#include "engine/core/descriptors.h"

#include "engine/core/check.h"

namespace celvk {

DescriptorSetLayoutHandle createSamplerSetLayout(VkDevice device, uint32_t binding,
                                                 VkShaderStageFlags stages) {
  const VkDescriptorSetLayoutBinding sampler{
      .binding = binding,
      .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
      .descriptorCount = 1,
      .stageFlags = stages};
  const VkDescriptorSetLayoutCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
      .bindingCount = 1,
      .pBindings = &sampler};
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return DescriptorSetLayoutHandle(device, layout);
}

SamplerSet createSamplerSet(VkDevice device, VkDescriptorSetLayout layout) {
  SamplerSet result;
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  const VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                            .maxSets = 1,
                                            .poolSizeCount = 1,
                                            .pPoolSizes = &poolSize};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  result.pool = DescriptorPoolHandle(device, pool);
  const VkDescriptorSetAllocateInfo allocateInfo{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
      .descriptorPool = pool,
      .descriptorSetCount = 1,
      .pSetLayouts = &layout};
  VK_CHECK(vkAllocateDescriptorSets(device, &allocateInfo, &result.set));
  return result;
}

void writeSamplerSet(VkDevice device, VkDescriptorSet set, uint32_t binding, VkSampler sampler,
                     VkImageView view) {
  const VkDescriptorImageInfo imageInfo{.sampler = sampler,
                                        .imageView = view,
                                        .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                   .dstSet = set,
                                   .dstBinding = binding,
                                   .descriptorCount = 1,
                                   .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                   .pImageInfo = &imageInfo};
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace celvk
