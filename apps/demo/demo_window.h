// The demo's window through GLFW: creation, the Vulkan surface, and input turned into the
// controller's events (demo_controller.h). Only this file and its .cpp include GLFW.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "apps/demo/demo_controller.h"
#include "apps/demo/x11_present.h"

struct GLFWwindow;

namespace celvk {

// Key, Drag and Scroll are the controller's; the tuning overlay (tuning_overlay.h) also
// reads the raw pointer, buttons, key releases and typed characters.
struct InputEvent {
  enum class Kind { Key, KeyUp, Drag, Scroll, Pointer, Button, Character };
  Kind kind = Kind::Key;
  KeyChord chord;                          // Key, KeyUp
  MouseButton button = MouseButton::Left;  // Drag, Button
  bool pressed = false;                    // Button
  double dx = 0.0, dy = 0.0;               // Drag; Scroll's dy; Pointer's position
  unsigned codepoint = 0;                  // Character
};

class DemoWindow {
 public:
  // Why no window can be opened here (no display, no Vulkan in GLFW), or nullopt when one can.
  // Initialises GLFW for the process on success.
  static std::optional<std::string> unavailableReason();

  DemoWindow(VkExtent2D size, const std::string& title);
  ~DemoWindow();
  DemoWindow(const DemoWindow&) = delete;
  DemoWindow& operator=(const DemoWindow&) = delete;

  // The instance extensions GLFW needs for a surface.
  static std::vector<const char*> requiredInstanceExtensions();
  // The caller destroys it (vkDestroySurfaceKHR) before the instance.
  VkSurfaceKHR createSurface(VkInstance instance) const;

  // Input since the last call (after pollEvents / waitEvents).
  std::vector<InputEvent> takeEvents();
  void pollEvents() const;
  void waitEvents() const;  // sleeps until something happens (a minimised window)
  bool shouldClose() const;
  void requestClose() const;

  // The drawable size in pixels; 0x0 while minimised. Kept from GLFW's callbacks, not
  // asked of the window system: on X11 asking is a round trip, which waits until the server
  // has copied the last presented frame (a software device sends it whole every frame).
  VkExtent2D framebufferSize() const;
  // True once after the framebuffer was resized.
  bool takeResized();
  void setSize(VkExtent2D size) const;
  void setTitle(const std::string& title) const;

  // The X11 window, for presenting and capturing without the swapchain (x11_present.h).
  X11Target x11Target() const;
  // Returns once the server has handled every request on GLFW's connection, which is the
  // one Mesa's X11 swapchain sends its frames on.
  void syncWithServer() const;

 private:
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void onCursor(GLFWwindow* window, double x, double y);
  static void onScroll(GLFWwindow* window, double dx, double dy);
  static void onCharacter(GLFWwindow* window, unsigned codepoint);
  static void onFramebufferSize(GLFWwindow* window, int width, int height);
  static void onIconify(GLFWwindow* window, int iconified);

  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> events_;
  std::optional<MouseButton> dragging_;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  bool resized_ = false;
  int width_ = 0, height_ = 0;  // the framebuffer, as the last size callback gave it
  bool iconified_ = false;
};

}  // namespace celvk
