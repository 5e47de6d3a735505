// What the benchmark concludes from one run, as pure functions of its measurements: each
// pipeline over flat, the outline over none, and the power-law exponents of time against
// pixels and against triangles. Medians throughout; ratios only within the same run.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "bench/bench_sweep.h"

namespace celvk {

// A pipeline's median `series` time over flat's in each configuration (size, mesh,
// outline) where both were measured, summarized across those configurations.
struct RatioSummary {
  Shading pipeline = Shading::Flat;
  std::size_t configurations = 0;
  double geometricMean = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string maxAt;  // the configuration of the largest ratio: "1280x720 knot d=64"
};

// Every measured pipeline but flat, in sweep order; empty when flat was not measured.
std::vector<RatioSummary> ratiosOverFlat(const std::vector<BenchMeasurement>& measurements,
                                         std::string_view series);

// The same with the outline over without it, per pipeline; empty while no configuration
// was measured with the outline (the pass does not exist yet).
std::vector<RatioSummary> outlineRatios(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series);

// k in time ~ x^k fitted by least squares in log-log space, over the configurations that
// differ only in x (pixels: the sizes; triangles: the meshes).
struct ExponentFit {
  Shading pipeline = Shading::Flat;
  std::string heldFixed;  // "knot d=64" for a fit over pixels, "1280x720" over triangles
  std::size_t points = 0;
  double exponent = 0.0;
};

std::vector<ExponentFit> pixelExponents(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series);
std::vector<ExponentFit> triangleExponents(const std::vector<BenchMeasurement>& measurements,
                                           std::string_view series);

}  // namespace celvk
