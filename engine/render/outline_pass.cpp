// Pipelines, descriptor set and recording of the outline pass (shaders/outline.frag).
#include "engine/render/outline_pass.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/descriptors.h"
#include "engine/core/shader_module.h"
#include "engine/render/gpu_layout.h"
#include "engine/render/graphics_pipeline.h"

namespace celvk {

OutlinePipelines::OutlinePipelines(const Context& context,
                                   const std::filesystem::path& shaderDirectory,
                                   VkFormat colorFormat) {
  VkDevice device = context.device();
  setLayout_ = createSamplerSetLayout(device, 0, VK_SHADER_STAGE_FRAGMENT_BIT);
  const VkDescriptorSetLayout setLayout = setLayout_.get();

  const VkPushConstantRange pushRange{.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT,
                                      .offset = 0,
                                      .size = sizeof(gpu::OutlineConstants)};
  layout_ = createPipelineLayout(device, {&setLayout, 1}, pushRange);

  const ShaderModuleHandle vertexModule =
      createShaderModule(device, shaderDirectory / "fullscreen.vert.spv");
  const ShaderModuleHandle fragmentModule =
      createShaderModule(device, shaderDirectory / "outline.frag.spv");
  // A full-screen triangle over the colour target: no vertex streams, no depth, no culling.
  GraphicsPipelineDescription description{.vertexShader = vertexModule.get(),
                                          .fragmentShader = fragmentModule.get(),
                                          .colorFormats = {&colorFormat, 1},
                                          .layout = layout_.get(),
                                          .cache = context.pipelineCache()};
  // Overlay: the line colour over the image by the edge's alpha.
  description.blend = {&kOverKeepingAlpha, 1};
  overlay_ = createGraphicsPipeline(device, description);
  description.blend = {};
  mask_ = createGraphicsPipeline(device, description);
}

std::array<PipelineHandle, 2> OutlinePipelines::replacePipelines(OutlinePipelines&& rebuilt) {
  std::array<PipelineHandle, 2> old{std::move(overlay_), std::move(mask_)};
  overlay_ = std::move(rebuilt.overlay_);
  mask_ = std::move(rebuilt.mask_);
  return old;
}

OutlineInput::OutlineInput(const Context& context, const OutlinePipelines& pipelines,
                           VkImageView normalDepth) {
  VkDevice device = context.device();
  // Nearest, clamped: the edge detector reads whole texels with texelFetch.
  const VkSamplerCreateInfo samplerInfo{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                        .magFilter = VK_FILTER_NEAREST,
                                        .minFilter = VK_FILTER_NEAREST,
                                        .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                        .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                        .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(device, &samplerInfo, nullptr, &sampler));
  sampler_ = SamplerHandle(device, sampler);

  SamplerSet samplerSet = createSamplerSet(device, pipelines.setLayout());
  pool_ = std::move(samplerSet.pool);
  set_ = samplerSet.set;
  writeSamplerSet(device, set_, 0, sampler, normalDepth);
}

std::int32_t outlineMargin(const OutlineSettings& settings) {
  return std::int32_t(std::ceil(std::clamp(settings.widthPixels, 1.0f, kMaxOutlineWidth))) + 1;
}

void OutlineInput::record(VkCommandBuffer commands, const OutlinePipelines& pipelines,
                          VkImageView target, VkExtent2D extent, std::span<const PixelRect> regions,
                          const OutlineSettings& settings) const {
  const float width = std::clamp(settings.widthPixels, 1.0f, kMaxOutlineWidth);
  const VkRenderingAttachmentInfo colorAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = target,
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = settings.maskOnly ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
      .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 1.0f}}}};  // the mask's "no edge"
  const VkRenderingInfo renderingInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                      .renderArea = {{0, 0}, extent},
                                      .layerCount = 1,
                                      .colorAttachmentCount = 1,
                                      .pColorAttachments = &colorAttachment};
  vkCmdBeginRendering(commands, &renderingInfo);
  if (regions.empty()) {  // nothing on screen: no line anywhere
    vkCmdEndRendering(commands);
    return;
  }
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    settings.maskOnly ? pipelines.mask() : pipelines.overlay());
  const VkViewport viewport{
      .width = float(extent.width), .height = float(extent.height), .maxDepth = 1.0f};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 0, 1,
                          &set_, 0, nullptr);
  const gpu::OutlineConstants constants{
      .color = glm::vec4(settings.color, 1.0f),
      .params = glm::vec4(width, settings.depthThreshold, settings.normalThreshold,
                          settings.grazingCorrection),
      .mode = glm::uvec4(settings.maskOnly ? OUTLINE_MODE_MASK : OUTLINE_MODE_OVERLAY, 0, 0, 0)};
  vkCmdPushConstants(commands, pipelines.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(constants), &constants);
  // The same full-screen triangle per region: the scissor alone decides what is shaded, and
  // the regions are disjoint, so no pixel is shaded twice.
  for (const PixelRect& region : regions) {
    const int32_t x0 = std::max(region.x0, 0), y0 = std::max(region.y0, 0);
    const int32_t x1 = std::min(region.x1, int32_t(extent.width));
    const int32_t y1 = std::min(region.y1, int32_t(extent.height));
    if (x0 >= x1 || y0 >= y1) continue;
    const VkRect2D scissor{{x0, y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
    vkCmdSetScissor(commands, 0, 1, &scissor);
    vkCmdDraw(commands, 3, 1, 0, 0);
  }
  vkCmdEndRendering(commands);
}

}  // namespace celvk
