// Grouping by configuration, geometric means of ratios, and the log-log fits.
#include "bench/bench_analysis.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace celvk {
namespace {

std::optional<double> medianOf(const BenchMeasurement& measurement, std::string_view series) {
  const TimingSeries* found = measurement.find(series);
  if (!found || found->summary.count == 0 || found->summary.median <= 0.0) return std::nullopt;
  return found->summary.median;
}

std::string configurationLabel(const BenchCase& config) {
  return sizeLabel(config.size) + " " + config.mesh + (config.outline ? " outline" : "");
}

// Ratios of `numerator(m)` over the matching `denominator` measurement, per pipeline.
template <typename Matches, typename Wanted>
std::vector<RatioSummary> ratios(const std::vector<BenchMeasurement>& measurements,
                                 std::string_view series, Wanted wanted, Matches matches) {
  std::vector<RatioSummary> summaries;
  for (const BenchMeasurement& m : measurements) {
    if (!wanted(m.config)) continue;
    const std::optional<double> time = medianOf(m, series);
    if (!time) continue;
    const BenchMeasurement* base = nullptr;
    for (const BenchMeasurement& candidate : measurements)
      if (matches(m.config, candidate.config)) base = &candidate;
    if (!base) continue;
    const std::optional<double> baseTime = medianOf(*base, series);
    if (!baseTime) continue;
    const double ratio = *time / *baseTime;

    auto it = std::find_if(summaries.begin(), summaries.end(),
                           [&](const RatioSummary& s) { return s.pipeline == m.config.pipeline; });
    if (it == summaries.end()) {
      summaries.push_back({.pipeline = m.config.pipeline, .min = ratio, .max = ratio});
      it = summaries.end() - 1;
    }
    it->configurations++;
    it->geometricMean += std::log(ratio);  // summed here, exponentiated below
    it->min = std::min(it->min, ratio);
    if (ratio >= it->max) {
      it->max = ratio;
      it->maxAt = configurationLabel(m.config);
    }
  }
  for (RatioSummary& s : summaries)
    s.geometricMean = std::exp(s.geometricMean / double(s.configurations));
  return summaries;
}

bool sameSize(const VkExtent2D& a, const VkExtent2D& b) {
  return a.width == b.width && a.height == b.height;
}

// Fits over the measurements that share everything but the x variable.
template <typename Key, typename X>
std::vector<ExponentFit> fits(const std::vector<BenchMeasurement>& measurements,
                              std::string_view series, Key key, X x) {
  struct Group {
    Shading pipeline;
    std::string label;
    std::vector<double> xs, ys;
  };
  std::vector<Group> groups;
  for (const BenchMeasurement& m : measurements) {
    const std::optional<double> time = medianOf(m, series);
    if (!time) continue;
    const std::string label = key(m.config);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.pipeline == m.config.pipeline && g.label == label;
    });
    if (it == groups.end()) {
      groups.push_back({m.config.pipeline, label, {}, {}});
      it = groups.end() - 1;
    }
    it->xs.push_back(x(m.config));
    it->ys.push_back(*time);
  }
  std::vector<ExponentFit> result;
  for (const Group& g : groups) {
    std::vector<double> distinct = g.xs;
    std::sort(distinct.begin(), distinct.end());
    if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 2) continue;
    result.push_back({.pipeline = g.pipeline,
                      .heldFixed = g.label,
                      .points = g.xs.size(),
                      .exponent = powerLawExponent(g.xs, g.ys)});
  }
  return result;
}

}  // namespace

std::vector<RatioSummary> ratiosOverFlat(const std::vector<BenchMeasurement>& measurements,
                                         std::string_view series) {
  return ratios(
      measurements, series, [](const BenchCase& c) { return c.pipeline != Shading::Flat; },
      [](const BenchCase& c, const BenchCase& base) {
        return base.pipeline == Shading::Flat && sameSize(c.size, base.size) &&
               c.mesh == base.mesh && c.outline == base.outline;
      });
}

std::vector<RatioSummary> outlineRatios(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series) {
  return ratios(
      measurements, series, [](const BenchCase& c) { return c.outline; },
      [](const BenchCase& c, const BenchCase& base) {
        return !base.outline && base.pipeline == c.pipeline && sameSize(c.size, base.size) &&
               c.mesh == base.mesh;
      });
}

std::vector<ExponentFit> pixelExponents(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series) {
  return fits(
      measurements, series,
      [](const BenchCase& c) { return c.mesh + (c.outline ? " outline" : ""); },
      [](const BenchCase& c) { return double(c.size.width) * double(c.size.height); });
}

std::vector<ExponentFit> triangleExponents(const std::vector<BenchMeasurement>& measurements,
                                           std::string_view series) {
  return fits(
      measurements, series,
      [](const BenchCase& c) { return sizeLabel(c.size) + (c.outline ? " outline" : ""); },
      [](const BenchCase& c) { return double(c.triangles); });
}

}  // namespace celvk
