// celvk-render: headless render of one model to a PNG. Thin: parse flags, build the
// scene, let the engine render it, write the file, print its path.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "common/output_path.h"
#include "core/check.h"
#include "core/context.h"
#include "core/shader_module.h"
#include "render/gpu_scene.h"
#include "render/frame_loop.h"
#include "render/render_options.h"
#include "render/render_profile.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "render/shading_pipelines.h"
#include "scene/builtin_meshes.h"
#include "scene/builtin_scene.h"

namespace {

// Refuse an unwritable output before spending time on the render.
void checkWritable(const std::filesystem::path& out) {
  const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : ".";
  if (!std::filesystem::is_directory(folder))
    throw celvk::UsageError("--out: folder " + folder.string() + " does not exist");
  if (std::filesystem::is_directory(out))
    throw celvk::UsageError("--out: " + out.string() + " is a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw celvk::UsageError("--out: folder " + folder.string() + " is not writable");
}

int run(const celvk::RenderOptions& options) {
  using namespace celvk;
  checkWritable(options.out);
  if (!options.profile.empty()) checkWritableOutput("--profile", options.profile);

  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = contextOptions.validation || options.validation;
  if (!options.device.empty()) contextOptions.deviceSelector = options.device;
  Context context(contextOptions);
  validateExtent(context, options.size);

  const float aspect = float(options.size.width) / float(options.size.height);
  RenderScene built = buildRenderScene(options, aspect);
  for (const std::string& warning : built.warnings) std::cerr << "celvk-render: warning: " << warning << "\n";
  const Scene& scene = built.scene;

  const ShadingPipelines pipelines(context, resolveShaderDirectory(options.shaderDir), {});
  GpuScene gpuScene(context, pipelines, scene, kFramesInFlight);
  Renderer renderer(context, pipelines, options.size);
  const FrameSettings settings{
      .shading = built.shading, .levels = built.levels, .outline = built.outline};
  FrameLoop loop(context, kFramesInFlight);
  if (!options.profile.empty() && !loop.profiler().enabled())
    std::cerr << "celvk-render: " << loop.profiler().disabledReason() << "\n";
  const FrameLoopResult frames = loop.run(renderer, gpuScene, scene, settings,
                                          {.warmupFrames = options.warmup,
                                           .measuredFrames = options.frames,
                                           .readback = Readback::EveryFrame});
  writePng(options.out, frames.image);
  std::cout << std::filesystem::absolute(options.out).string() << "\n";
  if (!options.profile.empty()) {
    writeProfile(options.profile,
                 makeRenderProfile(context, loop, options, settings, gpuScene.triangleCount(),
                                   frames));
    std::cout << std::filesystem::absolute(options.profile).string() << "\n";
  }
  if (context.validationCounters().total() > 0) {
    std::cerr << "celvk-render: " << context.validationCounters().total()
              << " Vulkan validation message(s)\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const celvk::RenderOptions options =
        celvk::parseRenderOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << celvk::renderUsage();
      return 0;
    }
    return run(options);
  } catch (const celvk::UsageError& error) {
    std::cerr << "celvk-render: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "celvk-render: " << error.what() << "\n";
    return 1;
  }
}
