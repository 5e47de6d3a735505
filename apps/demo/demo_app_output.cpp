// What the demo shows and writes beside the frame: the tuning overlay's frame and what its
// buttons ask for, saved scenes, screenshots, captures and recordings, the window title,
// the benchmark report.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "apps/common/output_path.h"
#include "apps/common/process_memory.h"
#include "apps/demo/demo_app_private.h"
#include "engine/core/check.h"
#include "engine/io/image_file.h"
#include "engine/io/scene_face_shadow.h"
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

RgbaImage DemoApp::readbackViews() const {
  RgbaImage image = views_.front().renderer->readbackImage();
  if (views_.size() == 2) image = joinSideBySide(image, views_[1].renderer->readbackImage());
  return image;
}

void DemoApp::writeScreenshot(const std::string& path) {
  writePng(path, readbackViews());
  std::cout << "celvk-demo: screenshot " << std::filesystem::absolute(path).string() << "\n"
            << std::flush;
}

void DemoApp::buildOverlay() {
  overlayInfo_.presentPath = presentDescription();
  overlayInfo_.animation = controller_.animationStatus();
  overlayInfo_.recording = recordingStatus();
  const OverlayRequests requests = overlay_.build(controller_, overlayInfo_, presentExtent());
  materialsEdited_ = materialsEdited_ || requests.materialsChanged;
  if (requests.rampFile) loadToonLookup(*requests.rampFile, true);
  if (requests.xtoonFile) loadToonLookup(*requests.xtoonFile, false);
  if (requests.faceShadowFile) loadFaceShadow(*requests.faceShadowFile);
  if (requests.record) startRecording(*requests.record);
  if (requests.action) onAction(*requests.action);
}

// Record starts the clock at 0 (the clip from its start, the turntable from the camera as
// it is) and writes the state as a scene file beside the recording, so that celvk-render
// --scene with it renders the same frames (docs/sharing.md).
void DemoApp::startRecording(const RecordRequest& request) {
  try {
    if (recording_)
      throw Error("record: a recording is running already (" + recordingStatus() + ")");
    if (!(request.seconds > 0.0f && request.seconds <= 3600.0f))
      throw Error("record: the length must be in (0, 3600] seconds");
    if (request.fps < 1 || request.fps > 240)
      throw Error("record: the frame rate must be in 1..240");
    std::filesystem::path path = request.path;
    if (path.empty()) {
      char name[64];
      std::snprintf(name, sizeof(name), "celvk-recording-%04u.%s", recordingCount_++,
                    request.webp ? "webp" : "gif");
      path = std::filesystem::path(options_.screenshotDir) / name;
    }
    if (!animatedImageFormatFor(path))
      throw Error("record: " + path.string() + " is not a " + animatedImageExtensions() + " file");
    checkWritableOutput("record", path);  // the folder exists and is writable
    Recording recording{.path = path,
                        .scene = std::filesystem::path(path).replace_extension(".scene.json"),
                        .fps = request.fps,
                        .frames = std::max<std::uint32_t>(
                            1, std::uint32_t(std::lround(double(request.seconds) * request.fps))),
                        .taken = 0,
                        .writer = nullptr};
    controller_.startClockAt0();
    writeSceneFile(recording.scene, demoSceneContents(controller_, sources_));
    overlay_.setRecordMessage("recording " + std::filesystem::absolute(path).string());
    recording_ = std::move(recording);
  } catch (const std::exception& error) {
    std::cerr << "celvk-demo: " << error.what() << "\n" << std::flush;
    overlay_.setRecordMessage(error.what());
  }
}

// The frame just read back (renderFrame waited for it), as a screenshot would be.
void DemoApp::takeRecordingFrame() {
  Recording& recording = *recording_;
  try {
    const RgbaImage image = readbackViews();
    if (!recording.writer)
      recording.writer = std::make_unique<AnimatedImageWriter>(
          recording.path, *animatedImageFormatFor(recording.path), image.width, image.height,
          AnimatedImageSettings{.fps = recording.fps});
    if (image.width != recording.writer->width() || image.height != recording.writer->height())
      return abandonRecording("the window was resized");
    recording.writer->add(image);
    if (++recording.taken < recording.frames) return;
    recording.writer->finish();
  } catch (const std::exception& error) {
    return abandonRecording(error.what());
  }
  const std::string written = std::filesystem::absolute(recording.path).string();
  std::cout << "celvk-demo: recording " << written << " (" << recording.frames << " frames at "
            << recording.fps << " fps; its scene "
            << std::filesystem::absolute(recording.scene).string() << ")\n"
            << std::flush;
  overlay_.setRecordMessage("recorded " + written);
  recording_.reset();
}

void DemoApp::abandonRecording(const std::string& why) {
  const Recording& recording = *recording_;
  const std::string line =
      "recording " + recording.path.string() + " stopped after " + std::to_string(recording.taken) +
      " of " + std::to_string(recording.frames) + " frames (" + why + "); no file written";
  std::cerr << "celvk-demo: " << line << "\n" << std::flush;
  overlay_.setRecordMessage(line);
  std::error_code ignored;
  std::filesystem::remove(recording.scene, ignored);  // it belonged to the recording alone
  recording_.reset();
}

std::string DemoApp::recordingStatus() const {
  if (!recording_) return {};
  return "recording " + std::to_string(recording_->taken) + "/" +
         std::to_string(recording_->frames) + " frames";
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
    gpuScene_->replaceToonLookups(scene);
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

// A face shadow map from the overlay's file field, on the model shown (its materials and axes
// kept when it has one already, else the defaults). Its material sets change, so the GPU
// scene is made again with no frame in flight: a stall of one upload, once per map.
void DemoApp::loadFaceShadow(const std::string& path) {
  try {
    if (path.empty()) throw Error("no file given for the face shadow map");
    const std::uint32_t model = controller_.state().model;
    if (sources_.models.at(model).size() > 1)
      throw Error("face shadows of a scene of several models are set in its file");
    Scene& scene = controller_.editScene();
    const FaceShadow* had = faceShadowOf(scene, model);
    Scene edited = scene;
    addFaceShadowMap(edited, had ? *had : defaultFaceShadow(scene, model), path);
    collectAll();
    auto rebuilt = std::make_unique<GpuScene>(context_, pipelines_, edited, kFramesInFlight);
    scene = std::move(edited);
    gpuScene_ = std::move(rebuilt);
    prefetchLikelyPipelines();
    overlay_.setFaceShadowMessage("loaded the face shadow map " + path);
  } catch (const Error& error) {
    std::cerr << "celvk-demo: " << error.what() << "\n" << std::flush;
    overlay_.setFaceShadowMessage(error.what());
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
