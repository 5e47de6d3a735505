// Pipeline and recording of the inverted-hull outline (shaders/hull_outline.vert).
#include "engine/render/hull_outline_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/shader_module.h"
#include "engine/render/gpu_layout.h"
#include "engine/render/graphics_pipeline.h"

namespace celvk {

HullOutlinePipelines::HullOutlinePipelines(const Context& context,
                                           const std::filesystem::path& shaderDirectory,
                                           VkFormat colorFormat, VkFormat depthFormat,
                                           VkDescriptorSetLayout frameSetLayout,
                                           VkDescriptorSetLayout materialSetLayout) {
  VkDevice device = context.device();
  std::array<VkDescriptorSetLayout, 2> setLayouts{};
  setLayouts[SET_FRAME] = frameSetLayout;
  setLayouts[SET_MATERIAL] = materialSetLayout;
  const VkPushConstantRange pushRange{
      .stageFlags = VK_SHADER_STAGE_VERTEX_BIT,
      .offset = 0,
      .size = HULL_OUTLINE_CONSTANTS_OFFSET + sizeof(gpu::HullOutlineConstants)};
  layout_ = createPipelineLayout(device, setLayouts, pushRange);

  const ShaderModuleHandle vertexModule =
      createShaderModule(device, shaderDirectory / "hull_outline.vert.spv");
  const ShaderModuleHandle fragmentModule =
      createShaderModule(device, shaderDirectory / "hull_outline.frag.spv");
  // Positions from the mesh's vertices (binding 0), normals from the welded stream
  // (binding 1, GpuScene::draw with DrawOptions::weldedNormals).
  const std::array<VkVertexInputBindingDescription, 2> bindings{
      kMeshVertexBinding,
      {.binding = 1, .stride = sizeof(glm::vec3), .inputRate = VK_VERTEX_INPUT_RATE_VERTEX}};
  const std::array<VkVertexInputAttributeDescription, 5> attributes{
      meshVertexAttribute(LOCATION_MATERIAL),  // an MToon material's own outline
      meshVertexAttribute(LOCATION_POSITION),
      // A MASK material's cut-out cuts its hull too: the alpha of the texture and COLOR_0.
      meshVertexAttribute(LOCATION_TEXCOORD),
      meshVertexAttribute(LOCATION_COLOR),
      {.location = LOCATION_SMOOTH_NORMAL,
       .binding = 1,
       .format = VK_FORMAT_R32G32B32_SFLOAT,
       .offset = 0}};
  // Cull mode and front face are dynamic as in the shading pipelines: GpuScene::draw sets
  // them per object (front faces culled for the hull; back faces for the mask's fill).
  // The scene's depth hides the hull inside the silhouette; LESS as in the scene pass.
  pipeline_ = createGraphicsPipeline(device, {.vertexShader = vertexModule.get(),
                                              .fragmentShader = fragmentModule.get(),
                                              .vertexBindings = bindings,
                                              .vertexAttributes = attributes,
                                              .cullMode = VK_CULL_MODE_FRONT_BIT,
                                              .dynamicCulling = true,
                                              .depthTest = true,
                                              .depthWrite = true,
                                              .colorFormats = {&colorFormat, 1},
                                              .depthFormat = depthFormat,
                                              .layout = layout_.get(),
                                              .cache = context.pipelineCache()});
}

PipelineHandle HullOutlinePipelines::replacePipeline(HullOutlinePipelines&& rebuilt) {
  PipelineHandle old = std::move(pipeline_);
  pipeline_ = std::move(rebuilt.pipeline_);
  return old;
}

namespace {

// The scene pass wrote colour and depth; the hull pass reads and writes both.
constexpr ImageState kColorReadWrite{
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};

gpu::HullOutlineConstants hullConstants(const OutlineSettings& settings, VkExtent2D extent,
                                        glm::vec3 color, bool extruded, uint32_t useMToon) {
  const bool world = settings.widthUnits == OutlineWidthUnits::World;
  const float pixels = std::clamp(settings.widthPixels, 1.0f, kMaxOutlineWidth);
  const uint32_t packed =
      (glm::packUnorm4x8(glm::vec4(glm::clamp(color, 0.0f, 1.0f), 0.0f)) & 0x00FFFFFFu) | useMToon
                                                                                              << 24;
  float colorBits = 0.0f;
  std::memcpy(&colorBits, &packed, sizeof(colorBits));  // the shader reads the bits back
  return {.params = glm::vec4(extruded && world ? std::max(settings.widthWorld, 0.0f) : 0.0f,
                              extruded && !world ? 2.0f * pixels / float(extent.width) : 0.0f,
                              float(extent.width) / float(extent.height), colorBits)};
}

}  // namespace

void recordHullOutline(VkCommandBuffer commands, const HullOutlinePipelines& pipelines,
                       const GpuScene& scene, uint32_t slot, const HullOutlineTargets& targets,
                       const OutlineSettings& settings, const DrawOptions& options) {
  const bool mask = settings.maskOnly;
  transitionImage(commands, targets.colorImage, VK_IMAGE_ASPECT_COLOR_BIT,
                  image_state::kColorAttachment, kColorReadWrite);
  transitionImage(commands, targets.depthImage, VK_IMAGE_ASPECT_DEPTH_BIT,
                  image_state::kDepthAttachment, image_state::kDepthAttachment);
  const VkRenderingAttachmentInfo colorAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = targets.color,
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = mask ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
      .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 1.0f}}}};
  const VkRenderingAttachmentInfo depthAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = targets.depth,
      .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      .loadOp = mask ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
      .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
      .clearValue = {.depthStencil = {1.0f, 0}}};
  const VkRenderingInfo renderingInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                      .renderArea = {{0, 0}, targets.extent},
                                      .layerCount = 1,
                                      .colorAttachmentCount = 1,
                                      .pColorAttachments = &colorAttachment,
                                      .pDepthAttachment = &depthAttachment};
  vkCmdBeginRendering(commands, &renderingInfo);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.pipeline());
  const VkViewport viewport{.width = float(targets.extent.width),
                            .height = float(targets.extent.height),
                            .minDepth = 0.0f,
                            .maxDepth = 1.0f};
  const VkRect2D scissor{{0, 0}, targets.extent};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
  auto drawHulls = [&](const gpu::HullOutlineConstants& constants, bool hull) {
    vkCmdPushConstants(commands, pipelines.layout(), VK_SHADER_STAGE_VERTEX_BIT,
                       HULL_OUTLINE_CONSTANTS_OFFSET, sizeof(constants), &constants);
    DrawOptions drawOptions = options;
    drawOptions.weldedNormals = true;
    drawOptions.cullFrontFaces = hull;
    scene.draw(commands, slot, pipelines.layout(), drawOptions);
  };
  // The mask: the objects themselves in black (no extrusion, back faces culled) hide the
  // hull inside the silhouette as the scene's depth does in the overlay.
  // MToon materials draw their own outline width (and, but in the mask, colour).
  if (mask) drawHulls(hullConstants(settings, targets.extent, glm::vec3(0.0f), false, 0), false);
  drawHulls(
      hullConstants(settings, targets.extent, mask ? glm::vec3(1.0f) : settings.color, true,
                    mask ? HULL_USE_MTOON_WIDTH : HULL_USE_MTOON_WIDTH | HULL_USE_MTOON_COLOR),
      true);
  vkCmdEndRendering(commands);
}

}  // namespace celvk
