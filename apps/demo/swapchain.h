// The window's swapchain: images to copy (or blit) the renderer's colour target into, and one
// render-finished semaphore per image (an image's semaphore is reused only once that image
// is acquired again, which is when its previous present is known to be done). Recreation
// passes the old swapchain on and leaves its destruction to the caller's retirement.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "apps/demo/demo_options.h"
#include "engine/core/handle.h"

namespace celvk {

class Context;

// The surface format a Swapchain on `surface` takes: 8-bit UNORM, BGRA or RGBA, when offered
// (the paper's colours reach the screen unchanged, as in the headless PNGs).
VkSurfaceFormatKHR chooseSurfaceFormat(const Context& context, VkSurfaceKHR surface);

// The window's Vulkan surface, destroyed before the instance it was made on.
class WindowSurface {
 public:
  WindowSurface(VkInstance instance, VkSurfaceKHR surface)
      : instance_(instance), surface_(surface) {}
  ~WindowSurface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }
  WindowSurface(const WindowSurface&) = delete;
  WindowSurface& operator=(const WindowSurface&) = delete;
  VkSurfaceKHR get() const { return surface_; }

 private:
  VkInstance instance_;
  VkSurfaceKHR surface_;
};

class Swapchain {
 public:
  // `windowSize` is the framebuffer size (not 0x0); the surface's current extent wins when
  // it has one. `sourceFormat`: the renderers' colour format, copied in when it is the
  // window's and blitted otherwise. Throws celvk::Error when the surface cannot take that.
  Swapchain(const Context& context, VkSurfaceKHR surface, VkExtent2D windowSize, PresentMode wanted,
            VkFormat sourceFormat, VkSwapchainKHR old);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  VkSwapchainKHR handle() const { return swapchain_; }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  VkPresentModeKHR presentMode() const { return presentMode_; }
  VkImage image(uint32_t index) const { return images_.at(index); }
  VkSemaphore renderFinished(uint32_t index) const { return renderFinished_.at(index).get(); }
  // What was asked for and what it became, e.g. "immediate" or "fifo (mailbox unsupported)".
  const std::string& presentModeDescription() const { return presentModeDescription_; }

 private:
  VkDevice device_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  std::string presentModeDescription_;
  std::vector<VkImage> images_;
  std::vector<SemaphoreHandle> renderFinished_;
};

}  // namespace celvk
