// Synchronization2 barriers, the one place layouts and hazards are spelled out (rule 5).
// Callers name both sides of each dependency: stage and access before, stage and access
// after. Layouts change at pass boundaries only.
#pragma once

#include <vulkan/vulkan.h>

namespace celvk {

struct ImageState {
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
  VkImageLayout layout;
};

// Common states of celvk's images, named after what the next or previous pass does.
namespace image_state {
inline constexpr ImageState kUndefined{VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, 0,
                                       VK_IMAGE_LAYOUT_UNDEFINED};
inline constexpr ImageState kColorAttachment{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                             VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                             VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
inline constexpr ImageState kDepthAttachment{
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};
inline constexpr ImageState kTransferSource{
    VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
inline constexpr ImageState kTransferDestination{VK_PIPELINE_STAGE_2_COPY_BIT,
                                                 VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
// Sampled by the vertex and fragment stages (the shadow maps: gouraud looks up per vertex).
inline constexpr ImageState kShaderRead{
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
inline constexpr ImageState kFragmentShaderRead{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}  // namespace image_state

// Transition the whole image (one mip, `layers` layers) from `before` to `after`.
// Every one of `layers` array layers and `levels` mip levels.
void transitionImage(VkCommandBuffer commands, VkImage image, VkImageAspectFlags aspect,
                     const ImageState& before, const ImageState& after, uint32_t layers = 1,
                     uint32_t levels = 1);

// Make transfer writes to `buffer` visible to host reads after the submission's fence.
void transferWriteToHostRead(VkCommandBuffer commands, VkBuffer buffer);

// Order a transfer write to `buffer` after earlier transfer writes to it (write after
// write: a readback buffer that every frame in flight copies into).
void transferWriteAfterTransferWrite(VkCommandBuffer commands, VkBuffer buffer);

// A global memory dependency: `before`'s accesses happen before, and are visible to,
// `after`'s (the skin pre-pass: its buffers are many and all handled alike).
void memoryDependency(VkCommandBuffer commands, VkPipelineStageFlags2 beforeStage,
                      VkAccessFlags2 beforeAccess, VkPipelineStageFlags2 afterStage,
                      VkAccessFlags2 afterAccess);

}  // namespace celvk
