// The benchmark sweep: every pipeline x size x mesh configuration rendered headless through
// the frame loop (no readback), each pass timed by GPU timestamps. The results are plain
// data for bench_analysis (ratios, exponents) and bench_report (table, CSV, SVG).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "apps/bench/bench_options.h"
#include "apps/common/progress.h"
#include "engine/core/timing_stats.h"
#include "engine/render/gpu_profiler.h"
#include "engine/render/outline_pass.h"
#include "engine/scene/shading.h"

namespace celvk {

struct BenchCase {
  BenchPipeline pipeline;
  VkExtent2D size{};
  std::string mesh;    // "knot d=64", or a model file's name
  std::string family;  // "knot", or the file's name: fits over triangles stay within one
  std::uint64_t triangles = 0;
  bool outline = false;
  OutlineMode outlineMode = OutlineMode::Sobel;  // with the outline on
  bool shadows = false;
};

// The passes beyond the scene pass, which label a configuration's mesh: "" without the
// outline, " outline" with the Sobel pass, " hull" with the inverted hull; " shadows" after
// it with cast shadows.
std::string extraPassesLabel(const BenchCase& config);
// The same outline (both off, or both on in the same mode) and the same shadows.
bool sameExtraPasses(const BenchCase& a, const BenchCase& b);

struct BenchMeasurement {
  BenchCase config;
  std::vector<TimingSeries> series;  // GPU passes ("frame", "scene", ...), then CPU ones
  // The same per round (empty when not measured in rounds): configurations measured in
  // the same round are compared with each other, so drift between rounds cancels.
  std::vector<std::vector<TimingSeries>> rounds;

  // The series called `name`, or nullptr.
  const TimingSeries* find(std::string_view name) const;
};

struct BenchRun {
  DeviceDescription device;
  std::string lpNumThreads;  // empty when unset
  std::string loadBefore;    // /proc/loadavg's 1, 5 and 15 minute figures
  std::string loadAfter;
  unsigned cpus = 0;     // std::thread::hardware_concurrency()
  double seconds = 0.0;  // wall time of the sweep
  // Share of the machine's CPU time that other processes used during the sweep (from
  // /proc/stat minus this process's own rusage), 0..1; negative when unknown. The load
  // average cannot tell: lavapipe's own threads raise it.
  double otherCpuShare = -1.0;
  bool gpuTimestamps = false;
  std::uint32_t frames = 0;  // measured per configuration and round
  std::uint32_t warmup = 0;
  std::uint32_t rounds = 0;
  std::uint32_t framesInFlight = 0;
  std::uint32_t levels = 0;
  // The process's peak resident memory at the end of the sweep, in MiB (VmHWM,
  // common/process_memory.h): every mesh, target and lavapipe's device memory at once.
  double peakResidentMiB = 0.0;
  std::vector<std::string> notes;  // what was asked for but not measured, and why
  std::vector<BenchMeasurement> measurements;
};

// Runs the sweep. Its progress over the configurations and rounds goes to `messages` in
// `style` (apps/common/progress.h), with any model file's loader warnings. Throws
// celvk::Error when the device or shaders are unusable or a model file does not load.
BenchRun runBench(const BenchOptions& options, std::ostream& messages, ProgressStyle style);

// "640x360"
std::string sizeLabel(const VkExtent2D& size);

}  // namespace celvk
