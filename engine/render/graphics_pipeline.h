// One description of a graphics pipeline for dynamic rendering, with celvk's defaults, and
// the one function that creates it. Every pass draws triangle lists with one viewport and
// scissor set per frame, one sample and no blending unless it says otherwise; a pass states
// only what it changes (its shaders, vertex streams, culling, depth, attachments, blending).
#pragma once

#include <span>

#include "core/handle.h"

namespace celvk {

struct GraphicsPipelineDescription {
  VkShaderModule vertexShader = VK_NULL_HANDLE;
  VkShaderModule fragmentShader = VK_NULL_HANDLE;
  const VkSpecializationInfo* specialization = nullptr;  // the same for both stages
  // Empty for a full-screen pass, whose vertex shader makes its own triangle.
  std::span<const VkVertexInputBindingDescription> vertexBindings;
  std::span<const VkVertexInputAttributeDescription> vertexAttributes;
  VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  // Cull mode and front face set per draw (vkCmdSetCullMode, vkCmdSetFrontFace): the
  // paper's winding toggle and the hull's front-face culling need no pipelines of their own.
  bool dynamicCulling = false;
  bool depthTest = false;
  bool depthWrite = false;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  std::span<const VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  // One per colour attachment; empty: no blending, every channel written, for all of them.
  std::span<const VkPipelineColorBlendAttachmentState> blend;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipelineCache cache = VK_NULL_HANDLE;
};

// Every channel written, no blending: what an attachment gets when `blend` is empty.
inline constexpr VkPipelineColorBlendAttachmentState kNoBlend{
    .blendEnable = VK_FALSE,
    .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                      VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};

PipelineHandle createGraphicsPipeline(VkDevice device,
                                      const GraphicsPipelineDescription& description);

}  // namespace celvk
