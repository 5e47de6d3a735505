// The scene pass (dynamic rendering, clear, draw every object) and the readback copy.
#include "engine/render/renderer.h"

#include <cstring>
#include <string>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/shading_pipelines.h"
#include "engine/scene/scene.h"

namespace celvk {

void validateExtent(const Context& context, VkExtent2D extent) {
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (extent.width == 0 || extent.height == 0)
    throw Error("image size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                " is empty");
  if (extent.width > limit || extent.height > limit)
    throw Error("image size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                " exceeds the device limit of " + std::to_string(limit) + " pixels per side");
}

namespace {

// Debug views are drawn by the cel pipelines; any other pipeline shows them through cel.
Shading drawnShading(const FrameSettings& settings) {
  return settings.toon.debugView != DebugView::None && !takesToonOptions(settings.shading)
             ? Shading::Cel
             : settings.shading;
}

// Validates first, so that no image is created for an impossible size.
VkExtent2D checkedExtent(const Context& context, VkExtent2D extent) {
  validateExtent(context, extent);
  return extent;
}

}  // namespace

Renderer::Renderer(const Context& context, const ShadingPipelines& pipelines, VkExtent2D extent)
    : context_(context),
      pipelines_(pipelines),
      extent_(checkedExtent(context, extent)),
      // TRANSFER_DST: an app may copy over the picture before presenting it (celvk-demo's
      // overlay panel, apps/demo/overlay_pass.h).
      color_(createImage(context, extent, pipelines.formats().color,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                             VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT)),
      depth_(createImage(context, extent, pipelines.formats().depth,
                         VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT)),
      normalDepth_(createImage(context, extent, pipelines.formats().normalDepth,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT)),
      readback_(createBuffer(context, VkDeviceSize(extent.width) * extent.height * 4,
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback)),
      outlineInput_(context, pipelines.outline(), normalDepth_.view.get()),
      shadowPass_(context, pipelines) {}

void Renderer::recordFrame(VkCommandBuffer commands, const GpuScene& scene, uint32_t slot,
                           const glm::vec3& background, const FrameSettings& settings,
                           const PassClock& clock) const {
  const PipelineKey scenePipeline = pipelineKeys(scene, slot, settings).front();
  if (scene.hasDeformedObjects())
    clock.time(commands, Pass::Skin, [&] { scene.recordDeformation(commands, slot); });
  if (scenePipeline.shadows) {
    shadowPass_.prepare(uint32_t(scene.shadowPlan(slot).layers.size()), settings.shadows);
    clock.time(commands, Pass::Shadow,
               [&] { shadowPass_.record(commands, scene, slot, settings.shadows); });
  }
  clock.time(commands, Pass::Scene,
             [&] { recordScenePass(commands, scene, slot, background, settings, scenePipeline); });
  if (sobelOutline(settings.outline)) {
    // Lines lie within a few pixels of the objects' pixels; further out the pass would
    // find nothing but background, so it runs only over the tiles near them.
    TileCover cover(extent_.width, extent_.height, kOutlineTileSize);
    if (settings.outline.coverage == OutlineCoverage::Tiles)
      scene.markCoverage(slot, settings.objects, outlineMargin(settings.outline), cover);
    else
      cover.markAll();
    const std::vector<PixelRect> regions = cover.rects();
    clock.time(commands, Pass::Outline, [&] {
      outlineInput_.record(commands, pipelines_.outline(), color_.view.get(), extent_, regions,
                           settings.outline);
    });
  }
  if (hullOutline(settings.outline)) {
    clock.time(commands, Pass::Outline, [&] {
      recordHullOutline(commands, pipelines_.hullOutline(), scene, slot,
                        {.color = color_.view.get(),
                         .colorImage = color_.get(),
                         .depth = depth_.view.get(),
                         .depthImage = depth_.get(),
                         .extent = extent_},
                        settings.outline,
                        {.cullBackFaces = settings.cullBackFaces,
                         .clockwiseFrontFaces = settings.clockwiseFrontFaces,
                         .objects = settings.objects});
    });
  }
  transitionImage(commands, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT, image_state::kColorAttachment,
                  image_state::kTransferSource);
}

std::vector<PipelineKey> Renderer::pipelineKeys(const GpuScene& scene, uint32_t slot,
                                                const FrameSettings& settings) const {
  // No casting light, shadows off or a pipeline that reads no light (key() leaves shadows
  // off for it): no shadow pass, and the pipelines without shadows.
  const bool casting = settings.shadows.enabled && !scene.shadowPlan(slot).layers.empty();
  std::vector<PipelineKey> keys{ShadingPipelines::key(
      drawnShading(settings), sobelOutline(settings.outline), settings.wireframe,
      scene.lightCount(slot), toonFeatures(settings.toon), casting, scene.textureSamples())};
  if (keys.front().shadows) keys.push_back({.shadowCaster = true});
  if (keys.front().shadows && scene.hasCutOutCasters(slot))
    keys.push_back({.shadowCaster = true, .cutOut = true});
  if (scene.hasBlendedSurfaces(settings.objects)) {
    PipelineKey blend = keys.front();
    blend.blend = true;
    keys.push_back(blend);
  }
  return keys;
}

void Renderer::recordScenePass(VkCommandBuffer commands, const GpuScene& scene, uint32_t slot,
                               const glm::vec3& background, const FrameSettings& settings,
                               const PipelineKey& pipeline) const {
  // Previous contents are cleared, so the old layout can be UNDEFINED; the source stage
  // covers the previous frame's readback or blit of the same image.
  transitionImage(
      commands, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
      {VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED},
      image_state::kColorAttachment);
  transitionImage(commands, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                  {image_state::kDepthAttachment.stage, image_state::kDepthAttachment.access,
                   VK_IMAGE_LAYOUT_UNDEFINED},
                  image_state::kDepthAttachment);
  const bool outline = sobelOutline(settings.outline);  // the scene pass feeds the Sobel pass
  if (outline)  // the previous frame's outline pass may still be reading it
    transitionImage(commands, normalDepth_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED},
                    image_state::kColorAttachment);

  const VkRenderingAttachmentInfo colorAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = color_.view.get(),
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
      .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{background.r, background.g, background.b, 1.0f}}}};
  const VkRenderingAttachmentInfo depthAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = depth_.view.get(),
      .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
      // The hull outline tests against the scene's depth.
      .storeOp = hullOutline(settings.outline) ? VK_ATTACHMENT_STORE_OP_STORE
                                               : VK_ATTACHMENT_STORE_OP_DONT_CARE,
      .clearValue = {.depthStencil = {1.0f, 0}}};
  // With the outline on, attachment 1 receives eye normal and depth; 0 clears to "no surface".
  const VkRenderingAttachmentInfo normalDepthAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = normalDepth_.view.get(),
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
      .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 0.0f}}}};
  const std::array<VkRenderingAttachmentInfo, 2> colorAttachments{colorAttachment,
                                                                  normalDepthAttachment};
  const VkRenderingInfo renderingInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                      .renderArea = {{0, 0}, extent_},
                                      .layerCount = 1,
                                      .colorAttachmentCount = outline ? 2u : 1u,
                                      .pColorAttachments = colorAttachments.data(),
                                      .pDepthAttachment = &depthAttachment};
  vkCmdBeginRendering(commands, &renderingInfo);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.pipeline(pipeline));
  if (pipeline.shadows) {
    const VkDescriptorSet shadowSet = shadowPass_.set();
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.layout(),
                            SET_SHADOW, 1, &shadowSet, 0, nullptr);
  }
  const VkViewport viewport{.width = float(extent_.width),
                            .height = float(extent_.height),
                            .minDepth = 0.0f,
                            .maxDepth = 1.0f};
  const VkRect2D scissor{{0, 0}, extent_};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
  DrawOptions draw{.cullBackFaces = settings.cullBackFaces,
                   .clockwiseFrontFaces = settings.clockwiseFrontFaces,
                   .objects = settings.objects};
  const bool blended = scene.hasBlendedSurfaces(settings.objects);
  if (blended) draw.surfaces = DrawnSurfaces::Opaque;
  scene.draw(commands, slot, pipelines_.layout(), draw);
  if (blended) {
    // glTF BLEND after every opaque surface, back to front, depth tested but not written.
    PipelineKey blendPipeline = pipeline;
    blendPipeline.blend = true;
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pipelines_.pipeline(blendPipeline));
    draw.surfaces = DrawnSurfaces::Blended;
    scene.draw(commands, slot, pipelines_.layout(), draw);
  }
  vkCmdEndRendering(commands);

  // The colour stays an attachment for the outline pass; recordFrame makes it a transfer
  // source once the last pass has drawn into it.
  if (outline)
    transitionImage(commands, normalDepth_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    image_state::kColorAttachment, image_state::kFragmentShaderRead);
}

void Renderer::recordReadback(VkCommandBuffer commands, const PassClock& clock) const {
  clock.time(commands, Pass::Readback, [&] {
    // The previous frame in flight copied into the same buffer: order the writes.
    transferWriteAfterTransferWrite(commands, readback_.get());
    const VkBufferImageCopy region{
        .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1},
        .imageExtent = {extent_.width, extent_.height, 1}};
    vkCmdCopyImageToBuffer(commands, color_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback_.get(), 1, &region);
    transferWriteToHostRead(commands, readback_.get());
  });
}

RgbaImage Renderer::readbackImage() const {
  RgbaImage image;
  image.width = extent_.width;
  image.height = extent_.height;
  image.pixels.resize(readback_.size);
  std::memcpy(image.pixels.data(), readback_.mapped, readback_.size);
  // A target in the window's BGRA order (the demo's, so that presenting is a copy) reads
  // back as RGBA like any other.
  if (pipelines_.formats().color == VK_FORMAT_B8G8R8A8_UNORM)
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
      std::swap(image.pixels[i], image.pixels[i + 2]);
  return image;
}

RgbaImage Renderer::renderToImage(GpuScene& gpuScene, const Scene& scene,
                                  const FrameSettings& settings) {
  if (settings.levels < 1) throw Error("the number of shading levels M must be at least 1");
  gpuScene.updateFrame(0, scene, float(extent_.width) / float(extent_.height), settings.levels,
                       settings.toon, settings.shadows, settings.objects);
  context_.submitAndWait([&](VkCommandBuffer commands) {
    recordFrame(commands, gpuScene, 0, scene.background, settings);
    recordReadback(commands);
  });
  return readbackImage();
}

}  // namespace celvk
