// Presenting a software device's frames to an X11 window through shared memory (MIT-SHM),
// instead of the Vulkan swapchain, and reading back what the window shows.
//
// Why: Mesa 22.3's software X11 WSI (lavapipe) waits for the queue inside
// vkQueuePresentKHR and then sends the whole frame over the socket with a PutImage, on the
// calling thread: about 9 ms of a 23 ms frame at 1280x720, with the device idle. Here the
// device copies each frame into a host buffer, the loop copies that into a segment the X
// server maps too, and the server draws it while the device renders the next frame.
// Xlib is included only by this file's .cpp and demo_window.cpp (GLFW's native handles).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/io/image_file.h"

namespace celvk {

class Context;

// The window GLFW made, as a second connection to the same server names it.
struct X11Target {
  std::string display;       // the display name, e.g. ":99"
  unsigned long window = 0;  // the X window id
};

// The window's pixels in RGBA as the server has them, read over a connection of its own
// (XGetImage). `extent` is clipped to the window. Throws celvk::Error when it cannot.
RgbaImage captureX11Window(const X11Target& target, VkExtent2D extent);

class ShmPresenter {
 public:
  // `frames`: one image per frame in flight. Throws celvk::Error saying why MIT-SHM cannot
  // be used here: no server extension, a server on another machine (no shared segments),
  // a window visual other than 24-bit TrueColor in BGRX order.
  ShmPresenter(const Context& context, const X11Target& target, std::uint32_t frames);
  ~ShmPresenter();
  ShmPresenter(const ShmPresenter&) = delete;
  ShmPresenter& operator=(const ShmPresenter&) = delete;

  // New images at `extent`. The caller has collected every frame that used the old ones;
  // the server's reads of them are waited for here.
  void resize(VkExtent2D extent);
  VkExtent2D extent() const { return extent_; }
  // The host buffer frame slot `index` copies its picture into: B8G8R8A8 rows of
  // extent().width texels, no padding.
  VkBuffer buffer(std::uint32_t index) const;

  struct Timings {
    double waitMilliseconds = 0.0;  // until the server had finished drawing the slot's last frame
    double sendMilliseconds = 0.0;  // copying into the segment and sending the request
  };
  // Once the device has written buffer(index): shows it. Returns as soon as the request is
  // sent; the server reads the segment afterwards.
  Timings present(std::uint32_t index);
  // The window's pixels after everything presented has been drawn.
  RgbaImage capture(VkExtent2D extent);

 private:
  struct Image;
  struct Connection;  // Xlib's display, window, GC and visual
  void waitUntilDrawn(Image& image);

  const Context& context_;
  std::unique_ptr<Connection> x_;
  std::uint32_t frames_;
  VkExtent2D extent_{};
  std::vector<std::unique_ptr<Image>> images_;
};

}  // namespace celvk
