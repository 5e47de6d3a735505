// One context, one pipeline set and one frame loop for the whole sweep; a GpuScene per mesh
// and a Renderer per size. The pipelines are the inner loop and the rounds go around them,
// so a pipeline is always compared with neighbours measured seconds apart.
#include "bench/bench_sweep.h"

#include <fstream>
#include <ostream>
#include <sstream>
#include <thread>

#include "core/check.h"
#include "core/context.h"
#include "core/shader_module.h"
#include "io/csv.h"
#include "render/frame_loop.h"
#include "render/gpu_scene.h"
#include "render/renderer.h"
#include "render/shading_pipelines.h"
#include "scene/builtin_meshes.h"
#include "scene/builtin_scene.h"

namespace celvk {
namespace {

std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(file >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

std::string grouped(std::uint64_t value) {
  const std::string digits = std::to_string(value);
  std::string text;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) text += ',';
    text += digits[i];
  }
  return text;
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text += std::string(width - text.size(), ' ');
  return text;
}

}  // namespace

std::string sizeLabel(const VkExtent2D& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

const TimingSeries* BenchMeasurement::find(std::string_view name) const {
  for (const TimingSeries& s : series)
    if (s.name == name) return &s;
  return nullptr;
}

BenchRun runBench(const BenchOptions& options, std::ostream& progress) {
  BenchRun run;
  run.loadBefore = loadAverage();
  run.cpus = std::thread::hardware_concurrency();
  run.lpNumThreads = lavapipeThreads();
  run.frames = options.frames;
  run.warmup = options.warmup;
  run.rounds = options.rounds;
  run.levels = options.levels;

  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = contextOptions.validation || options.validation;
  if (!options.device.empty()) contextOptions.deviceSelector = options.device;
  Context context(contextOptions);
  for (const VkExtent2D& size : options.sizes) validateExtent(context, size);
  const ShadingPipelines pipelines(context, resolveShaderDirectory(options.shaderDir), {});
  FrameLoop loop(context, options.framesInFlight);
  run.device = describeDevice(context);
  run.gpuTimestamps = loop.profiler().enabled();
  run.framesInFlight = loop.framesInFlight();

  if (!loop.profiler().enabled()) run.notes.push_back(loop.profiler().disabledReason());
  if (options.outline != OutlineSweep::Off)
    run.notes.push_back(
        "--outline " + std::string(options.outline == OutlineSweep::On ? "on" : "both") +
        ": the outline pass does not exist yet, so every configuration ran without it and no "
        "outline-over-no-outline ratio is reported");
  for (const std::string& file : options.modelFiles)
    run.notes.push_back("--model " + file +
                        ": not measured; celvk-bench cannot load model files yet (only the "
                        "built-in knot)");

  const std::size_t steps =
      options.details.size() * options.sizes.size() * options.pipelines.size() * options.rounds;
  std::size_t step = 0;
  for (const std::uint32_t detail : options.details) {
    Material material;
    material.diffuse = {0.25f, 0.55f, 0.9f};
    const Light light{};
    const VkExtent2D first = options.sizes.front();
    Scene scene = makeSingleModelScene(*makeBuiltinMesh("knot", detail), material, light,
                                       float(first.width) / float(first.height));
    const glm::vec3 center = computeBounds(scene.meshes.front()).center();
    const float radius = boundingRadius(scene.meshes.front(), center);
    GpuScene gpuScene(context, pipelines, scene, options.framesInFlight);
    const std::string meshLabel = "knot d=" + std::to_string(detail);

    for (const VkExtent2D& size : options.sizes) {
      frameSphere(scene.camera, center, radius, float(size.width) / float(size.height));
      Renderer renderer(context, pipelines, size);
      std::vector<std::vector<FrameTimes>> frames(options.pipelines.size());
      for (std::uint32_t round = 0; round < options.rounds; ++round) {
        for (std::size_t p = 0; p < options.pipelines.size(); ++p) {
          const Shading shading = options.pipelines[p];
          const FrameLoopResult result =
              loop.run(renderer, gpuScene, scene, {.shading = shading, .levels = options.levels},
                       {.warmupFrames = options.warmup,
                        .measuredFrames = options.frames,
                        .readback = Readback::None});
          frames[p].insert(frames[p].end(), result.frames.begin(), result.frames.end());

          std::ostringstream line;
          line << "celvk-bench: [" << ++step << "/" << steps << "] "
               << padded(std::string(shadingName(shading)), 10) << " " << padded(sizeLabel(size), 9)
               << " " << meshLabel << " (" << grouped(gpuScene.triangleCount()) << " triangles)";
          if (options.rounds > 1) line << " round " << round + 1 << "/" << options.rounds;
          for (const TimingSeries& series : timingSeries(result.frames))
            line << ", " << series.name << " " << formatNumber(series.summary.median, 3) << " ms";
          progress << line.str() << std::endl;
        }
      }
      for (std::size_t p = 0; p < options.pipelines.size(); ++p) {
        BenchMeasurement& measurement = run.measurements.emplace_back();
        measurement.config.pipeline = options.pipelines[p];
        measurement.config.size = size;
        measurement.config.mesh = meshLabel;
        measurement.config.triangles = gpuScene.triangleCount();
        measurement.series = timingSeries(frames[p]);
      }
    }
  }
  run.loadAfter = loadAverage();
  if (context.validationCounters().total() > 0)
    throw Error(std::to_string(context.validationCounters().total()) +
                " Vulkan validation message(s) during the benchmark (see above)");
  return run;
}

}  // namespace celvk
