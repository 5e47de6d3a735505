// Statistics over frame timings: min, median, p95 and mean of a window of samples, and the
// least-squares power-law exponent the benchmark reports (time ~ pixels^k). Pure CPU, no
// Vulkan, below both render/ (the profiler, render/gpu_profiler.h, produces the samples) and
// io/ (which writes the results).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace celvk {

// Milliseconds throughout; count 0 means no samples (every other field is then 0).
struct TimingSummary {
  std::size_t count = 0;
  double min = 0.0;
  double median = 0.0;  // the middle sample, or the mean of the two middle ones
  double p95 = 0.0;     // nearest rank: the ceil(0.95 n)-th smallest sample
  double mean = 0.0;
  double max = 0.0;  // the worst: a stall shows here first
};

TimingSummary summarize(std::span<const double> samples);

// A named series of samples and its summary, as the reports write it.
struct TimingSeries {
  std::string name;             // a pass name ("scene", "frame") or "cpu"
  std::string clock;            // "gpu" (timestamps) or "cpu" (std::chrono::steady_clock)
  std::vector<double> samples;  // milliseconds, in frame order
  TimingSummary summary;
};

// The slope k of the least-squares line log(y) = k log(x) + c: y grows as x^k.
// Requires x.size() == y.size() and every value > 0; returns 0 when fewer than two distinct
// x are given (no slope can be fitted).
double powerLawExponent(std::span<const double> x, std::span<const double> y);

}  // namespace celvk
