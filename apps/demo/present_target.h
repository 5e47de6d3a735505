// What the frame's views are presented into, and in which colour format they are drawn:
// the swapchain image (copied, or blitted when the formats differ) or the X11 path's host
// buffer (x11_present.h). Recording only; the frame loop (demo_app.cpp) submits.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "apps/demo/demo_options.h"
#include "engine/core/context.h"
#include "engine/render/shading_pipelines.h"

namespace celvk {

// The stages the swapchain image's acquire semaphore is waited at: those of the copy.
inline constexpr VkPipelineStageFlags2 kIntoSwapchainStages =
    VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT;

// The Vulkan context a window needs: GLFW's instance extensions and the swapchain's.
ContextOptions presentContextOptions(const DemoOptions& options);

// Whether to present through X11 shared memory: asked for, or by default on a software
// device, which draws into host memory anyway. FIFO and mailbox are swapchain modes.
bool wantsShm(const DemoOptions& options, const Context& context);

// The renderers' formats: the window's when they can draw in it, so that presenting is a
// plain copy. `surface` is asked only for the swapchain path.
TargetFormats presentTargetFormats(const DemoOptions& options, const Context& context,
                                   VkSurfaceKHR surface);

// One view's colour target (in TRANSFER_SRC_OPTIMAL) and where it goes across the window.
struct ViewImage {
  VkImage image = VK_NULL_HANDLE;
  VkExtent2D extent{};
  int32_t x = 0;
};

// The views of a frame: at most two (the split view), held without allocating per frame.
class ViewImages {
 public:
  void add(const ViewImage& view) { images_.at(count_++) = view; }
  operator std::span<const ViewImage>() const { return {images_.data(), count_}; }

 private:
  std::array<ViewImage, 2> images_{};
  std::size_t count_ = 0;
};

// Every view into the acquired swapchain image, which ends ready to present.
void recordIntoSwapchain(VkCommandBuffer commands, std::span<const ViewImage> views,
                         VkFormat viewFormat, VkImage target, VkFormat targetFormat);
// Every view into `target` as rows of `rowLength` texels, then made visible to the host.
void recordIntoHostBuffer(VkCommandBuffer commands, std::span<const ViewImage> views,
                          VkBuffer target, std::uint32_t rowLength);

}  // namespace celvk
