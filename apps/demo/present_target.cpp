// Present targets: the format choice and the copies of the views into them.
#include "apps/demo/present_target.h"

#include "apps/demo/demo_window.h"
#include "apps/demo/swapchain.h"
#include "engine/core/barriers.h"
#include "engine/core/context.h"
#include "engine/core/pipeline_cache.h"

namespace celvk {
namespace {

// The swapchain image around the copy (or blit) into it: the acquire semaphore is waited at
// the transfer stages, so the transition out of UNDEFINED is ordered after it; presenting
// needs no stage.
constexpr ImageState kSwapchainAcquired{kIntoSwapchainStages, 0, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr ImageState kSwapchainTransferTarget{kIntoSwapchainStages, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
constexpr ImageState kSwapchainPresent{VK_PIPELINE_STAGE_2_NONE, 0,
                                       VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};

// Whether the renderers can draw in `format` and copy out of it.
bool canRenderIn(const Context& context, VkFormat format) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
  constexpr VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                          VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT |
                                          VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  return (properties.optimalTilingFeatures & needed) == needed;
}

}  // namespace

ContextOptions presentContextOptions(const DemoOptions& options) {
  ContextOptions context = defaultContextOptions();
  context.validation = context.validation || options.render.validation;
  if (!options.render.device.empty()) context.deviceSelector = options.render.device;
  if (options.render.pipelineCache) context.pipelineCacheFolder = defaultPipelineCacheFolder();
  context.instanceExtensions = DemoWindow::requiredInstanceExtensions();
  context.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  return context;
}

bool wantsShm(const DemoOptions& options, const Context& context) {
  if (options.presentPath != PresentPath::Auto) return options.presentPath == PresentPath::X11Shm;
  const bool software = context.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  return software && (!options.presentModeGiven || options.presentMode == PresentMode::Immediate);
}

// A blit converts every texel (RGBA to the window's BGRA), 2.6 ms of a 13 ms frame at
// 1280x720 on lavapipe. Screenshots read back as RGBA either way (Renderer::readbackImage).
// The X11 path copies into the window's BGRX images without asking the surface (a 16-bit
// X screen offers a software swapchain no format at all).
TargetFormats presentTargetFormats(const DemoOptions& options, const Context& context,
                                   VkSurfaceKHR surface) {
  TargetFormats formats;
  if (wantsShm(options, context) && canRenderIn(context, VK_FORMAT_B8G8R8A8_UNORM)) {
    formats.color = VK_FORMAT_B8G8R8A8_UNORM;
    return formats;
  }
  const VkFormat window = chooseSurfaceFormat(context, surface).format;
  if ((window == VK_FORMAT_B8G8R8A8_UNORM || window == VK_FORMAT_R8G8B8A8_UNORM) &&
      canRenderIn(context, window))
    formats.color = window;
  return formats;
}

void recordIntoSwapchain(VkCommandBuffer commands, std::span<const ViewImage> views,
                         VkFormat viewFormat, VkImage target, VkFormat targetFormat) {
  transitionImage(commands, target, VK_IMAGE_ASPECT_COLOR_BIT, kSwapchainAcquired,
                  kSwapchainTransferTarget);
  const VkImageSubresourceLayers layers{.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1};
  for (const ViewImage& view : views) {
    if (viewFormat == targetFormat) {
      const VkImageCopy region{.srcSubresource = layers,
                               .dstSubresource = layers,
                               .dstOffset = {view.x, 0, 0},
                               .extent = {view.extent.width, view.extent.height, 1}};
      vkCmdCopyImage(commands, view.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      continue;
    }
    const auto w = static_cast<int32_t>(view.extent.width),
               h = static_cast<int32_t>(view.extent.height);
    const VkImageBlit region{.srcSubresource = layers,
                             .srcOffsets = {{0, 0, 0}, {w, h, 1}},
                             .dstSubresource = layers,
                             .dstOffsets = {{view.x, 0, 0}, {view.x + w, h, 1}}};
    vkCmdBlitImage(commands, view.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
  }
  transitionImage(commands, target, VK_IMAGE_ASPECT_COLOR_BIT, kSwapchainTransferTarget,
                  kSwapchainPresent);
}

void recordIntoHostBuffer(VkCommandBuffer commands, std::span<const ViewImage> views,
                          VkBuffer target, std::uint32_t rowLength) {
  for (const ViewImage& view : views) {
    // The split view's halves interleave row by row; validation tracks a copy's whole span.
    if (&view != &views.front()) transferWriteAfterTransferWrite(commands, target);
    const VkBufferImageCopy region{
        .bufferOffset = VkDeviceSize(view.x) * 4,
        .bufferRowLength = rowLength,
        .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1},
        .imageExtent = {view.extent.width, view.extent.height, 1}};
    vkCmdCopyImageToBuffer(commands, view.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, 1,
                           &region);
  }
  transferWriteToHostRead(commands, target);
}

}  // namespace celvk
