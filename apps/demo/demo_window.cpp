// GLFW callbacks -> InputEvents. Key codes pass through unchanged: celvk::Key uses GLFW's.
#include "apps/demo/demo_window.h"

#include <cstdlib>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "engine/core/check.h"

// Last: Xlib's macros (None, Bool, Status) would rename words in the headers above.
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>

namespace celvk {
namespace {

DemoWindow& owner(GLFWwindow* window) {
  return *static_cast<DemoWindow*>(glfwGetWindowUserPointer(window));
}

std::string glfwErrorText() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "unknown GLFW error";
  return description ? description : "GLFW error " + std::to_string(code);
}

}  // namespace

std::optional<std::string> DemoWindow::unavailableReason() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    return std::string("no display (DISPLAY and WAYLAND_DISPLAY are unset)");
  if (glfwInit() != GLFW_TRUE) return "cannot open the display: " + glfwErrorText();
  if (glfwVulkanSupported() != GLFW_TRUE)
    return std::string("GLFW finds no Vulkan loader for windows");
  return std::nullopt;
}

DemoWindow::DemoWindow(VkExtent2D size, const std::string& title) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(static_cast<int>(size.width), static_cast<int>(size.height),
                             title.c_str(), nullptr, nullptr);
  if (!window_) throw Error("cannot create the window: " + glfwErrorText());
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetMouseButtonCallback(window_, onMouseButton);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetCharCallback(window_, onCharacter);
  glfwSetFramebufferSizeCallback(window_, onFramebufferSize);
  glfwSetWindowIconifyCallback(window_, onIconify);
  glfwGetFramebufferSize(window_, &width_, &height_);
  glfwGetCursorPos(window_, &cursorX_, &cursorY_);
}

DemoWindow::~DemoWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> DemoWindow::requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw Error("GLFW cannot make Vulkan surfaces here: " + glfwErrorText());
  return {names, names + count};
}

VkSurfaceKHR DemoWindow::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

std::vector<InputEvent> DemoWindow::takeEvents() {
  std::vector<InputEvent> events;
  events.swap(events_);
  return events;
}

void DemoWindow::pollEvents() const {
  glfwPollEvents();
}
void DemoWindow::waitEvents() const {
  glfwWaitEventsTimeout(0.1);
}
bool DemoWindow::shouldClose() const {
  return glfwWindowShouldClose(window_) == GLFW_TRUE;
}
void DemoWindow::requestClose() const {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

VkExtent2D DemoWindow::framebufferSize() const {
  if (iconified_) return {0, 0};
  return {static_cast<uint32_t>(std::max(width_, 0)), static_cast<uint32_t>(std::max(height_, 0))};
}

bool DemoWindow::takeResized() {
  const bool resized = resized_;
  resized_ = false;
  return resized;
}

void DemoWindow::setSize(VkExtent2D size) const {
  glfwSetWindowSize(window_, static_cast<int>(size.width), static_cast<int>(size.height));
}

void DemoWindow::setTitle(const std::string& title) const {
  glfwSetWindowTitle(window_, title.c_str());
}

X11Target DemoWindow::x11Target() const {
  Display* display = glfwGetX11Display();
  if (!display) throw Error("the window is not on an X11 display: " + glfwErrorText());
  return {.display = DisplayString(display), .window = glfwGetX11Window(window_)};
}

void DemoWindow::syncWithServer() const {
  if (Display* display = glfwGetX11Display()) XSync(display, False);
}

void DemoWindow::onKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (key == GLFW_KEY_UNKNOWN) return;
  InputEvent event;
  event.kind = action == GLFW_RELEASE ? InputEvent::Kind::KeyUp : InputEvent::Kind::Key;
  event.chord = {static_cast<Key>(key), (mods & GLFW_MOD_SHIFT) != 0,
                 (mods & GLFW_MOD_CONTROL) != 0};
  owner(window).events_.push_back(event);
}

void DemoWindow::onCharacter(GLFWwindow* window, unsigned codepoint) {
  InputEvent event;
  event.kind = InputEvent::Kind::Character;
  event.codepoint = codepoint;
  owner(window).events_.push_back(event);
}

void DemoWindow::onMouseButton(GLFWwindow* window, int button, int action, int) {
  DemoWindow& self = owner(window);
  std::optional<MouseButton> which;
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    which = MouseButton::Left;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT)
    which = MouseButton::Right;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
    which = MouseButton::Middle;
  if (!which) return;
  glfwGetCursorPos(window, &self.cursorX_, &self.cursorY_);
  InputEvent event;
  event.kind = InputEvent::Kind::Button;
  event.button = *which;
  event.pressed = action != GLFW_RELEASE;
  event.dx = self.cursorX_;
  event.dy = self.cursorY_;
  self.events_.push_back(event);
  if (action == GLFW_RELEASE)
    self.dragging_.reset();
  else
    self.dragging_ = which;
}

void DemoWindow::onCursor(GLFWwindow* window, double x, double y) {
  DemoWindow& self = owner(window);
  InputEvent pointer;
  pointer.kind = InputEvent::Kind::Pointer;
  pointer.dx = x;
  pointer.dy = y;
  self.events_.push_back(pointer);
  if (self.dragging_) {
    InputEvent event;
    event.kind = InputEvent::Kind::Drag;
    event.button = *self.dragging_;
    event.dx = x - self.cursorX_;
    event.dy = y - self.cursorY_;
    self.events_.push_back(event);
  }
  self.cursorX_ = x;
  self.cursorY_ = y;
}

void DemoWindow::onScroll(GLFWwindow* window, double, double dy) {
  InputEvent event;
  event.kind = InputEvent::Kind::Scroll;
  event.dy = dy;
  owner(window).events_.push_back(event);
}

void DemoWindow::onFramebufferSize(GLFWwindow* window, int width, int height) {
  DemoWindow& self = owner(window);
  self.resized_ = true;
  self.width_ = width;
  self.height_ = height;
}

void DemoWindow::onIconify(GLFWwindow* window, int iconified) {
  owner(window).iconified_ = iconified == GLFW_TRUE;
}

}  // namespace celvk
