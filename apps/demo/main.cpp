// celvk-demo: the paper's interactive Scene in a window. Thin: parse flags, build the
// scene, open the window (or, without a display, render the compare figure headless),
// and hand over to the frame loop.
#include <filesystem>
#include <iostream>
#include <new>

#include "apps/common/output_path.h"
#include "apps/common/validation_status.h"
#include "apps/demo/demo_app.h"
#include "apps/demo/demo_options.h"
#include "apps/demo/demo_scene.h"
#include "apps/demo/demo_window.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/pipeline_cache.h"
#include "engine/core/shader_module.h"
#include "engine/io/image_file.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/shading_pipelines.h"
#include "engine/render/side_by_side.h"

namespace {

// No display: the paper's Results figure (gouraud | cel at M = 4 unless told otherwise).
int renderHeadless(const celvk::DemoOptions& options) {
  using namespace celvk;
  checkWritableOutput("--out", options.out);
  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = contextOptions.validation || options.render.validation;
  if (!options.render.device.empty()) contextOptions.deviceSelector = options.render.device;
  if (options.render.pipelineCache)
    contextOptions.pipelineCacheFolder = defaultPipelineCacheFolder();
  Context context(contextOptions);
  validateExtent(context, options.render.size);

  const VkExtent2D size = options.render.size;
  const float aspect = float(halfWidths(size.width)[0]) / float(size.height);
  DemoScene built = buildDemoScene(options, aspect);
  for (const std::string& warning : built.warnings)
    std::cerr << "celvk-demo: warning: " << warning << "\n";
  const DemoController controller(std::move(built.scene), built.state, aspect,
                                  built.modelsFromFlags);
  // One figure: each of its two pipelines is built when first drawn.
  const ShadingPipelines pipelines(context, resolveShaderDirectory(options.render.shaderDir), {},
                                   false, {toonFeatures(controller.state().toon)},
                                   PipelineBuild::OnFirstUse);
  GpuScene gpuScene(context, pipelines, controller.scene());
  const RgbaImage image = renderSideBySide(context, pipelines, gpuScene, controller.scene(),
                                           controller.frameSettings(controller.state().shading),
                                           options.compareShadings, size);
  writePng(options.out, image);
  std::cout << std::filesystem::absolute(options.out).string() << "\n";
  context.savePipelineCache();
  return validationStatus(context, "celvk-demo");
}

int run(const celvk::DemoOptions& options) {
  using namespace celvk;
  if (!options.headless) {
    if (const std::optional<std::string> reason = DemoWindow::unavailableReason()) {
      std::cerr << "celvk-demo: " << *reason << "; rendering the compare figure headless\n";
      return renderHeadless(options);
    }
  } else {
    return renderHeadless(options);
  }
  const VkExtent2D size = options.render.size;
  DemoScene built = buildDemoScene(options, float(size.width) / float(size.height));
  for (const std::string& warning : built.warnings)
    std::cerr << "celvk-demo: warning: " << warning << "\n";
  DemoWindow window(size, "celvk-demo");
  return runWindowedDemo(options, window, std::move(built));
}

}  // namespace

int main(int argc, char** argv) {
  celvk::installDemoStopHandlers();
  try {
    const celvk::DemoOptions options =
        celvk::parseDemoOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << celvk::demoUsage();
      return 0;
    }
    return run(options);
  } catch (const celvk::UsageError& error) {
    std::cerr << "celvk-demo: " << error.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Last resort: what allocates in proportion to the input says what it needed itself.
    std::cerr << "celvk-demo: out of memory (try a smaller --size, --detail or fewer models)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "celvk-demo: " << error.what() << "\n";
    return 1;
  }
}
