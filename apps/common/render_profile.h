// The --profile report of one run (celvk-render's --profile, celvk-demo's --benchmark), from
// the options, the device and the measured frames. The writing (JSON or CSV by extension) is
// engine/io/profile_report's.
#pragma once

#include <cstdint>

#include "apps/common/render_options.h"
#include "engine/io/profile_report.h"
#include "engine/render/frame_loop.h"
#include "engine/render/renderer.h"

namespace celvk {

class Context;

// What a presenting or headless loop measured, for the report.
struct ProfiledRun {
  const GpuProfiler& profiler;
  std::uint32_t framesInFlight;
  std::string readback;  // "every frame", "last frame", "none" or "present (blit)"
  const std::vector<FrameTimes>& frames;
};
ProfileReport makeRenderProfile(const Context& context, const ProfiledRun& run,
                                const RenderOptions& options, const FrameSettings& settings,
                                std::uint64_t triangles);

// `settings` are the ones rendered with (a scene file may choose the pipeline and M).
ProfileReport makeRenderProfile(const Context& context, const FrameLoop& loop,
                                const RenderOptions& options, const FrameSettings& settings,
                                std::uint64_t triangles, const FrameLoopResult& result);

}  // namespace celvk
