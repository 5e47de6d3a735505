// Order statistics by sorting a copy (windows are hundreds of samples, not millions), and
// the power-law fit as ordinary least squares in log-log space.
#include "engine/core/timing_stats.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <vector>

namespace celvk {

TimingSummary summarize(std::span<const double> samples) {
  TimingSummary summary;
  if (samples.empty()) return summary;
  std::vector<double> sorted(samples.begin(), samples.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  summary.count = n;
  summary.min = sorted.front();
  summary.max = sorted.back();
  summary.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  // Nearest rank: the smallest sample with at least 95 % of the window at or below it.
  // Integer arithmetic avoids 0.95 * n landing just above a whole number (ceil(19.000001)).
  const std::size_t rank = (95 * n + 99) / 100;
  summary.p95 = sorted[std::max<std::size_t>(rank, 1) - 1];
  summary.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / double(n);
  return summary;
}

double powerLawExponent(std::span<const double> x, std::span<const double> y) {
  assert(x.size() == y.size());
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  double meanX = 0.0, meanY = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    assert(x[i] > 0.0 && y[i] > 0.0);
    meanX += std::log(x[i]);
    meanY += std::log(y[i]);
  }
  meanX /= double(n);
  meanY /= double(n);
  double covariance = 0.0, variance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = std::log(x[i]) - meanX;
    covariance += dx * (std::log(y[i]) - meanY);
    variance += dx * dx;
  }
  return variance > 0.0 ? covariance / variance : 0.0;
}

}  // namespace celvk
