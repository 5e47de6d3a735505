// Fills VkDependencyInfo for the transitions celvk's passes need.
#include "engine/core/barriers.h"

namespace celvk {

void transitionImage(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect,
                     const ImageState& before, const ImageState& after, uint32_t layers,
                     uint32_t levels) {
  const VkImageMemoryBarrier2 barrier{
      .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
      .srcStageMask = before.stage,
      .srcAccessMask = before.access,
      .dstStageMask = after.stage,
      .dstAccessMask = after.access,
      .oldLayout = before.layout,
      .newLayout = after.layout,
      .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
      .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
      .image = image,
      .subresourceRange = {.aspectMask = aspect, .levelCount = levels, .layerCount = layers}};
  const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                    .imageMemoryBarrierCount = 1,
                                    .pImageMemoryBarriers = &barrier};
  vkCmdPipelineBarrier2(commands, &dependency);
}

namespace {

// A dependency on the whole of `buffer` after transfer writes.
void afterTransferWrite(VkCommandBuffer commands, VkBuffer buffer, VkPipelineStageFlags2 dstStage,
                        VkAccessFlags2 dstAccess) {
  const VkBufferMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                       .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                       .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                       .dstStageMask = dstStage,
                                       .dstAccessMask = dstAccess,
                                       .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                       .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                       .buffer = buffer,
                                       .size = VK_WHOLE_SIZE};
  const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                    .bufferMemoryBarrierCount = 1,
                                    .pBufferMemoryBarriers = &barrier};
  vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace

void transferWriteToHostRead(VkCommandBuffer commands, VkBuffer buffer) {
  afterTransferWrite(commands, buffer, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void transferWriteAfterTransferWrite(VkCommandBuffer commands, VkBuffer buffer) {
  afterTransferWrite(commands, buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

void memoryDependency(VkCommandBuffer commands, VkPipelineStageFlags2 beforeStage,
                      VkAccessFlags2 beforeAccess, VkPipelineStageFlags2 afterStage,
                      VkAccessFlags2 afterAccess) {
  const VkMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                 .srcStageMask = beforeStage,
                                 .srcAccessMask = beforeAccess,
                                 .dstStageMask = afterStage,
                                 .dstAccessMask = afterAccess};
  const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                    .memoryBarrierCount = 1,
                                    .pMemoryBarriers = &barrier};
  vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace celvk
