// Surface queries, the present-mode choice and the per-image semaphores.
#include "apps/demo/swapchain.h"

#include <algorithm>

#include "engine/core/check.h"
#include "engine/core/context.h"

namespace celvk {
namespace {

VkPresentModeKHR toVulkan(PresentMode mode) {
  switch (mode) {
    case PresentMode::Mailbox:
      return VK_PRESENT_MODE_MAILBOX_KHR;
    case PresentMode::Immediate:
      return VK_PRESENT_MODE_IMMEDIATE_KHR;
    case PresentMode::Fifo:
      break;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

const char* presentModeName(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_MAILBOX_KHR:
      return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
      return "immediate";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
      return "fifo-relaxed";
    default:
      return "fifo";
  }
}

}  // namespace

VkSurfaceFormatKHR chooseSurfaceFormat(const Context& context, VkSurfaceKHR surface) {
  uint32_t count = 0;
  VK_CHECK(
      vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface, &count,
                                                formats.data()));
  if (formats.empty()) throw Error("the window surface offers no formats");
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
    for (const VkSurfaceFormatKHR& format : formats)
      if (format.format == wanted && format.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
        return format;
  return formats.front();
}

Swapchain::Swapchain(const Context& context, VkSurfaceKHR surface, VkExtent2D windowSize,
                     PresentMode wanted, VkFormat sourceFormat, VkSwapchainKHR old)
    : device_(context.device()) {
  VkPhysicalDevice physical = context.physicalDevice();
  VkSurfaceCapabilitiesKHR capabilities{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface, &capabilities));
  if (!(capabilities.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    throw Error("the window surface cannot be a copy destination (no TRANSFER_DST usage)");

  const VkSurfaceFormatKHR format = chooseSurfaceFormat(context, surface);
  format_ = format.format;
  VkFormatProperties formatProperties{};
  vkGetPhysicalDeviceFormatProperties(physical, format.format, &formatProperties);
  // A copy when the renderers draw in the window's format; a converting blit otherwise.
  const VkFormatFeatureFlags needed =
      format_ == sourceFormat ? VK_FORMAT_FEATURE_TRANSFER_DST_BIT : VK_FORMAT_FEATURE_BLIT_DST_BIT;
  if ((formatProperties.optimalTilingFeatures & needed) != needed)
    throw Error(std::string("the window's format cannot be a ") +
                (format_ == sourceFormat ? "copy" : "blit") + " destination");

  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &count, modes.data()));
  const VkPresentModeKHR wantedMode = toVulkan(wanted);
  presentMode_ = VK_PRESENT_MODE_FIFO_KHR;  // always supported
  if (std::find(modes.begin(), modes.end(), wantedMode) != modes.end()) presentMode_ = wantedMode;
  presentModeDescription_ = presentModeName(presentMode_);
  if (presentMode_ != wantedMode)
    presentModeDescription_ += std::string(" (") + presentModeName(wantedMode) + " unsupported)";

  extent_ = capabilities.currentExtent;
  if (extent_.width == UINT32_MAX) {  // the surface takes the swapchain's size
    extent_.width = std::clamp(windowSize.width, capabilities.minImageExtent.width,
                               capabilities.maxImageExtent.width);
    extent_.height = std::clamp(windowSize.height, capabilities.minImageExtent.height,
                                capabilities.maxImageExtent.height);
  }
  // One more than the minimum, so acquiring never waits for the presentation engine.
  uint32_t imageCount = capabilities.minImageCount + 1;
  if (capabilities.maxImageCount > 0) imageCount = std::min(imageCount, capabilities.maxImageCount);

  VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  for (VkCompositeAlphaFlagBitsKHR candidate :
       {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
    if (capabilities.supportedCompositeAlpha & candidate) {
      alpha = candidate;
      break;
    }
  const VkSwapchainCreateInfoKHR info{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                                      .surface = surface,
                                      .minImageCount = imageCount,
                                      .imageFormat = format.format,
                                      .imageColorSpace = format.colorSpace,
                                      .imageExtent = extent_,
                                      .imageArrayLayers = 1,
                                      .imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                      .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                      .preTransform = capabilities.currentTransform,
                                      .compositeAlpha = alpha,
                                      .presentMode = presentMode_,
                                      .clipped = VK_TRUE,
                                      .oldSwapchain = old};
  VK_CHECK(vkCreateSwapchainKHR(device_, &info, nullptr, &swapchain_));

  VK_CHECK(vkGetSwapchainImagesKHR(device_, swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device_, swapchain_, &count, images_.data()));
  const VkSemaphoreCreateInfo semaphoreInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (uint32_t i = 0; i < count; ++i) {
    VkSemaphore semaphore = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(device_, &semaphoreInfo, nullptr, &semaphore));
    renderFinished_.emplace_back(device_, semaphore);
  }
}

Swapchain::~Swapchain() {
  renderFinished_.clear();
  vkDestroySwapchainKHR(device_, swapchain_, nullptr);
}

}  // namespace celvk
