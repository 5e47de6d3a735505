// celvk-soak: a long headless run that keeps changing what it renders, to find leaks and
// state that only goes wrong after thousands of frames. Every segment of a few frames
// changes the pipeline, M, the outline (Sobel or hull) and wireframe; every second segment the
// model (a new GpuScene), every third the render size (a new Renderer and scene), every seventh the
// frame loop.
//
// Two passes over the same segments, each with a Context of its own:
//   validated: the validation layer with synchronization validation; zero messages allowed.
//   memory:    no layer; resident memory over the last 240 segments (one cycle of models
//              and sizes; median) may exceed that over the 240 after the warm-up by less
//              than 1 MiB. (The layer's own bookkeeping grows with every
//              resource created: about 10 KiB per segment with synchronization validation
//              in the Debian 12 layer, 1.3.239, so it is measured but not judged in the
//              validated pass.) Resident memory is read after malloc_trim(0), which only
//              returns pages glibc holds free, so the figure is memory in use.
// In both, the live Vulkan object counts (core/live_objects.h) must be back at their
// starting value once the last scene, renderer and loop are gone. Exit code 0 when every
// check passes; otherwise one line per failure on stderr and exit code 1.
// Usage: celvk-soak [--frames N (default 10000)] [--segment K (default 4)]
//                   [--pass validated|memory|both (default both)] [--quiet]
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/common/render_options.h"
#include "apps/common/render_scene.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/live_objects.h"
#include "engine/core/shader_module.h"
#include "engine/render/frame_loop.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/render/shading_pipelines.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CELVK_SOAK_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CELVK_SOAK_UNDER_ASAN 1
#endif

namespace celvk {
namespace {

// AddressSanitizer keeps freed memory in its quarantine (256 MiB), so resident memory says
// nothing there; LeakSanitizer checks for leaks instead.
#ifdef CELVK_SOAK_UNDER_ASAN
constexpr bool kJudgeResidentMemory = false;
#else
constexpr bool kJudgeResidentMemory = true;
#endif

struct SoakOptions {
  std::uint32_t frames = 10000;
  std::uint32_t segment = 4;
  bool quiet = false;
  bool validatedPass = true;
  bool memoryPass = true;
};

SoakOptions parse(int argc, char** argv) {
  SoakOptions options;
  auto number = [&](int& i, const char* flag) -> std::uint32_t {
    if (i + 1 >= argc) throw Error(std::string(flag) + ": missing value");
    const std::string text = argv[++i];
    std::size_t used = 0;
    unsigned long value = 0;
    try {
      value = std::stoul(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || value < 1 || value > 100000000)
      throw Error(std::string(flag) + ": expected a whole number from 1 to 100000000, got '" +
                  text + "'");
    return static_cast<std::uint32_t>(value);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--frames")
      options.frames = number(i, "--frames");
    else if (flag == "--segment")
      options.segment = number(i, "--segment");
    else if (flag == "--quiet")
      options.quiet = true;
    else if (flag == "--pass" && i + 1 < argc) {
      const std::string pass = argv[++i];
      if (pass != "validated" && pass != "memory" && pass != "both")
        throw Error("--pass: expected validated, memory or both, got '" + pass + "'");
      options.validatedPass = pass != "memory";
      options.memoryPass = pass != "validated";
    } else
      throw Error("unknown flag '" + flag +
                  "' (flags: --frames N, --segment K, --pass validated|memory|both, --quiet)");
  }
  return options;
}

long residentBytes() {
  malloc_trim(0);  // hand back pages glibc holds free: what stays is memory in use
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * ::sysconf(_SC_PAGESIZE);
}

// The models cycled through: the four built-ins and small files with textures, vertex
// colours, several materials and node hierarchies.
std::vector<std::string> soakModels() {
  const std::string data = CELVK_TEST_DATA_DIR;
  return {"builtin:sphere", data + "/gltf/colors_texcoords.gltf",
          "builtin:torus",  data + "/obj/materials.obj",
          "builtin:cube",   data + "/gltf/nodes.gltf",
          "builtin:knot",   data + "/gltf/materials.gltf"};
}

constexpr VkExtent2D kSizes[] = {{64, 64}, {96, 48}, {48, 96}, {80, 60}, {33, 17}};

struct Segment {
  std::size_t model;
  std::size_t size;
  FrameSettings settings;
  bool newLoop;
};

// One whole cycle of models (every 2 segments, 8 models) and sizes (every 3, 5 sizes).
constexpr std::size_t kResidentWindow = 240;

long median(const std::vector<long>& samples, std::size_t begin, std::size_t end) {
  if (begin >= end) return samples.empty() ? 0 : samples.back();
  std::vector<long> part(samples.begin() + long(begin), samples.begin() + long(end));
  std::nth_element(part.begin(), part.begin() + long(part.size() / 2), part.end());
  return part[part.size() / 2];
}

Segment segmentAt(std::uint32_t index, std::size_t modelCount, bool wireframe) {
  Segment segment{};
  segment.model = (index / 2) % modelCount;
  segment.size = (index / 3) % std::size(kSizes);
  segment.newLoop = index % 7 == 0;
  FrameSettings& settings = segment.settings;
  settings.shading = kShadings[index % kShadings.size()].shading;
  settings.levels = 1 + (index * 3) % 8;
  settings.outline.enabled = (index / 2) % 2 == 1;
  settings.outline.widthPixels = 1.0f + float(index % 3);
  settings.outline.maskOnly = index % 11 == 5;
  // The inverted hull every third outlined segment, in world units every other time.
  settings.outline.mode = index % 3 == 1 ? OutlineMode::Hull : OutlineMode::Sobel;
  settings.outline.widthUnits =
      index % 4 < 2 ? OutlineWidthUnits::Pixels : OutlineWidthUnits::World;
  settings.outline.widthWorld = 0.01f + 0.01f * float(index % 5);
  settings.wireframe = wireframe && index % 13 == 6;
  settings.cullBackFaces = index % 5 != 4;
  return segment;
}

// One pass; returns whether its checks held.
bool runPass(const SoakOptions& options, bool validated) {
  const std::string pass = validated ? "validated" : "memory";
  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = validated;
  contextOptions.synchronizationValidation = true;
  // Keeping freed memory (core/cpu_driver_memory.h) leaves the top of glibc's thread
  // arenas resident, which malloc_trim(0) never returns: resident memory would then show
  // the allocator's cache (it moved by 0.1-3 MiB from run to run), not leaks. glibc's
  // defaults make the figure memory in use; the setting is process-wide, so both passes.
  contextOptions.keepFreedMemoryOnCpuDevice = false;
  Context context(contextOptions);
  const ShadingPipelines pipelines(context, resolveShaderDirectory(), {},
                                   context.wireframeSupported());
  const LiveObjectCounts start = liveObjectCounts();

  const std::vector<std::string> models = soakModels();
  const std::uint32_t segments = (options.frames + options.segment - 1) / options.segment;
  // Warm-up: every model, size and setting has been used at least once, and allocator
  // pools have reached their working size.
  // 250 segments at least: with fewer, a 2,000-frame run once still grew 2.3 MiB while
  // allocator pools were filling; from 250 on, runs of 10,000 frames stay within +-0.7 MiB.
  const std::uint32_t warmupSegments =
      std::min<std::uint32_t>(std::max<std::uint32_t>(segments / 10, 250), segments / 2);

  std::optional<std::size_t> sceneModel, rendererSize;
  std::unique_ptr<RenderScene> built;
  std::unique_ptr<GpuScene> gpuScene;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<FrameLoop> loop;
  long lastResident = 0, peakResident = 0;
  std::vector<long> residentSamples;  // after each segment
  LiveObjectCounts peak = start;
  std::uint32_t framesDone = 0, sceneBuilds = 0, rendererBuilds = 0, loopBuilds = 0;
  const auto began = std::chrono::steady_clock::now();

  for (std::uint32_t index = 0; index < segments; ++index) {
    const Segment segment = segmentAt(index, models.size(), pipelines.hasWireframe());
    const VkExtent2D size = kSizes[segment.size];
    // Nothing is in flight between segments (FrameLoop::run drains its slots), so the old
    // objects may die here (house rule 3).
    if (segment.newLoop || !loop) {
      loop.reset();
      loop = std::make_unique<FrameLoop>(context, kFramesInFlight);
      ++loopBuilds;
    }
    if (sceneModel != segment.model || rendererSize != segment.size) {
      // Framing depends on the aspect, so a new size rebuilds the scene as well.
      RenderOptions renderOptions;
      renderOptions.model = models[segment.model];
      renderOptions.detail = 16;
      renderOptions.size = size;
      auto next = std::make_unique<RenderScene>(
          buildRenderScene(renderOptions, float(size.width) / float(size.height)));
      gpuScene.reset();
      built = std::move(next);
      gpuScene = std::make_unique<GpuScene>(context, pipelines, built->scene, kFramesInFlight);
      sceneModel = segment.model;
      ++sceneBuilds;
    }
    if (rendererSize != segment.size) {
      renderer.reset();
      renderer = std::make_unique<Renderer>(context, pipelines, size);
      rendererSize = segment.size;
      ++rendererBuilds;
    }
    const std::uint32_t frames = std::min(options.segment, options.frames - framesDone);
    const FrameLoopResult result =
        loop->run(*renderer, *gpuScene, built->scene, segment.settings,
                  {.measuredFrames = frames,
                   .readback = index % 2 == 0 ? Readback::EveryFrame : Readback::LastFrame});
    if (result.image.width != size.width || result.image.height != size.height)
      throw Error("segment " + std::to_string(index) + ": the picture has the wrong size");
    framesDone += frames;

    const LiveObjectCounts now = liveObjectCounts();
    peak.handles = std::max(peak.handles, now.handles);
    peak.allocations = std::max(peak.allocations, now.allocations);
    peak.allocatedBytes = std::max(peak.allocatedBytes, now.allocatedBytes);
    lastResident = residentBytes();
    peakResident = std::max(peakResident, lastResident);
    residentSamples.push_back(lastResident);
    if (!options.quiet && (index + 1) % std::max<std::uint32_t>(segments / 10, 1) == 0)
      std::cerr << "celvk-soak: " << pass << " pass: " << framesDone << " / " << options.frames
                << " frames, resident " << lastResident / 1024 << " KiB, live handles "
                << now.handles << "\n";
  }
  loop.reset();
  renderer.reset();
  gpuScene.reset();
  built.reset();
  const LiveObjectCounts end = liveObjectCounts();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  // Resident memory depends on which model and size are current, so single samples are
  // noisy (+-2 MiB): compare medians over one whole cycle of models and sizes right after
  // the warm-up and at the end.
  const std::size_t window = std::min<std::size_t>(
      kResidentWindow,
      (residentSamples.size() - std::min<std::size_t>(warmupSegments, residentSamples.size())) / 2);
  const long warmupResident = median(residentSamples, warmupSegments, warmupSegments + window);
  const long endResident =
      median(residentSamples, residentSamples.size() - window, residentSamples.size());
  const long growth = endResident - warmupResident;
  const unsigned messages = context.validationCounters().total();
  std::cout << pass << " pass: frames " << framesDone << " in " << segments << " segments of "
            << options.segment << " (" << seconds << " s); scenes built " << sceneBuilds
            << ", renderers " << rendererBuilds << ", frame loops " << loopBuilds << "\n"
            << pass << " pass: resident (median of " << window << " segments) after the warm-up ("
            << warmupSegments << " segments) " << warmupResident / 1024 << " KiB, at the end "
            << endResident / 1024 << " KiB, growth " << growth / 1024 << " KiB (" << growth
            << " bytes), peak " << peakResident / 1024 << " KiB"
            << (validated               ? " (not judged: the layer's)"
                : !kJudgeResidentMemory ? " (not judged under AddressSanitizer)"
                                        : "")
            << "\n"
            << pass << " pass: live Vulkan handles: start " << start.handles << ", peak "
            << peak.handles << ", end " << end.handles << "; memory allocations: start "
            << start.allocations << " (" << start.allocatedBytes << " bytes), peak "
            << peak.allocations << " (" << peak.allocatedBytes << " bytes), end " << end.allocations
            << " (" << end.allocatedBytes << " bytes)\n";
  if (validated) std::cout << pass << " pass: validation messages " << messages << "\n";

  bool ok = true;
  if (!validated && kJudgeResidentMemory && growth >= 1024 * 1024) {
    std::cerr << "celvk-soak: FAIL: memory pass: resident memory grew by " << growth / 1024
              << " KiB after the warm-up (limit 1024 KiB)\n";
    ok = false;
  }
  if (end != start) {
    std::cerr << "celvk-soak: FAIL: " << pass
              << " pass: live Vulkan objects did not return to the start: handles " << start.handles
              << " -> " << end.handles << ", allocations " << start.allocations << " -> "
              << end.allocations << "\n";
    ok = false;
  }
  if (validated && messages != 0) {
    std::cerr << "celvk-soak: FAIL: validated pass: " << messages << " validation message(s)\n";
    ok = false;
  }
  return ok;
}

int runSoak(const SoakOptions& options) {
  bool ok = true;
  if (options.validatedPass) ok = runPass(options, true) && ok;
  if (options.memoryPass) ok = runPass(options, false) && ok;
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace celvk

int main(int argc, char** argv) {
  try {
    return celvk::runSoak(celvk::parse(argc, argv));
  } catch (const std::exception& error) {
    std::cerr << "celvk-soak: " << error.what() << "\n";
    return 2;
  }
}
