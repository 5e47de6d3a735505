// celvk-render: headless render of one model to a PNG. Thin: parse flags, build the
// scene, let the engine render it, write the file, print its path.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/check.h"
#include "core/context.h"
#include "core/shader_module.h"
#include "render/gpu_scene.h"
#include "render/render_options.h"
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

  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = contextOptions.validation || options.validation;
  if (!options.device.empty()) contextOptions.deviceSelector = options.device;
  Context context(contextOptions);
  validateExtent(context, options.size);

  const std::string meshName = options.model.substr(std::string("builtin:").size());
  Material material;
  material.diffuse = options.materialDiffuse;
  Light light;
  light.position = options.lightPosition;
  light.diffuse = options.lightDiffuse;
  const float aspect = float(options.size.width) / float(options.size.height);
  Scene scene =
      makeSingleModelScene(*makeBuiltinMesh(meshName, options.detail), material, light, aspect);
  scene.background = options.background;

  const ShadingPipelines pipelines(context, resolveShaderDirectory(options.shaderDir), {});
  GpuScene gpuScene(context, pipelines, scene);
  Renderer renderer(context, pipelines, options.size);
  const FrameSettings settings{.shading = options.shading, .levels = options.levels};
  const RgbaImage image = renderer.renderToImage(gpuScene, scene, settings);
  writePng(options.out, image);
  std::cout << std::filesystem::absolute(options.out).string() << "\n";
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
