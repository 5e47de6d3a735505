// MIT-SHM images, their completion events, and XGetImage captures. Each ShmPresenter has
// its own connection: GLFW's event loop would swallow the completion events on its one.
#include "apps/demo/x11_present.h"

#include <poll.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

#include <chrono>
#include <cstring>

#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/memory.h"

namespace celvk {
namespace {

// Xlib reports protocol errors to one process-wide handler whose default exits. Around a
// request that may fail (attaching a segment to a remote server, reading a window that
// shrank), a trap records the error instead; the demo is single-threaded, as GLFW's own
// trap assumes too. (A handler for the presenter's whole life would not stay: GLFW 3.3
// resets the handler to Xlib's default after each of its own traps.)
int trappedError = 0;
extern "C" int trapXError(Display*, XErrorEvent* event) {
  trappedError = event->error_code;
  return 0;
}

class ErrorTrap {
 public:
  explicit ErrorTrap(Display* display) : display_(display) {
    XSync(display_, False);
    trappedError = 0;
    previous_ = XSetErrorHandler(trapXError);
  }
  ~ErrorTrap() { XSetErrorHandler(previous_); }
  ErrorTrap(const ErrorTrap&) = delete;
  ErrorTrap& operator=(const ErrorTrap&) = delete;
  // Waits for the server to have handled every request so far; 0 when none failed.
  int error() {
    XSync(display_, False);
    return trappedError;
  }

 private:
  Display* display_;
  int (*previous_)(Display*, XErrorEvent*) = nullptr;
};

Display* openDisplay(const std::string& name) {
  Display* display = XOpenDisplay(name.c_str());
  if (!display) throw Error("cannot open a second connection to the X display '" + name + "'");
  return display;
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// One channel of a pixel, by the visual's mask, scaled to 8 bits (a 16-bit screen's
// channels have 5 or 6).
std::uint8_t channel(unsigned long pixel, unsigned long mask) {
  if (mask == 0) return 0;
  while ((mask & 1ul) == 0) {
    mask >>= 1;
    pixel >>= 1;
  }
  return std::uint8_t((pixel & mask) * 255ul / mask);
}

// The window's attributes, or a one-line error naming `purpose` (the window is gone).
XWindowAttributes windowAttributes(Display* display, Window window, const char* purpose) {
  XWindowAttributes attributes{};
  ErrorTrap trap(display);
  if (!XGetWindowAttributes(display, window, &attributes) || trap.error() != 0)
    throw Error(std::string("cannot query the demo window ") + purpose);
  return attributes;
}

RgbaImage readWindow(Display* display, Window window, VkExtent2D extent) {
  const XWindowAttributes attributes = windowAttributes(display, window, "for a capture");
  const auto width = std::min<unsigned>(extent.width, unsigned(attributes.width));
  const auto height = std::min<unsigned>(extent.height, unsigned(attributes.height));
  XImage* image = nullptr;
  {
    ErrorTrap trap(display);
    image = XGetImage(display, window, 0, 0, width, height, AllPlanes, ZPixmap);
    if (trap.error() != 0 || !image) {
      if (image) XDestroyImage(image);
      throw Error("the X server refused to read back the demo window");
    }
  }
  RgbaImage rgba;
  rgba.width = width;
  rgba.height = height;
  rgba.pixels.resize(std::size_t(width) * height * 4);
  for (unsigned y = 0; y < height; ++y)
    for (unsigned x = 0; x < width; ++x) {
      const unsigned long pixel = XGetPixel(image, int(x), int(y));
      std::uint8_t* out = &rgba.pixels[(std::size_t(y) * width + x) * 4];
      out[0] = channel(pixel, image->red_mask);
      out[1] = channel(pixel, image->green_mask);
      out[2] = channel(pixel, image->blue_mask);
      out[3] = 255;
    }
  XDestroyImage(image);
  return rgba;
}

}  // namespace

RgbaImage captureX11Window(const X11Target& target, VkExtent2D extent) {
  Display* display = openDisplay(target.display);
  try {
    RgbaImage image = readWindow(display, target.window, extent);
    XCloseDisplay(display);
    return image;
  } catch (...) {
    XCloseDisplay(display);
    throw;
  }
}

struct ShmPresenter::Connection {
  Display* display = nullptr;
  Window window = 0;
  GC gc = nullptr;
  Visual* visual = nullptr;
  int depth = 0;
  int completionEvent = 0;

  ~Connection() {
    if (gc) XFreeGC(display, gc);
    if (display) XCloseDisplay(display);
  }
};

// One shared segment and the device-visible buffer the frame is copied into first (the
// device cannot write the segment itself without VK_EXT_external_memory_host; the copy
// between them is 0.4 ms at 1280x720 and runs while the device renders).
struct ShmPresenter::Image {
  Display* display = nullptr;
  XShmSegmentInfo segment{};
  XImage* image = nullptr;
  bool attached = false;
  bool drawing = false;  // sent; the server's completion event not yet seen
  Buffer buffer;

  ~Image() {
    if (attached) {
      XSync(display, False);  // the server's last read of the segment is done
      XShmDetach(display, &segment);
      XSync(display, False);
    }
    if (image) {
      image->data = nullptr;  // shmat's memory, not malloc's
      XDestroyImage(image);
    }
    if (segment.shmaddr && segment.shmaddr != reinterpret_cast<char*>(-1)) shmdt(segment.shmaddr);
  }
};

ShmPresenter::ShmPresenter(const Context& context, const X11Target& target, std::uint32_t frames)
    : context_(context), x_(std::make_unique<Connection>()), frames_(frames) {
  x_->display = openDisplay(target.display);
  x_->window = target.window;
  int major = 0, minor = 0;
  Bool pixmaps = False;
  if (!XShmQueryVersion(x_->display, &major, &minor, &pixmaps))
    throw Error("the X server has no MIT-SHM extension");
  const XWindowAttributes attributes = windowAttributes(x_->display, x_->window, "to present");
  const Visual* visual = attributes.visual;
  if (attributes.depth != 24 || visual->red_mask != 0xff0000 || visual->green_mask != 0xff00 ||
      visual->blue_mask != 0xff)
    throw Error("the window's visual is not 24-bit BGRX (depth " +
                std::to_string(attributes.depth) + ")");
  x_->visual = attributes.visual;
  x_->depth = attributes.depth;
  XGCValues values{};
  values.graphics_exposures = False;  // no NoExpose event after every put
  x_->gc = XCreateGC(x_->display, x_->window, GCGraphicsExposures, &values);
  x_->completionEvent = XShmGetEventBase(x_->display) + ShmCompletion;
  resize({1, 1});  // proves a segment can be shared (a remote server cannot attach one)
}

ShmPresenter::~ShmPresenter() {
  images_.clear();  // before the connection they were attached on
}

VkBuffer ShmPresenter::buffer(std::uint32_t index) const {
  return images_.at(index)->buffer.get();
}

void ShmPresenter::resize(VkExtent2D extent) {
  images_.clear();
  extent_ = extent;
  for (std::uint32_t i = 0; i < frames_; ++i) {
    auto image = std::make_unique<Image>();
    image->display = x_->display;
    image->image = XShmCreateImage(x_->display, x_->visual, unsigned(x_->depth), ZPixmap, nullptr,
                                   &image->segment, extent.width, extent.height);
    if (!image->image) throw Error("cannot create an MIT-SHM image");
    if (image->image->bits_per_pixel != 32 || image->image->byte_order != LSBFirst)
      throw Error("the X server's 24-bit images are not 32-bit little-endian pixels");
    const std::size_t bytes = std::size_t(image->image->bytes_per_line) * extent.height;
    image->segment.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
    if (image->segment.shmid < 0)
      throw Error("cannot create a shared memory segment of " + std::to_string(bytes) +
                  " bytes: " + std::strerror(errno));
    image->segment.shmaddr = static_cast<char*>(shmat(image->segment.shmid, nullptr, 0));
    const int mapError = errno;
    image->image->data = image->segment.shmaddr;
    image->segment.readOnly = True;
    int attachError = 0;
    if (image->segment.shmaddr != reinterpret_cast<char*>(-1)) {
      ErrorTrap trap(x_->display);
      XShmAttach(x_->display, &image->segment);
      attachError = trap.error();  // waits until the server has attached it
    }
    // Removed once both sides hold it, freed when the last one detaches: from here on a
    // crash leaves no segment behind.
    shmctl(image->segment.shmid, IPC_RMID, nullptr);
    if (image->segment.shmaddr == reinterpret_cast<char*>(-1))
      throw Error(std::string("cannot map a shared memory segment: ") + std::strerror(mapError));
    if (attachError != 0)
      throw Error("the X server cannot attach shared memory (is it on another machine?)");
    image->attached = true;
    image->buffer = createBuffer(context_, VkDeviceSize(extent.width) * extent.height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    images_.push_back(std::move(image));
  }
}

void ShmPresenter::waitUntilDrawn(Image& image) {
  // A put the server refused sends no completion (its error goes to Xlib's handler): a
  // bounded wait, so that nothing can make the loop hang here.
  constexpr int kTimeoutMilliseconds = 10000;
  while (image.drawing) {
    if (XPending(x_->display) == 0) {
      pollfd descriptor{.fd = ConnectionNumber(x_->display), .events = POLLIN, .revents = 0};
      if (poll(&descriptor, 1, kTimeoutMilliseconds) == 0)
        throw Error("the X server has not drawn a frame in 10 s");
      continue;
    }
    XEvent event;
    XNextEvent(x_->display, &event);  // this connection selects no input: only completions
    if (event.type != x_->completionEvent) continue;
    const auto& completion = reinterpret_cast<const XShmCompletionEvent&>(event);
    for (const std::unique_ptr<Image>& other : images_)
      if (other->segment.shmseg == completion.shmseg) other->drawing = false;
  }
}

ShmPresenter::Timings ShmPresenter::present(std::uint32_t index) {
  Image& image = *images_.at(index);
  Timings timings;
  const auto start = std::chrono::steady_clock::now();
  waitUntilDrawn(image);
  timings.waitMilliseconds = millisecondsSince(start);

  const auto send = std::chrono::steady_clock::now();
  const std::size_t row = std::size_t(extent_.width) * 4;
  const auto* source = static_cast<const char*>(image.buffer.mapped);
  for (std::uint32_t y = 0; y < extent_.height; ++y)
    std::memcpy(image.segment.shmaddr + std::size_t(y) * image.image->bytes_per_line,
                source + y * row, row);
  XShmPutImage(x_->display, x_->window, x_->gc, image.image, 0, 0, 0, 0, extent_.width,
               extent_.height, True);
  XFlush(x_->display);
  image.drawing = true;
  timings.sendMilliseconds = millisecondsSince(send);
  return timings;
}

RgbaImage ShmPresenter::capture(VkExtent2D extent) {
  // Requests on one connection are handled in order: the read sees every put before it.
  return readWindow(x_->display, x_->window, extent);
}

}  // namespace celvk
