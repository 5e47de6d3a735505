// The shadow maps' image, views and set, and the recording of the depth-only layers.
#include "engine/render/shadow_pass.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/descriptors.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/gpu_texture.h"
#include "engine/render/shading_pipelines.h"

namespace celvk {

void validateShadowSettings(const Context& context, VkFormat depthFormat,
                            const ShadowSettings& settings) {
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (settings.resolution < kMinShadowResolution || settings.resolution > kMaxShadowResolution)
    throw Error("shadow map resolution " + std::to_string(settings.resolution) + " is outside " +
                std::to_string(kMinShadowResolution) + ".." + std::to_string(kMaxShadowResolution));
  if (settings.resolution > limit)
    throw Error("shadow map resolution " + std::to_string(settings.resolution) +
                " exceeds the device limit of " + std::to_string(limit) + " pixels per side");
  if (!validShadowPcf(settings.pcf))
    throw Error("shadow PCF " + std::to_string(settings.pcf) + " is not 1, 3 or 5");
  if (!(settings.bias >= 0.0f && settings.bias <= kMaxShadowBias) ||
      !(settings.slopeBias >= 0.0f && settings.slopeBias <= kMaxShadowBias))
    throw Error("shadow biases must lie in 0.." + std::to_string(int(kMaxShadowBias)));
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), depthFormat, &properties);
  constexpr VkFormatFeatureFlags kNeeded =
      VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  if ((properties.optimalTilingFeatures & kNeeded) != kNeeded)
    throw Error(
        "shadows need a depth format the device can both draw into and sample; it cannot "
        "with format " +
        (depthFormat == VK_FORMAT_D32_SFLOAT ? std::string("D32_SFLOAT")
                                             : "number " + std::to_string(depthFormat)));
}

ShadowPass::ShadowPass(const Context& context, const ShadingPipelines& pipelines)
    : context_(context), pipelines_(pipelines) {}

void ShadowPass::prepare(uint32_t layers, const ShadowSettings& settings) {
  if (settings != validated_) {
    validateShadowSettings(context_, pipelines_.formats().shadowDepth, settings);
    validated_ = settings;
  }
  const uint32_t resolution = settings.resolution;
  if (layers == layers_ && resolution == resolution_) return;
  const uint32_t layerLimit = context_.properties().limits.maxImageArrayLayers;
  if (layers > layerLimit)
    throw Error("the lights need " + std::to_string(layers) + " shadow maps; the device allows " +
                std::to_string(layerLimit) + " layers");
  // Eight point lights at 8192 would be 12 GiB: say so rather than fail in the allocator.
  const VkDeviceSize bytes = VkDeviceSize(layers) * resolution * resolution * 4;
  VkDeviceSize largestHeap = 0;
  const VkPhysicalDeviceMemoryProperties& memory = context_.memoryProperties();
  for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largestHeap = std::max(largestHeap, memory.memoryHeaps[i].size);
  if (bytes > largestHeap)
    throw Error("the lights' " + std::to_string(layers) + " shadow maps of " +
                std::to_string(resolution) + "x" + std::to_string(resolution) + " need " +
                std::to_string(bytes >> 20) + " MiB; the device's largest memory heap has " +
                std::to_string(largestHeap >> 20) +
                " MiB (a smaller resolution, or fewer lights "
                "that cast)");
  VkDevice device = context_.device();
  // Frames in flight may still read the old maps: this happens on a settings change only.
  if (maps_.image) VK_CHECK(vkDeviceWaitIdle(device));

  Image maps = createImage(context_, {resolution, resolution}, pipelines_.formats().shadowDepth,
                           VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                           VK_IMAGE_ASPECT_DEPTH_BIT, layers);
  // The shaders read a 2D array whatever the count; createImage's view is 2D for one layer.
  auto createView = [&](VkImageViewType type, uint32_t first, uint32_t count) {
    const VkImageViewCreateInfo viewInfo{
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = maps.get(),
        .viewType = type,
        .format = maps.format,
        .subresourceRange = {.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT,
                             .levelCount = 1,
                             .baseArrayLayer = first,
                             .layerCount = count}};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
    return ImageViewHandle(device, view);
  };
  maps.view = createView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, layers);
  std::vector<ImageViewHandle> layerViews;
  for (uint32_t layer = 0; layer < layers; ++layer)
    layerViews.push_back(createView(VK_IMAGE_VIEW_TYPE_2D, layer, 1));

  if (!pool_) {
    sampler_ = createSampler(context_, TextureFilter::Nearest, TextureFilter::Nearest,
                             TextureWrap::ClampToEdge, TextureWrap::ClampToEdge);
    SamplerSet samplerSet = createSamplerSet(device, pipelines_.shadowSetLayout());
    pool_ = std::move(samplerSet.pool);
    set_ = samplerSet.set;
  }
  writeSamplerSet(device, set_, BINDING_SHADOW_MAP, sampler_.get(), maps.view.get());
  layerViews_ = std::move(layerViews);
  maps_ = std::move(maps);
  layers_ = layers;
  resolution_ = resolution;
}

void ShadowPass::record(VkCommandBuffer commands, const GpuScene& scene, uint32_t slot,
                        const ShadowSettings& settings) const {
  const uint32_t layers = uint32_t(scene.shadowPlan(slot).layers.size());
  if (layers != layers_) throw Error("the shadow maps were prepared for another plan");
  // The previous frame's lookups (vertex and fragment stages) finish before the clear; the
  // old contents are not needed.
  transitionImage(commands, maps_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                  {image_state::kShaderRead.stage, 0, VK_IMAGE_LAYOUT_UNDEFINED},
                  image_state::kDepthAttachment, layers);
  const VkExtent2D extent{resolution_, resolution_};
  const VkViewport viewport{
      .width = float(extent.width), .height = float(extent.height), .maxDepth = 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  // Objects with MASK materials cast through the cut-out pipeline (GpuScene::drawShadowCasters).
  const GpuScene::ShadowCasterPipelines casters{
      .opaque = pipelines_.shadowCasterPipeline(),
      .opaqueLayout = pipelines_.shadowCasterLayout(),
      .cutOut = scene.hasCutOutCasters(slot) ? pipelines_.shadowCutOutPipeline() : VK_NULL_HANDLE,
      .cutOutLayout = pipelines_.shadowCutOutLayout()};
  for (uint32_t layer = 0; layer < layers; ++layer) {
    const VkRenderingAttachmentInfo depthAttachment{
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = layerViews_[layer].get(),
        .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
        .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
        .clearValue = {.depthStencil = {1.0f, 0}}};
    const VkRenderingInfo renderingInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                        .renderArea = scissor,
                                        .layerCount = 1,
                                        .pDepthAttachment = &depthAttachment};
    vkCmdBeginRendering(commands, &renderingInfo);
    vkCmdSetViewport(commands, 0, 1, &viewport);
    vkCmdSetScissor(commands, 0, 1, &scissor);
    vkCmdSetDepthBias(commands, 0.0f, 0.0f, settings.slopeBias);
    scene.drawShadowCasters(commands, slot, layer, casters);
    vkCmdEndRendering(commands);
  }
  transitionImage(commands, maps_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, image_state::kDepthAttachment,
                  image_state::kShaderRead, layers);
}

}  // namespace celvk
