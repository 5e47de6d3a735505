// celvk-render: headless render of one model to a PNG. Thin: parse flags, build the
// scene, let the engine render it, write the file, print its path.
// SIGINT and SIGTERM stop a run at the next frame: one line, exit code 128 + signal, and no
// file written (a second signal kills at once; the output is still never half-written).
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <vector>

#include "apps/common/clip_choice.h"
#include "apps/common/output_path.h"
#include "apps/common/progress.h"
#include "apps/common/render_options.h"
#include "apps/common/render_profile.h"
#include "apps/common/render_scene.h"
#include "apps/common/validation_status.h"
#include "apps/render/sequence.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/out_of_memory.h"
#include "engine/core/pipeline_cache.h"
#include "engine/core/shader_module.h"
#include "engine/io/animated_image.h"
#include "engine/io/image_file.h"
#include "engine/io/model_info.h"
#include "engine/render/frame_loop.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/render/shading_pipelines.h"
#include "engine/render/shadow_pass.h"
#include "engine/render/side_by_side.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"

namespace {

volatile std::sig_atomic_t receivedSignal = 0;

extern "C" void onStopSignal(int signal) {
  receivedSignal = signal;
}

// One handler for the whole run; SA_RESETHAND restores the default action, so a second
// Ctrl-C ends the process without waiting for the frame.
void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// Thrown at the first check after a stop signal; unwinding waits for the frames in flight.
struct Interrupted {
  std::string when;
};

void stopIfSignalled(const std::string& when) {
  if (receivedSignal != 0) throw Interrupted{when};
}

// --compare A,B: one frame of each pipeline, side by side.
void renderCompare(const celvk::Context& context, const celvk::ShadingPipelines& pipelines,
                   celvk::GpuScene& gpuScene, const celvk::RenderScene& built,
                   const celvk::RenderOptions& options) {
  using namespace celvk;
  const RgbaImage image = renderSideBySide(context, pipelines, gpuScene, built.scene,
                                           {.levels = built.levels,
                                            .outline = built.outline,
                                            .toon = built.toon,
                                            .shadows = built.shadows},
                                           *options.compare, options.size);
  writePng(options.out, image);
  std::cout << std::filesystem::absolute(options.out).string() << "\n";
}

// --sequence: the clip's frames into a new folder or an animated file.
void renderClip(const celvk::Context& context, const celvk::ShadingPipelines& pipelines,
                celvk::GpuScene& gpuScene, celvk::RenderScene& built,
                const celvk::RenderOptions& options) {
  using namespace celvk;
  const ClipChoice clips = chooseClips(built.scene, options, built.turntable.has_value());
  Progress progress(std::cerr, progressStyleFor(options.quiet, STDERR_FILENO), "frame");
  const std::uint32_t frames =
      renderSequence(context, pipelines, gpuScene, built.scene, built.turntable, clips,
                     {.shading = built.shading,
                      .levels = built.levels,
                      .outline = built.outline,
                      .toon = built.toon,
                      .shadows = built.shadows},
                     options, [&](std::uint32_t done, std::uint32_t total) {
                       stopIfSignalled("after " + std::to_string(done) + " frames of the sequence");
                       progress.update(done, total);
                     });
  std::cout << std::filesystem::absolute(options.sequence).string() << " (" << frames
            << " frames)\n";
  if (animatedImageFormatFor(options.sequence) == AnimatedImageFormat::Gif && !options.quiet &&
      gifFrameDelay(options.fps) * options.fps != 100) {
    char played[16];
    std::snprintf(played, sizeof(played), "%.3g", 100.0 / gifFrameDelay(options.fps));
    std::cerr << "celvk-render: note: a GIF's frame delays are hundredths of a second, so "
              << options.fps << " fps plays at " << played
              << " fps (10, 20, 25 and 50 play exactly)\n";
  }
}

// The frames of one picture (and the profile's), then the PNG.
void renderFrames(const celvk::Context& context, const celvk::ShadingPipelines& pipelines,
                  celvk::GpuScene& gpuScene, const celvk::RenderScene& built,
                  const celvk::RenderOptions& options) {
  using namespace celvk;
  const Scene& scene = built.scene;
  Renderer renderer(context, pipelines, options.size);
  const FrameSettings settings{.shading = built.shading,
                               .levels = built.levels,
                               .outline = built.outline,
                               .toon = built.toon,
                               .shadows = built.shadows};
  FrameLoop loop(context, kFramesInFlight);
  if (!options.profile.empty() && !loop.profiler().enabled())
    std::cerr << "celvk-render: " << loop.profiler().disabledReason() << "\n";
  stopIfSignalled("before the first frame");
  const std::uint32_t totalFrames = options.warmup + options.frames;
  const FrameLoopResult frames =
      loop.run(renderer, gpuScene, scene, settings,
               {.warmupFrames = options.warmup,
                .measuredFrames = options.frames,
                .readback = Readback::EveryFrame},
               [&](std::uint32_t done, std::uint32_t) {
                 if (done < totalFrames)
                   stopIfSignalled("after " + std::to_string(done) + " of " +
                                   std::to_string(totalFrames) + " frames");
               });
  stopIfSignalled("after the last frame, before writing");
  writePng(options.out, frames.image);
  std::cout << std::filesystem::absolute(options.out).string() << "\n";
  if (!options.profile.empty()) {
    writeProfile(options.profile, makeRenderProfile(context, loop, options, settings,
                                                    gpuScene.triangleCount(), frames));
    std::cout << std::filesystem::absolute(options.profile).string() << "\n";
  }
}

int run(const celvk::RenderOptions& options) {
  using namespace celvk;
  // An unwritable output is refused before any time goes into the render.
  if (options.sequence.empty())
    checkWritableOutput("--out", options.out);
  else
    checkSequenceTarget(options);
  if (!options.profile.empty()) checkWritableOutput("--profile", options.profile);

  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = contextOptions.validation || options.validation;
  if (!options.device.empty()) contextOptions.deviceSelector = options.device;
  if (options.pipelineCache) contextOptions.pipelineCacheFolder = defaultPipelineCacheFolder();
  Context context(contextOptions);
  validateExtent(context, options.size);

  // With --compare each half is framed for its own aspect.
  const float width =
      options.compare ? float(halfWidths(options.size.width)[0]) : float(options.size.width);
  const float aspect = width / float(options.size.height);
  RenderScene built = buildRenderScene(options, aspect);
  for (const std::string& warning : built.warnings)
    std::cerr << "celvk-render: warning: " << warning << "\n";
  const Scene& scene = built.scene;
  // Face shadows are the cel pipelines' (a debug view draws with cel): say where one is not.
  const std::vector<Shading> drawn =
      options.compare ? std::vector<Shading>(options.compare->begin(), options.compare->end())
                      : std::vector<Shading>{built.shading};
  for (const Shading shading : drawn)
    if (!scene.faceShadows.empty() && !takesToonOptions(shading) &&
        built.toon.debugView == DebugView::None && !options.quiet)
      std::cerr << "celvk-render: note: the " << shadingName(shading)
                << " pipeline draws faces by their normals; face shadows are drawn by cel and "
                   "cel-pixel\n";

  // A picture draws one or two of the pipelines: each is built when first drawn, but
  // before the first timed frame when --profile runs without warm-up frames (except the
  // shadow variants, always made when first drawn: with --shadows that frame includes them).
  const bool timedFromTheFirstFrame = !options.profile.empty() && options.warmup == 0;
  ShadingPipelines pipelines(
      context, resolveShaderDirectory(options.shaderDir), {}, false, {toonFeatures(built.toon)},
      timedFromTheFirstFrame ? PipelineBuild::UpFront : PipelineBuild::OnFirstUse);
  if (built.shadows.enabled) {
    // What the device cannot do is refused before anything is drawn or written.
    try {
      validateShadowSettings(context, pipelines.formats().shadowDepth, built.shadows);
    } catch (const Error& error) {
      throw Error((options.scene.empty() ? std::string("--shadows")
                                         : options.scene + ": shadows (or --shadows)") +
                  ": " + error.what());
    }
    if (timedFromTheFirstFrame)
      pipelines.addShadowVariants(resolveShaderDirectory(options.shaderDir));
  }
  GpuScene gpuScene(context, pipelines, scene, kFramesInFlight);
  // Per pixel: the colour (4 bytes), depth (4) and normal-depth (8) targets, the read-back
  // buffer and the image it fills (4 each), and the PNG encoder's copy (about 4).
  const std::uint64_t pixels = std::uint64_t(options.size.width) * options.size.height;
  explainOutOfMemory("rendering a " + std::to_string(options.size.width) + "x" +
                         std::to_string(options.size.height) + " image",
                     "about " + formatBytes(28 * pixels), [&] {
                       if (options.compare)
                         renderCompare(context, pipelines, gpuScene, built, options);
                       else if (!options.sequence.empty())
                         renderClip(context, pipelines, gpuScene, built, options);
                       else
                         renderFrames(context, pipelines, gpuScene, built, options);
                     });
  context.savePipelineCache();
  return validationStatus(context, "celvk-render");
}

}  // namespace

int main(int argc, char** argv) {
  installStopHandlers();
  try {
    const celvk::RenderOptions options =
        celvk::parseRenderOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << celvk::renderUsage();
      return 0;
    }
    if (!options.info.empty()) {  // no device needed
      std::cout << celvk::describeModelFile(options.info);
      return 0;
    }
    return run(options);
  } catch (const Interrupted& interrupted) {
    std::cerr << "celvk-render: interrupted by SIG" << sigabbrev_np(receivedSignal) << " "
              << interrupted.when << "; no file written\n";
    return 128 + receivedSignal;
  } catch (const celvk::UsageError& error) {
    std::cerr << "celvk-render: " << error.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Last resort: what allocates in proportion to the input says what it needed itself
    // (core/out_of_memory.h); this line allocates nothing.
    std::cerr << "celvk-render: out of memory (try a smaller --size, --detail or model)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "celvk-render: " << error.what() << "\n";
    return 1;
  }
}
