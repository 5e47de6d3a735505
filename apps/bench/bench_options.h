// celvk-bench's command line: what the sweep covers (pipelines, sizes, knot tessellations,
// model files, outline), how long each configuration runs, and where the results go.
// Parsing is a pure function so the unit tests check every message without a GPU.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "scene/shading.h"

namespace celvk {

enum class OutlineSweep { Off, On, Both };

struct BenchOptions {
  std::vector<Shading> pipelines;       // default: every pipeline, flat first
  std::vector<VkExtent2D> sizes;        // default: 640x360, 1280x720, 1920x1080
  std::vector<std::uint32_t> details;   // built-in knot tessellations (16 d^2 triangles)
  std::vector<std::string> modelFiles;  // --model FILE, repeatable (not loadable yet)
  OutlineSweep outline = OutlineSweep::Off;
  std::uint32_t frames = 12;  // measured per configuration and round
  std::uint32_t warmup = 2;   // per configuration and round
  std::uint32_t rounds = 2;   // passes over the pipelines, interleaved against drift
  std::uint32_t levels = 4;   // M
  std::string csv;            // empty: no CSV
  std::string svg;            // empty: no chart
  std::string device;
  std::string shaderDir;
  bool quick = false;
  bool validation = false;
  bool help = false;
};

// The defaults, or with `quick` the seconds-long sweep the tests run: flat and cel, two
// small sizes, two small knots, 3 frames, one round.
BenchOptions defaultBenchOptions(bool quick);

// Throws UsageError (render/render_options.h) naming the flag. --quick applies first
// wherever it stands, so other flags refine it.
BenchOptions parseBenchOptions(const std::vector<std::string>& arguments);

std::string benchUsage();

}  // namespace celvk
