// The Vulkan create-info chain of a GraphicsPipelineDescription.
#include "engine/render/graphics_pipeline.h"

#include <array>
#include <cassert>
#include <vector>

#include "engine/core/check.h"

namespace celvk {

PipelineHandle createGraphicsPipeline(VkDevice device,
                                      const GraphicsPipelineDescription& description) {
  assert(description.blend.empty() || description.blend.size() == description.colorFormats.size());
  const std::array<VkPipelineShaderStageCreateInfo, 2> stages{{
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
       .stage = VK_SHADER_STAGE_VERTEX_BIT,
       .module = description.vertexShader,
       .pName = "main",
       .pSpecializationInfo = description.specialization},
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
       .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
       .module = description.fragmentShader,
       .pName = "main",
       .pSpecializationInfo = description.specialization},
  }};
  const VkPipelineVertexInputStateCreateInfo vertexInput{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
      .vertexBindingDescriptionCount = uint32_t(description.vertexBindings.size()),
      .pVertexBindingDescriptions = description.vertexBindings.data(),
      .vertexAttributeDescriptionCount = uint32_t(description.vertexAttributes.size()),
      .pVertexAttributeDescriptions = description.vertexAttributes.data()};
  const VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
      .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
  const VkPipelineViewportStateCreateInfo viewport{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
      .viewportCount = 1,
      .scissorCount = 1};
  const VkPipelineRasterizationStateCreateInfo rasterization{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
      .polygonMode = description.polygonMode,
      .cullMode = description.cullMode,
      .frontFace = description.frontFace,
      .depthBiasEnable = description.dynamicDepthBias ? VK_TRUE : VK_FALSE,
      .lineWidth = 1.0f};
  // One sample: every pixel is the background or exactly one fragment's value, which is
  // what makes the cel output's colour set exactly predictable.
  const VkPipelineMultisampleStateCreateInfo multisample{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
      .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
  const VkPipelineDepthStencilStateCreateInfo depthStencil{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      .depthTestEnable = description.depthTest ? VK_TRUE : VK_FALSE,
      .depthWriteEnable = description.depthWrite ? VK_TRUE : VK_FALSE,
      .depthCompareOp = description.depthTest ? description.depthCompare : VK_COMPARE_OP_NEVER};
  std::vector<VkPipelineColorBlendAttachmentState> blend(description.blend.begin(),
                                                         description.blend.end());
  if (blend.empty()) blend.assign(description.colorFormats.size(), kNoBlend);
  const VkPipelineColorBlendStateCreateInfo colorBlend{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
      .attachmentCount = uint32_t(blend.size()),
      .pAttachments = blend.data()};
  // Viewport and scissor always; cull mode and front face with dynamicCulling; depth bias
  // with dynamicDepthBias.
  std::vector<VkDynamicState> dynamicStates{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  if (description.dynamicCulling)
    dynamicStates.insert(dynamicStates.end(),
                         {VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE});
  if (description.dynamicDepthBias) dynamicStates.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
  const VkPipelineDynamicStateCreateInfo dynamicState{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
      .dynamicStateCount = uint32_t(dynamicStates.size()),
      .pDynamicStates = dynamicStates.data()};
  const VkPipelineRenderingCreateInfo renderingInfo{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
      .colorAttachmentCount = uint32_t(description.colorFormats.size()),
      .pColorAttachmentFormats = description.colorFormats.data(),
      .depthAttachmentFormat = description.depthFormat};
  const VkGraphicsPipelineCreateInfo pipelineInfo{
      .sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
      .pNext = &renderingInfo,
      .stageCount = description.fragmentShader ? 2u : 1u,
      .pStages = stages.data(),
      .pVertexInputState = &vertexInput,
      .pInputAssemblyState = &inputAssembly,
      .pViewportState = &viewport,
      .pRasterizationState = &rasterization,
      .pMultisampleState = &multisample,
      .pDepthStencilState = &depthStencil,
      .pColorBlendState = &colorBlend,
      .pDynamicState = &dynamicState,
      .layout = description.layout};
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(
      vkCreateGraphicsPipelines(device, description.cache, 1, &pipelineInfo, nullptr, &pipeline));
  return PipelineHandle(device, pipeline);
}

PipelineLayoutHandle createPipelineLayout(VkDevice device,
                                          std::span<const VkDescriptorSetLayout> setLayouts,
                                          const VkPushConstantRange& pushRange) {
  const VkPipelineLayoutCreateInfo layoutInfo{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
      .setLayoutCount = uint32_t(setLayouts.size()),
      .pSetLayouts = setLayouts.data(),
      .pushConstantRangeCount = 1,
      .pPushConstantRanges = &pushRange};
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  return PipelineLayoutHandle(device, layout);
}

}  // namespace celvk
