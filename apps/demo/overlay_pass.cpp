// Pipeline, font atlas, buffers and recording of the tuning overlay (shaders/overlay.*).
#include "apps/demo/overlay_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>

#include <imgui.h>

#include "engine/core/barriers.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/descriptors.h"
#include "engine/core/shader_module.h"
#include "engine/render/gpu_layout.h"
#include "engine/render/gpu_texture.h"
#include "engine/render/graphics_pipeline.h"

namespace celvk {
namespace {

static_assert(sizeof(ImDrawIdx) == 2, "the overlay binds ImGui's indices as 16-bit");
constexpr std::array<VkVertexInputAttributeDescription, 3> kOverlayAttributes{{
    {LOCATION_OVERLAY_POSITION, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)},
    {LOCATION_OVERLAY_TEXCOORD, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)},
    // ImU32 colours are IM_COL32: red in the low byte, R8G8B8A8_UNORM's memory order.
    {LOCATION_OVERLAY_COLOR, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)},
}};
constexpr VkVertexInputBindingDescription kOverlayBinding{
    .binding = 0, .stride = sizeof(ImDrawVert), .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};

// Room for `bytes` in `buffer`, replaced by one twice as large as needed when it is short:
// the lists grow as headers open, and a few doublings cover any panel.
void reserve(const Context& context, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  if (buffer.size >= bytes && buffer.get() != VK_NULL_HANDLE) return;
  buffer =
      createBuffer(context, std::max<VkDeviceSize>(bytes * 2, 64 * 1024), usage, MemoryUse::Upload);
}

// One colour attachment over the whole of `view`: cleared to opaque black, or loaded.
void beginRendering(VkCommandBuffer commands, VkImageView view, VkExtent2D extent,
                    VkAttachmentLoadOp load) {
  const VkRenderingAttachmentInfo colorAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = view,
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = load,
      .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{0.0f, 0.0f, 0.0f, 1.0f}}}};
  const VkRenderingInfo renderingInfo{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                      .renderArea = {{0, 0}, extent},
                                      .layerCount = 1,
                                      .colorAttachmentCount = 1,
                                      .pColorAttachments = &colorAttachment};
  vkCmdBeginRendering(commands, &renderingInfo);
}

}  // namespace

OverlayPass::OverlayPass(const Context& context, const std::filesystem::path& shaderDirectory,
                         VkFormat colorFormat, std::uint32_t slots, const RgbaImage& font)
    : context_(context), colorFormat_(colorFormat), slots_(slots) {
  VkDevice device = context.device();
  setLayout_ = createSamplerSetLayout(device, BINDING_OVERLAY_FONT, VK_SHADER_STAGE_FRAGMENT_BIT);
  const VkDescriptorSetLayout setLayout = setLayout_.get();
  const VkPushConstantRange pushRange{
      .stageFlags = VK_SHADER_STAGE_VERTEX_BIT, .offset = 0, .size = sizeof(gpu::OverlayConstants)};
  layout_ = createPipelineLayout(device, {&setLayout, 1}, pushRange);

  const ShaderModuleHandle vertexModule =
      createShaderModule(device, shaderDirectory / "overlay.vert.spv");
  const ShaderModuleHandle fragmentModule =
      createShaderModule(device, shaderDirectory / "overlay.frag.spv");
  GraphicsPipelineDescription description{.vertexShader = vertexModule.get(),
                                          .fragmentShader = fragmentModule.get(),
                                          .vertexBindings = {&kOverlayBinding, 1},
                                          .vertexAttributes = kOverlayAttributes,
                                          .colorFormats = {&colorFormat, 1},
                                          .layout = layout_.get(),
                                          .cache = context.pipelineCache()};
  // "Over", as ImGui's own backends draw (its colours are not premultiplied).
  description.blend = {&kOverKeepingAlpha, 1};
  pipeline_ = createGraphicsPipeline(device, description);

  // Coverage in alpha, not a colour: linear (UNORM), bilinear, one level, clamped.
  font_ = uploadTexture(context, Texture{.name = "the overlay's font atlas",
                                         .image = font,
                                         .srgb = false,
                                         .mipmap = TextureMipmap::None,
                                         .wrapU = TextureWrap::ClampToEdge,
                                         .wrapV = TextureWrap::ClampToEdge});
  SamplerSet samplerSet = createSamplerSet(device, setLayout);
  pool_ = std::move(samplerSet.pool);
  set_ = samplerSet.set;
  writeSamplerSet(device, set_, BINDING_OVERLAY_FONT, font_.sampler.get(), font_.image.view.get());
}

std::shared_ptr<void> OverlayPass::prepare(VkCommandBuffer commands, std::uint32_t slot,
                                           const Frame& frame) {
  SlotBuffers& buffers = slots_.at(slot);
  std::shared_ptr<void> replaced;
  if (!frame.lists || buffers.version == frame.version) return replaced;
  const ImDrawData& lists = *frame.lists;
  const auto vertexBytes = VkDeviceSize(lists.TotalVtxCount) * sizeof(ImDrawVert);
  const auto indexBytes = VkDeviceSize(lists.TotalIdxCount) * sizeof(ImDrawIdx);
  if (vertexBytes == 0 || indexBytes == 0) return replaced;
  reserve(context_, buffers.vertices, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  reserve(context_, buffers.indices, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  auto* vertices = static_cast<ImDrawVert*>(buffers.vertices.mapped);
  auto* indices = static_cast<ImDrawIdx*>(buffers.indices.mapped);
  for (int i = 0; i < lists.CmdListsCount; ++i) {
    const ImDrawList& list = *lists.CmdLists[i];
    std::memcpy(vertices, list.VtxBuffer.Data,
                std::size_t(list.VtxBuffer.Size) * sizeof(*vertices));
    std::memcpy(indices, list.IdxBuffer.Data, std::size_t(list.IdxBuffer.Size) * sizeof(*indices));
    vertices += list.VtxBuffer.Size;
    indices += list.IdxBuffer.Size;
  }
  buffers.version = frame.version;

  // The panel image is shared by the slots: drawn once per version, by the first frame that
  // has it.
  const VkExtent2D extent = frame.panelRect.extent;
  if (panelVersion_ == frame.version || extent.width == 0 || extent.height == 0) return replaced;
  ImageState before{VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED};
  if (panel_.extent.width != extent.width || panel_.extent.height != extent.height) {
    // The frame before may still copy from the old one: the caller keeps it until then.
    if (panel_.get() != VK_NULL_HANDLE) replaced = std::make_shared<Image>(std::move(panel_));
    panel_ = createImage(context_, extent, colorFormat_,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT);
    before = image_state::kUndefined;
  }
  // The old picture is discarded (UNDEFINED), after the earlier frames' copies from it (in
  // submission order: the barrier's first scope), and the panel drawn afresh over black.
  transitionImage(commands, panel_.get(), VK_IMAGE_ASPECT_COLOR_BIT, before,
                  image_state::kColorAttachment);
  beginRendering(commands, panel_.view.get(), extent, VK_ATTACHMENT_LOAD_OP_CLEAR);
  drawLists(commands, buffers, frame, true, extent, frame.panelRect.offset);
  vkCmdEndRendering(commands);
  transitionImage(commands, panel_.get(), VK_IMAGE_ASPECT_COLOR_BIT, image_state::kColorAttachment,
                  image_state::kTransferSource);
  panelVersion_ = frame.version;
  return replaced;
}

void OverlayPass::drawLists(VkCommandBuffer commands, const SlotBuffers& buffers,
                            const Frame& frame, bool panel, VkExtent2D extent,
                            VkOffset2D origin) const {
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  const VkViewport viewport{
      .width = float(extent.width), .height = float(extent.height), .maxDepth = 1.0f};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0,
                          nullptr);
  const VkBuffer vertexBuffer = buffers.vertices.get();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(commands, 0, 1, &vertexBuffer, &zero);
  vkCmdBindIndexBuffer(commands, buffers.indices.get(), 0, VK_INDEX_TYPE_UINT16);
  // Window pixels -> this target's clip space: its pixel (0, 0) is the window's `origin`.
  const float width = float(extent.width), height = float(extent.height);
  const gpu::OverlayConstants constants{
      .transform = glm::vec4(2.0f / width, 2.0f / height, -1.0f - 2.0f * float(origin.x) / width,
                             -1.0f - 2.0f * float(origin.y) / height)};
  vkCmdPushConstants(commands, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants),
                     &constants);
  const ImDrawData& lists = *frame.lists;
  std::uint32_t firstIndex = 0;
  std::int32_t firstVertex = 0;
  for (int i = 0; i < lists.CmdListsCount; ++i) {
    const ImDrawList& list = *lists.CmdLists[i];
    if ((&list == frame.panel) == panel) {
      for (const ImDrawCmd& command : list.CmdBuffer) {
        // The clip rectangle in window pixels, moved into the target and cut to it.
        const auto x0 =
            std::int32_t(std::max(std::floor(command.ClipRect.x) - float(origin.x), 0.0f));
        const auto y0 =
            std::int32_t(std::max(std::floor(command.ClipRect.y) - float(origin.y), 0.0f));
        const auto x1 =
            std::int32_t(std::min(std::ceil(command.ClipRect.z) - float(origin.x), width));
        const auto y1 =
            std::int32_t(std::min(std::ceil(command.ClipRect.w) - float(origin.y), height));
        if (x1 <= x0 || y1 <= y0 || command.ElemCount == 0) continue;
        const VkRect2D scissor{{x0, y0}, {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0)}};
        vkCmdSetScissor(commands, 0, 1, &scissor);
        vkCmdDrawIndexed(commands, command.ElemCount, 1, firstIndex + command.IdxOffset,
                         firstVertex + std::int32_t(command.VtxOffset), 0);
      }
    }
    firstIndex += std::uint32_t(list.IdxBuffer.Size);
    firstVertex += list.VtxBuffer.Size;
  }
}

void OverlayPass::record(VkCommandBuffer commands, std::uint32_t slot, const Image& target,
                         std::int32_t x, const Frame& frame) const {
  const SlotBuffers& buffers = slots_.at(slot);
  if (!frame.lists || buffers.version != frame.version) return;  // nothing prepared
  const bool panelDrawn = panelVersion_ == frame.version;
  const VkExtent2D extent = target.extent;
  // The panel's part in this view's columns [x, x + width).
  const VkRect2D& panel = frame.panelRect;
  const std::int32_t x0 = std::max(panel.offset.x, x);
  const std::int32_t x1 =
      std::min(panel.offset.x + std::int32_t(panel.extent.width), x + std::int32_t(extent.width));
  const std::int32_t y0 = std::max(panel.offset.y, 0);
  const std::int32_t y1 =
      std::min(panel.offset.y + std::int32_t(panel.extent.height), std::int32_t(extent.height));
  const bool copies = panelDrawn && x1 > x0 && y1 > y0;
  const bool popups = frame.lists->CmdListsCount > (frame.panel ? 1 : 0);
  if (!copies && !popups) return;
  ImageState state = image_state::kTransferSource;
  if (copies) {
    transitionImage(commands, target.get(), VK_IMAGE_ASPECT_COLOR_BIT, state,
                    image_state::kTransferDestination);
    state = image_state::kTransferDestination;
    const VkImageCopy region{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .srcOffset = {x0 - panel.offset.x, y0 - panel.offset.y, 0},
                             .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .dstOffset = {x0 - x, y0, 0},
                             .extent = {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0), 1}};
    vkCmdCopyImage(commands, panel_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.get(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  }
  if (popups) {
    transitionImage(commands, target.get(), VK_IMAGE_ASPECT_COLOR_BIT, state,
                    image_state::kColorAttachment);
    state = image_state::kColorAttachment;
    beginRendering(commands, target.view.get(), extent, VK_ATTACHMENT_LOAD_OP_LOAD);
    drawLists(commands, buffers, frame, false, extent, {x, 0});
    vkCmdEndRendering(commands);
  }
  transitionImage(commands, target.get(), VK_IMAGE_ASPECT_COLOR_BIT, state,
                  image_state::kTransferSource);
}

}  // namespace celvk
