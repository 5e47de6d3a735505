// One description of a graphics pipeline for dynamic rendering, with celvk's defaults, and
// the one function that creates it. Every pass draws triangle lists with one viewport and
// scissor set per frame, one sample and no blending unless it says otherwise; a pass states
// only what it changes (its shaders, vertex streams, culling, depth, attachments, blending).
#pragma once

#include <span>

#include "engine/core/handle.h"
#include "engine/render/gpu_layout.h"

namespace celvk {

struct GraphicsPipelineDescription {
  VkShaderModule vertexShader = VK_NULL_HANDLE;
  VkShaderModule fragmentShader = VK_NULL_HANDLE;        // none: a depth-only pass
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
  // Depth bias set per pass (vkCmdSetDepthBias): the shadow pass's slope-scaled bias.
  bool dynamicDepthBias = false;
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

// "Over": the colour drawn over the target by its alpha, the target's alpha kept (the
// Sobel outline's lines, celvk-demo's overlay).
inline constexpr VkPipelineColorBlendAttachmentState kOverKeepingAlpha{
    .blendEnable = VK_TRUE,
    .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
    .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
    .colorBlendOp = VK_BLEND_OP_ADD,
    .srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO,
    .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
    .alphaBlendOp = VK_BLEND_OP_ADD,
    .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                      VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};

// The mesh vertex stream (gpu::Vertex in binding 0), one attribute per shader location:
// written once for every pass that reads meshes.
constexpr VkVertexInputBindingDescription kMeshVertexBinding{
    .binding = 0, .stride = sizeof(gpu::Vertex), .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};
constexpr VkVertexInputAttributeDescription meshVertexAttribute(uint32_t location) {
  switch (location) {
    case LOCATION_NORMAL:
      return {location, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, normal)};
    case LOCATION_TEXCOORD:  // both sets, texcoord and texcoord1, as one vec4
      return {location, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::Vertex, texcoord)};
    case LOCATION_COLOR:  // packed RGBA8, red in the low byte: R8G8B8A8_UNORM's memory order
      return {location, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(gpu::Vertex, color)};
    case LOCATION_MATERIAL:
      return {location, 0, VK_FORMAT_R32_UINT, offsetof(gpu::Vertex, material)};
    default:  // LOCATION_POSITION
      return {location, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, position)};
  }
}

PipelineHandle createGraphicsPipeline(VkDevice device,
                                      const GraphicsPipelineDescription& description);

// A pipeline layout: the descriptor sets in set-number order and the pass's one range of
// push constants.
PipelineLayoutHandle createPipelineLayout(VkDevice device,
                                          std::span<const VkDescriptorSetLayout> setLayouts,
                                          const VkPushConstantRange& pushRange);

}  // namespace celvk
