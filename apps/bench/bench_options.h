// celvk-bench's command line: what the sweep covers (pipelines, sizes, knot tessellations,
// model files, outline), how long each configuration runs, and where the results go.
// Parsing is a pure function so the unit tests check every message without a GPU.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/render/outline_pass.h"
#include "engine/scene/scene.h"
#include "engine/scene/shading.h"
#include "engine/scene/shadows.h"

namespace celvk {

// Whether a pass is measured off, on, or both (the outline, the shadows).
enum class OnOffSweep { Off, On, Both };

// A benchmarked pipeline: a shading and the toon options of a cel pipeline ("cel+band-aa"),
// so an option's cost shows as its own ratio over flat. Converts from a plain Shading.
struct BenchPipeline {
  Shading shading = Shading::Flat;
  std::uint32_t toon = 0;  // TOON_* features (scene/toon.h); 0 for every other pipeline
  BenchPipeline() = default;
  BenchPipeline(Shading pipelineShading, std::uint32_t toonFeatures = 0)
      : shading(pipelineShading), toon(toonFeatures) {}
  bool operator==(const BenchPipeline&) const = default;
};

// "cel", "cel-pixel+band-aa".
std::string benchPipelineName(const BenchPipeline& pipeline);

struct BenchOptions {
  std::vector<BenchPipeline> pipelines;  // default: every pipeline, flat first
  std::vector<VkExtent2D> sizes;         // default: 640x360, 1280x720, 1920x1080
  std::vector<std::uint32_t> details;    // built-in knot tessellations (16 d^2 triangles)
  std::vector<std::string> modelFiles;   // --model FILE, repeatable (not loadable yet)
  OnOffSweep outline = OnOffSweep::Both;
  // The outline modes measured wherever the outline is on: the Sobel pass, the inverted
  // hull, or both (hull against Sobel in one run).
  std::vector<OutlineMode> outlineModes{OutlineMode::Sobel};
  // Cast shadows (ShadowSettings' defaults: one 2048 map per casting light) off, on or both,
  // from the scenes' one light, of type `light` (aimed at the model when not a point light).
  OnOffSweep shadows = OnOffSweep::Off;
  std::uint32_t shadowResolution = ShadowSettings{}.resolution;
  LightType light = LightType::Point;
  // lavapipe's speed drifts by whole factors over seconds on a shared machine, so the
  // measured frames of a configuration are spread over several short rounds, each round
  // visiting every pipeline: drift then hits every pipeline alike and ratios stay fair.
  std::uint32_t frames = 4;  // measured per configuration and round
  std::uint32_t warmup = 1;  // per configuration and round
  std::uint32_t rounds = 4;  // passes over the pipelines
  std::uint32_t levels = 4;  // M
  std::uint32_t framesInFlight = 2;
  std::string csv;  // empty: no CSV
  std::string svg;  // empty: no chart
  std::string device;
  std::string shaderDir;
  bool quick = false;
  bool validation = false;
  bool pipelineCache = true;  // false (--no-pipeline-cache): no pipeline cache file
  bool quiet = false;         // --quiet: no progress on stderr
  bool help = false;
};

// The defaults, or with `quick` the seconds-long sweep the tests run: flat and cel, two
// small sizes, two small knots, with and without the outline, 3 frames, one round.
BenchOptions defaultBenchOptions(bool quick);

// Throws UsageError (apps/common/usage_error.h) naming the flag. --quick applies first
// wherever it stands, so other flags refine it.
BenchOptions parseBenchOptions(const std::vector<std::string>& arguments);

std::string benchUsage();

}  // namespace celvk
