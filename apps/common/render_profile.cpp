// Fills ProfileSettings from what the run used; the statistics come from the frame loop.
#include "apps/common/render_profile.h"

#include "engine/core/context.h"
#include "engine/render/hull_outline_pass.h"
#include "engine/scene/toon.h"

namespace celvk {
namespace {

// What was rendered, as the user named it: a scene file, or a model with its detail.
std::string modelLabel(const RenderOptions& options) {
  if (!options.scene.empty()) return "scene " + options.scene;
  std::string label = options.model;
  if (options.detail) label += " detail " + std::to_string(options.detail);
  return label;
}

}  // namespace

ProfileReport makeRenderProfile(const Context& context, const FrameLoop& loop,
                                const RenderOptions& options, const FrameSettings& settings,
                                std::uint64_t triangles, const FrameLoopResult& result) {
  return makeRenderProfile(context,
                           {.profiler = loop.profiler(),
                            .framesInFlight = loop.framesInFlight(),
                            .readback = "every frame",
                            .frames = result.frames},
                           options, settings, triangles);
}

ProfileReport makeRenderProfile(const Context& context, const ProfiledRun& run,
                                const RenderOptions& options, const FrameSettings& settings,
                                std::uint64_t triangles) {
  const DeviceDescription device = describeDevice(context);
  const TimestampSupport& timestamps = run.profiler.support();
  ProfileReport report;
  report.settings = {
      .device = device.name,
      .driverName = device.driverName,
      .driverInfo = device.driverInfo,
      .driverVersion = device.driverVersion,
      .apiVersion = device.apiVersion,
      .lpNumThreads = lavapipeThreads(),
      .width = options.size.width,
      .height = options.size.height,
      .triangles = triangles,
      .model = modelLabel(options),
      .pipeline = std::string(shadingName(settings.shading)),
      .levels = settings.levels,
      .toon = takesToonOptions(settings.shading) ? toonFeatureNames(toonFeatures(settings.toon))
                                                 : std::string(),
      .outlineEnabled = settings.outline.enabled,
      .outlineWidth = settings.outline.widthUnits == OutlineWidthUnits::World
                          ? settings.outline.widthWorld
                          : settings.outline.widthPixels,
      .outlineColor = {settings.outline.color.r, settings.outline.color.g,
                       settings.outline.color.b},
      .outlineDepthThreshold = settings.outline.depthThreshold,
      .outlineNormalThreshold = settings.outline.normalThreshold,
      .outlineGrazing = settings.outline.grazingCorrection,
      .outlineMask = settings.outline.maskOnly,
      .outlineMode = std::string(outlineModeName(settings.outline.mode)),
      .outlineWidthUnits = std::string(outlineWidthUnitsName(settings.outline.widthUnits)),
      .frames = options.frames,
      .warmup = options.warmup,
      .framesInFlight = run.framesInFlight,
      .readback = run.readback,
      .gpuTimestamps = run.profiler.enabled(),
      .timestampValidBits = timestamps.validBits,
      .timestampPeriodNs = timestamps.periodNs};
  report.series = timingSeries(run.frames);
  return report;
}

}  // namespace celvk
