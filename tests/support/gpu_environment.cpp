// The shared test context and the validation-message fixture.
#include "tests/support/gpu_environment.h"

#include <cstdlib>
#include <memory>

#include "engine/core/check.h"
#include "engine/core/shader_module.h"
#include "engine/render/gpu_layout.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"

namespace celvk::test {

ContextOptions testContextOptions() {
  ContextOptions options;
  options.validation = true;
  options.synchronizationValidation = true;
  if (const char* device = std::getenv("CELVK_DEVICE")) options.deviceSelector = device;
  return options;
}

GpuEnvironment::GpuEnvironment()
    : context(testContextOptions()),
      pipelines(context, resolveShaderDirectory(), {}, false, testToonVariants(),
                PipelineBuild::OnFirstUse) {}

std::vector<uint32_t> testToonVariants() {
  std::vector<uint32_t> variants{TOON_BAND_AA,
                                 TOON_SPECULAR,
                                 TOON_RIM,
                                 TOON_SPECULAR | TOON_RIM,
                                 TOON_SHADE,
                                 TOON_SHADE | TOON_RAMP,  // scenes/toon-shade-ramp.json
                                 TOON_RAMP,
                                 TOON_RAMP | TOON_BAND_AA,
                                 TOON_XTOON,
                                 TOON_MTOON,
                                 TOON_MTOON | TOON_SHADE};
  for (uint32_t view = 1; view < kDebugViewNames.size(); ++view)
    variants.push_back(view << TOON_DEBUG_SHIFT);
  return variants;
}

GpuEnvironment& gpu() {
  // Destroyed at exit, pipelines before context; the layer then reports any leak.
  static GpuEnvironment environment;
  return environment;
}

void GpuTest::SetUp() {
  messagesBefore_ = gpu().context.validationCounters().total();
}

void GpuTest::TearDown() {
  EXPECT_EQ(gpu().context.validationCounters().total(), messagesBefore_)
      << "the Vulkan validation layer reported messages during this test (see stderr)";
}

RgbaImage render(const BuiltinRender& request) {
  GpuEnvironment& environment = gpu();
  std::optional<Mesh> mesh = makeBuiltinMesh(request.mesh, request.detail);
  if (!mesh) throw Error("unknown built-in mesh " + request.mesh);
  Scene scene = makeSingleModelScene(std::move(*mesh), request.material, request.light);
  scene.background = request.background;
  scene.toonRamp = request.ramp;
  scene.xtoonMap = request.xtoon;
  GpuScene gpuScene(environment.context, environment.pipelines, scene);
  Renderer renderer(environment.context, environment.pipelines, request.size);
  return renderer.renderToImage(
      gpuScene, scene,
      {.shading = request.shading, .levels = request.levels, .toon = request.toon});
}

Camera renderCamera(const BuiltinRender& request) {
  std::optional<Mesh> mesh = makeBuiltinMesh(request.mesh, request.detail);
  if (!mesh) throw Error("unknown built-in mesh " + request.mesh);
  return makeSingleModelScene(std::move(*mesh), request.material, request.light).camera;
}

std::string bandAntialiasingUntestable(Shading shading) {
  if (shading == Shading::CelPixel && gpu().context.gpuAssistedValidationEnabled())
    return "cel-pixel band anti-aliasing under GPU-assisted validation: fwidth() of a value "
           "read from a UBO inside the layer's bounds-check branch is undefined";
  return {};
}

}  // namespace celvk::test
