// The windowed demo: the engine renders each view into images it owns (STYLE: headless
// first), and this loop copies them into the swapchain and presents, or on a software
// device into X11 shared-memory images (x11_present.h). Two frames in flight,
// each with its command buffer, fence, acquire semaphore and timestamp queries; swapchains
// and renderers replaced on resize are retired and destroyed once no frame in flight can
// use them (never a vkDeviceWaitIdle in the loop).
#pragma once

#include "apps/demo/demo_options.h"
#include "apps/demo/demo_scene.h"

namespace celvk {

class DemoWindow;

// SIGINT and SIGTERM end the loop as Escape does (exit code 128 + signal). Installed first
// thing in main, so a signal during start-up (pipeline creation) is not lost either.
void installDemoStopHandlers();

// Runs until Escape, the window's close button, the script's quit, --frames or the end of
// --benchmark. Returns the exit code: 1 if the validation layer reported anything.
int runWindowedDemo(const DemoOptions& options, DemoWindow& window, DemoScene scene);

}  // namespace celvk
