// One context, pipeline set and frame loop for the whole sweep; every mesh (a GpuScene each)
// and every size (a Renderer each) stay resident so that each round visits every
// configuration, the pipelines innermost: neighbours are measured seconds apart.
#include "apps/bench/bench_sweep.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <sstream>
#include <thread>

#include "apps/bench/bench_report.h"
#include "apps/common/process_memory.h"
#include "apps/common/render_scene.h"
#include "engine/core/check.h"
#include "engine/core/context.h"
#include "engine/core/pipeline_cache.h"
#include "engine/core/shader_module.h"
#include "engine/io/csv.h"
#include "engine/render/frame_loop.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/render/shading_pipelines.h"
#include "engine/render/shadow_pass.h"
#include "engine/scene/builtin_meshes.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/toon.h"

namespace celvk {
namespace {

std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(file >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

// CPU seconds: the whole machine's busy time (from /proc/stat) and this process's own.
struct CpuClock {
  double machineBusy = -1.0;
  double self = 0.0;
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();

  static CpuClock now() {
    CpuClock clock;
    std::ifstream stat("/proc/stat");
    std::string label;
    unsigned long long user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0,
                       steal = 0;
    if (stat >> label >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal &&
        label == "cpu")
      clock.machineBusy =
          double(user + nice + system + irq + softirq + steal) / double(::sysconf(_SC_CLK_TCK));
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    clock.self = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    return clock;
  }
};

}  // namespace

std::string extraPassesLabel(const BenchCase& config) {
  const std::string shadows = config.shadows ? " shadows" : "";
  if (!config.outline) return shadows;
  return (config.outlineMode == OutlineMode::Hull ? " hull" : " outline") + shadows;
}

bool sameExtraPasses(const BenchCase& a, const BenchCase& b) {
  return a.outline == b.outline && (!a.outline || a.outlineMode == b.outlineMode) &&
         a.shadows == b.shadows;
}

std::string sizeLabel(const VkExtent2D& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

const TimingSeries* BenchMeasurement::find(std::string_view name) const {
  for (const TimingSeries& s : series)
    if (s.name == name) return &s;
  return nullptr;
}

BenchRun runBench(const BenchOptions& options, std::ostream& messages, ProgressStyle style) {
  BenchRun run;
  run.loadBefore = loadAverage();
  const CpuClock start = CpuClock::now();
  run.cpus = std::thread::hardware_concurrency();
  run.lpNumThreads = lavapipeThreads();
  run.frames = options.frames;
  run.warmup = options.warmup;
  run.rounds = options.rounds;
  run.levels = options.levels;

  ContextOptions contextOptions = defaultContextOptions();
  contextOptions.validation = contextOptions.validation || options.validation;
  if (!options.device.empty()) contextOptions.deviceSelector = options.device;
  if (options.pipelineCache) contextOptions.pipelineCacheFolder = defaultPipelineCacheFolder();
  Context context(contextOptions);
  for (const VkExtent2D& size : options.sizes) validateExtent(context, size);
  std::vector<std::uint32_t> toonVariants;
  for (const BenchPipeline& pipeline : options.pipelines) toonVariants.push_back(pipeline.toon);
  // With warm-up frames each pipeline is built in the first one that draws it, outside the
  // timings; without, all of them before the first measured frame, except the shadow
  // variants, which are always made when first drawn (so use warm-up frames with --shadows).
  ShadingPipelines pipelines(
      context, resolveShaderDirectory(options.shaderDir), {}, false, toonVariants,
      options.warmup > 0 ? PipelineBuild::OnFirstUse : PipelineBuild::UpFront);
  if (options.shadows != OnOffSweep::Off) {
    pipelines.addShadowVariants(resolveShaderDirectory(options.shaderDir));
    ShadowSettings shadows;
    shadows.resolution = options.shadowResolution;
    validateShadowSettings(context, pipelines.formats().shadowDepth, shadows);
  }
  FrameLoop loop(context, options.framesInFlight);
  run.device = describeDevice(context);
  run.gpuTimestamps = loop.profiler().enabled();
  run.framesInFlight = loop.framesInFlight();

  if (!loop.profiler().enabled()) run.notes.push_back(loop.profiler().disabledReason());

  // Each configuration is a pipeline with the outline off, or on (the pass's defaults) in
  // each of the outline modes asked for, each without and/or with shadows.
  struct Variant {
    BenchPipeline pipeline;
    bool outline;
    OutlineMode outlineMode = OutlineMode::Sobel;
    bool shadows = false;
  };
  std::vector<bool> shadowModes;
  if (options.shadows != OnOffSweep::On) shadowModes.push_back(false);
  if (options.shadows != OnOffSweep::Off) shadowModes.push_back(true);
  std::vector<Variant> variants;
  for (const bool shadows : shadowModes) {
    if (options.outline != OnOffSweep::On)
      for (const BenchPipeline& pipeline : options.pipelines)
        variants.push_back({pipeline, false, OutlineMode::Sobel, shadows});
    if (options.outline != OnOffSweep::Off)
      for (const OutlineMode mode : options.outlineModes)
        for (const BenchPipeline& pipeline : options.pipelines)
          variants.push_back({pipeline, true, mode, shadows});
  }

  // Every mesh and every size stay resident, so each round visits every configuration:
  // a drift in the machine's speed then lands in one round of every configuration alike,
  // and bench_analysis pairs configurations round by round.
  struct MeshSetup {
    std::string label;
    std::string family;
    Scene scene;
    glm::vec3 center{0.0f};
    float radius = 1.0f;
    std::unique_ptr<GpuScene> gpuScene;
  };
  std::vector<MeshSetup> meshes;
  for (const std::uint32_t detail : options.details) {
    Material material;
    material.diffuse = {0.25f, 0.55f, 0.9f};
    MeshSetup& mesh = meshes.emplace_back();
    mesh.label = "knot d=" + std::to_string(detail);
    mesh.family = "knot";
    mesh.scene = makeSingleModelScene(*makeBuiltinMesh("knot", detail), material, Light{});
    mesh.center = computeBounds(mesh.scene.meshes.front()).center();
    mesh.radius = boundingRadius(mesh.scene.meshes.front(), mesh.center);
    mesh.gpuScene =
        std::make_unique<GpuScene>(context, pipelines, mesh.scene, options.framesInFlight);
  }
  // Model files as celvk-render shows them: their own materials, one light placed by their
  // size, framed from their bounds.
  for (const std::string& file : options.modelFiles) {
    RenderOptions renderOptions;
    renderOptions.model = file;
    RenderScene built = buildRenderScene(renderOptions, 1.0f);
    for (const std::string& warning : built.warnings)
      messages << "celvk-bench: warning: " << warning << std::endl;
    MeshSetup& mesh = meshes.emplace_back();
    mesh.label = std::filesystem::path(file).filename().string();
    mesh.family = mesh.label;
    const Bounds bounds =
        objectBounds(built.scene, 0, static_cast<std::uint32_t>(built.scene.objects.size()));
    mesh.center = bounds.center();
    mesh.radius = std::max(bounds.radius(), 1e-3f);
    mesh.scene = std::move(built.scene);
    mesh.gpuScene =
        std::make_unique<GpuScene>(context, pipelines, mesh.scene, options.framesInFlight);
  }
  // The one light of each scene as --light asks: spot and directional lights point from
  // where the point light was towards the model's centre.
  for (MeshSetup& mesh : meshes)
    for (Light& light : mesh.scene.lights) {
      light.type = options.light;
      light.direction = mesh.center - light.position;
    }
  std::vector<std::unique_ptr<Renderer>> renderers;
  for (const VkExtent2D& size : options.sizes)
    renderers.push_back(std::make_unique<Renderer>(context, pipelines, size));

  struct Cell {
    std::vector<FrameTimes> frames;                 // every round's
    std::vector<std::vector<TimingSeries>> rounds;  // each round's own statistics
  };
  const std::size_t configurations = meshes.size() * renderers.size() * variants.size();
  std::vector<Cell> cells(configurations);
  const std::size_t steps = configurations * options.rounds;
  std::size_t step = 0;
  Progress progress(messages, style, "configuration");
  for (std::uint32_t round = 0; round < options.rounds; ++round) {
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      MeshSetup& mesh = meshes[m];
      for (std::size_t r = 0; r < renderers.size(); ++r) {
        const VkExtent2D size = options.sizes[r];
        frameSphere(mesh.scene.camera, mesh.center, mesh.radius,
                    float(size.width) / float(size.height));
        for (std::size_t v = 0; v < variants.size(); ++v) {
          FrameSettings settings{.shading = variants[v].pipeline.shading,
                                 .levels = options.levels,
                                 .toon = toonSettingsFor(variants[v].pipeline.toon)};
          settings.outline.enabled = variants[v].outline;
          settings.outline.mode = variants[v].outlineMode;
          settings.shadows.enabled = variants[v].shadows;
          settings.shadows.resolution = options.shadowResolution;
          const FrameLoopResult result =
              loop.run(*renderers[r], *mesh.gpuScene, mesh.scene, settings,
                       {.warmupFrames = options.warmup,
                        .measuredFrames = options.frames,
                        .readback = Readback::None});
          Cell& cell = cells[(m * renderers.size() + r) * variants.size() + v];
          cell.frames.insert(cell.frames.end(), result.frames.begin(), result.frames.end());
          cell.rounds.push_back(timingSeries(result.frames));

          // What was measured, in short: the whole table comes at the end.
          std::ostringstream detail;
          if (options.rounds > 1) detail << "round " << round + 1 << "/" << options.rounds << " ";
          detail << benchPipelineName(variants[v].pipeline) << " " << sizeLabel(size) << " "
                 << mesh.label
                 << (variants[v].outline ? variants[v].outlineMode == OutlineMode::Hull
                                               ? " + hull outline"
                                               : " + outline"
                                         : "")
                 << (variants[v].shadows ? " + shadows" : "");
          for (const TimingSeries& series : cell.rounds.back())
            if (series.name == "frame")
              detail << ", frame " << formatNumber(series.summary.median, 2) << " ms";
          progress.update(std::uint32_t(++step), std::uint32_t(steps), detail.str());
        }
      }
    }
  }
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    for (std::size_t r = 0; r < renderers.size(); ++r) {
      for (std::size_t v = 0; v < variants.size(); ++v) {
        Cell& cell = cells[(m * renderers.size() + r) * variants.size() + v];
        BenchMeasurement& measurement = run.measurements.emplace_back();
        measurement.config.pipeline = variants[v].pipeline;
        measurement.config.size = options.sizes[r];
        measurement.config.mesh = meshes[m].label;
        measurement.config.family = meshes[m].family;
        measurement.config.triangles = meshes[m].gpuScene->triangleCount();
        measurement.config.outline = variants[v].outline;
        measurement.config.outlineMode = variants[v].outlineMode;
        measurement.config.shadows = variants[v].shadows;
        measurement.series = timingSeries(cell.frames);
        measurement.rounds = std::move(cell.rounds);
      }
    }
  }
  run.loadAfter = loadAverage();
  const CpuClock end = CpuClock::now();
  run.seconds = std::chrono::duration<double>(end.wall - start.wall).count();
  if (start.machineBusy >= 0.0 && end.machineBusy >= 0.0 && run.cpus > 0 && run.seconds > 0.0)
    run.otherCpuShare = std::clamp((end.machineBusy - start.machineBusy - (end.self - start.self)) /
                                       (run.seconds * double(run.cpus)),
                                   0.0, 1.0);
  if (context.validationCounters().total() > 0)
    throw Error(std::to_string(context.validationCounters().total()) +
                " Vulkan validation message(s) during the benchmark (see above)");
  context.savePipelineCache();
  run.peakResidentMiB = peakResidentMiB();
  return run;
}

}  // namespace celvk
