// What the demo shows and writes beside the frame: the tuning overlay's frame and what its
// buttons ask for, saved scenes, screenshots and captures, the window title, the benchmark
// report.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "apps/common/process_memory.h"
#include "apps/demo/demo_app_private.h"
#include "engine/core/check.h"
#include "engine/io/image_file.h"
#include "engine/io/scene_writer.h"
#include "engine/io/toon_lookup_file.h"
#include "engine/render/side_by_side.h"

namespace celvk {

// What the X server shows once this frame is presented: on the X11 path its own
// connection's read follows its put; the swapchain sends on GLFW's connection, so that one
// is synchronised first.
void DemoApp::writeCapture(const std::string& path) {
  const VkExtent2D extent = presentExtent();
  RgbaImage image;
  if (shm_) {
    image = shm_->capture(extent);
  } else {
    window_.syncWithServer();
    image = captureX11Window(window_.x11Target(), extent);
  }
  writePng(path, image);
  std::cout << "celvk-demo: capture " << std::filesystem::absolute(path).string() << "\n"
            << std::flush;
}

void DemoApp::writeScreenshot(const std::string& path) {
  RgbaImage image = views_.front().renderer->readbackImage();
  if (views_.size() == 2) image = joinSideBySide(image, views_[1].renderer->readbackImage());
  writePng(path, image);
  std::cout << "celvk-demo: screenshot " << std::filesystem::absolute(path).string() << "\n"
            << std::flush;
}

void DemoApp::buildOverlay() {
  overlayInfo_.presentPath = presentDescription();
  overlayInfo_.animation = controller_.animationStatus();
  const OverlayRequests requests = overlay_.build(controller_, overlayInfo_, presentExtent());
  materialsEdited_ = materialsEdited_ || requests.materialsChanged;
  if (requests.rampFile) loadToonLookup(*requests.rampFile, true);
  if (requests.xtoonFile) loadToonLookup(*requests.xtoonFile, false);
  if (requests.action) onAction(*requests.action);
}

// A ramp or X-Toon image from the overlay's file field, used at once (the band factor
// switches to it). The images are replaced between frames, with none in flight: a wait
// of at most two frames, once per file loaded.
void DemoApp::loadToonLookup(const std::string& path, bool ramp) {
  const char* what = ramp ? "ramp" : "X-Toon map";
  try {
    if (path.empty()) throw Error(std::string("no file given for the ") + what);
    Scene& scene = controller_.editScene();
    ToonLookup lookup = ramp ? readRampFile(path) : readXToonFile(path);
    collectAll();
    (ramp ? scene.toonRamp : scene.xtoonMap) = std::move(lookup);
    gpuScene_.replaceToonLookups(scene);
    ToonSettings& toon = controller_.editState().toon;
    if (ramp) {
      sources_.ramp = {std::filesystem::absolute(path), {}};
      toon.ramp = true;
      toon.xtoon.enabled = false;
    } else {
      sources_.xtoon = {std::filesystem::absolute(path), {}};
      toon.xtoon.enabled = true;
    }
    overlay_.setToonMessage(std::string("loaded the ") + what + " " + path);
  } catch (const Error& error) {
    std::cerr << "celvk-demo: " << error.what() << "\n" << std::flush;
    overlay_.setToonMessage(error.what());
  }
}

// Ctrl+S, the overlay's button and the script's save-scene: the file is written whole or
// not at all, its path printed and shown; a failure is one line on stderr and the panel.
void DemoApp::saveScene(const std::string& path) {
  try {
    if (path.empty()) throw Error("save scene: the file name is empty");
    writeSceneFile(path, demoSceneContents(controller_, sources_));
    const std::string saved = std::filesystem::absolute(path).string();
    std::cout << "celvk-demo: scene saved " << saved << "\n" << std::flush;
    overlay_.setSaveMessage("saved " + saved);
  } catch (const std::exception& error) {
    std::cerr << "celvk-demo: " << error.what() << "\n" << std::flush;
    overlay_.setSaveMessage(error.what());
  }
}

void DemoApp::updateTitle() {
  const Clock::time_point now = Clock::now();
  if (millisecondsBetween(lastTitle_, now) < 250.0) return;
  lastTitle_ = now;
  // The last 30 frames of the overlay's history.
  const std::size_t recent = std::min<std::size_t>(history_.size(), 30);
  std::vector<FrameTimes> frames(history_.end() - std::ptrdiff_t(recent), history_.end());
  std::ostringstream timings;
  for (const TimingSeries& series : timingSeries(frames)) {
    if (series.name == "interval") {
      timings << " " << std::fixed;
      timings.precision(1);
      timings << series.summary.median << " ms/frame";
    } else if (series.name == "scene" || series.name == "outline") {
      timings << " " << series.name << " ";
      timings.precision(1);
      timings << std::fixed << series.summary.median << " ms";
    }
  }
  window_.setTitle(
      "celvk-demo  " + controller_.statusLine(timings.str()) +
      (looks_.behind() ? "  (building its pipelines: showing the previous look)" : "") +
      (shaderError_.empty() ? "" : "  shader error: " + shaderError_));
}

void DemoApp::printBenchmark(double seconds) const {
  const std::vector<TimingSeries> series = timingSeries(measured_);
  const FrameSettings settings = controller_.frameSettings(controller_.state().shading);
  const VkExtent2D extent = shm_ || swapchain_ ? presentExtent() : VkExtent2D{};
  const std::string threads = lavapipeThreads();
  std::printf(
      "celvk-demo benchmark: %zu frames after %u warm-up, %ux%u, %s M=%u, outline %s, "
      "present %s, device %s, LP_NUM_THREADS=%s%s\n",
      measured_.size(), options_.render.warmup, extent.width, extent.height,
      std::string(shadingName(settings.shading)).c_str(), settings.levels,
      settings.outline.enabled ? "on" : "off", presentDescription().c_str(),
      context_.properties().deviceName, threads.empty() ? "unset" : threads.c_str(),
      context_.freedMemoryKept() ? ", malloc keeps freed memory" : "");
  std::printf(
      "  first frame %.2f s after the process started; peak resident memory %.0f MiB; %zu "
      "pipelines built, %zu queued\n",
      firstFrameSeconds_.value_or(0.0), peakResidentMiB(), pipelines_.builtCount(),
      pipelines_.queuedCount());
  std::printf("  %.1f frames per second (%zu frames in %.2f s)\n",
              seconds > 0.0 ? double(measured_.size()) / seconds : 0.0, measured_.size(), seconds);
  std::printf("  %-10s %-5s %10s %10s %10s %10s\n", "series", "clock", "median ms", "p95 ms",
              "mean ms", "max ms");
  for (const TimingSeries& s : series)
    std::printf("  %-10s %-5s %10.3f %10.3f %10.3f %10.3f\n", s.name.c_str(), s.clock.c_str(),
                s.summary.median, s.summary.p95, s.summary.mean, s.summary.max);
  std::fflush(stdout);
}

}  // namespace celvk
