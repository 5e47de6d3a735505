// What the benchmark concludes from one run, as pure functions of its measurements: each
// pipeline over flat, the outline over none, and the power-law exponents of time against
// pixels and against triangles. Medians throughout; ratios only within the same run.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/bench/bench_sweep.h"

namespace celvk {

// A pipeline's median `series` time over flat's in each configuration (size, mesh,
// outline) where both were measured, paired round by round (the median of the per-round
// ratios), summarized across those configurations.
struct RatioSummary {
  BenchPipeline pipeline;
  std::size_t configurations = 0;
  double geometricMean = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string maxAt;  // the configuration of the largest ratio: "1280x720 knot d=64"
};

// Series `seriesA` of `a` over series `seriesB` of `b`: the median of the per-round ratios
// when both were measured in the same rounds, else the ratio of their overall medians.
std::optional<double> pairedRatio(const BenchMeasurement& a, const BenchMeasurement& b,
                                  std::string_view seriesA, std::string_view seriesB);

// Every measured pipeline but flat, in sweep order; empty when flat was not measured.
std::vector<RatioSummary> ratiosOverFlat(const std::vector<BenchMeasurement>& measurements,
                                         std::string_view series);

// The same with the outline over without it, per pipeline; empty when no configuration
// was measured both ways.
// Each configuration with shadows over the same one without (pipeline, size, mesh and
// outline alike), per pipeline.
std::vector<RatioSummary> shadowRatios(const std::vector<BenchMeasurement>& measurements,
                                       std::string_view series);
std::vector<RatioSummary> outlineRatios(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series,
                                        OutlineMode mode = OutlineMode::Sobel);

// The inverted-hull outline over the Sobel one (series `series`, e.g. "outline": the pass
// alone), same pipeline, size and mesh; empty unless both modes were measured.
std::vector<RatioSummary> hullOverSobelRatios(const std::vector<BenchMeasurement>& measurements,
                                              std::string_view series);

// Series `part` over series `whole` of the same configurations (the outline pass over the
// scene pass, say), per pipeline; configurations without both are skipped.
std::vector<RatioSummary> seriesRatios(const std::vector<BenchMeasurement>& measurements,
                                       std::string_view part, std::string_view whole);

// k in time ~ x^k fitted by least squares in log-log space, over the configurations that
// differ only in x (pixels: the sizes; triangles: the meshes); fitted per round, the median
// over the rounds reported.
struct ExponentFit {
  BenchPipeline pipeline;
  std::string heldFixed;  // "knot d=64" for a fit over pixels, "1280x720" over triangles
  std::size_t points = 0;
  double exponent = 0.0;
};

std::vector<ExponentFit> pixelExponents(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series);
std::vector<ExponentFit> triangleExponents(const std::vector<BenchMeasurement>& measurements,
                                           std::string_view series);

}  // namespace celvk
