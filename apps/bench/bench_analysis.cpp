// Grouping by configuration, pairing by round, geometric means of ratios, log-log fits.
// Pairing: lavapipe on a shared machine changes speed by whole factors between rounds, so a
// ratio (or a fit) is taken within each round, where every configuration ran seconds apart,
// and the median over the rounds is reported. Measurements without rounds use their
// overall medians.
#include "apps/bench/bench_analysis.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace celvk {
namespace {

std::optional<double> medianOf(const std::vector<TimingSeries>& series, std::string_view name) {
  for (const TimingSeries& s : series)
    if (s.name == name && s.summary.count > 0 && s.summary.median > 0.0) return s.summary.median;
  return std::nullopt;
}

std::optional<double> medianOf(const BenchMeasurement& measurement, std::string_view series) {
  return medianOf(measurement.series, series);
}

// The median of `series` in each round, or the overall median as one "round".
std::vector<std::optional<double>> roundMedians(const BenchMeasurement& measurement,
                                                std::string_view series) {
  if (measurement.rounds.empty()) return {medianOf(measurement, series)};
  std::vector<std::optional<double>> medians;
  for (const std::vector<TimingSeries>& round : measurement.rounds)
    medians.push_back(medianOf(round, series));
  return medians;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string configurationLabel(const BenchCase& config) {
  return sizeLabel(config.size) + " " + config.mesh + extraPassesLabel(config);
}

// Adds one configuration's ratio to its pipeline's summary; the geometric mean is summed
// in log space here and exponentiated by finish().
void accumulate(std::vector<RatioSummary>& summaries, const BenchCase& config, double ratio) {
  auto it = std::find_if(summaries.begin(), summaries.end(),
                         [&](const RatioSummary& s) { return s.pipeline == config.pipeline; });
  if (it == summaries.end()) {
    summaries.push_back({.pipeline = config.pipeline, .min = ratio, .max = ratio});
    it = summaries.end() - 1;
  }
  it->configurations++;
  it->geometricMean += std::log(ratio);
  it->min = std::min(it->min, ratio);
  if (ratio >= it->max) {
    it->max = ratio;
    it->maxAt = configurationLabel(config);
  }
}

std::vector<RatioSummary> finish(std::vector<RatioSummary> summaries) {
  for (RatioSummary& s : summaries)
    s.geometricMean = std::exp(s.geometricMean / double(s.configurations));
  return summaries;
}

// `series` of each `wanted` measurement over the same series of the one it `matches`.
template <typename Matches, typename Wanted>
std::vector<RatioSummary> ratios(const std::vector<BenchMeasurement>& measurements,
                                 std::string_view series, Wanted wanted, Matches matches) {
  std::vector<RatioSummary> summaries;
  for (const BenchMeasurement& m : measurements) {
    if (!wanted(m.config)) continue;
    const BenchMeasurement* base = nullptr;
    for (const BenchMeasurement& candidate : measurements)
      if (matches(m.config, candidate.config)) base = &candidate;
    if (!base) continue;
    if (const std::optional<double> ratio = pairedRatio(m, *base, series, series))
      accumulate(summaries, m.config, *ratio);
  }
  return finish(std::move(summaries));
}

bool sameSize(const VkExtent2D& a, const VkExtent2D& b) {
  return a.width == b.width && a.height == b.height;
}

// Fits over the measurements that share everything but the x variable: one fit per round
// (over the configurations measured in it), the median exponent reported.
template <typename Key, typename X>
std::vector<ExponentFit> fits(const std::vector<BenchMeasurement>& measurements,
                              std::string_view series, Key key, X x) {
  struct Group {
    BenchPipeline pipeline;
    std::string label;
    std::vector<const BenchMeasurement*> members;
  };
  std::vector<Group> groups;
  for (const BenchMeasurement& m : measurements) {
    if (!medianOf(m, series)) continue;
    const std::string label = key(m.config);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.pipeline == m.config.pipeline && g.label == label;
    });
    if (it == groups.end()) {
      groups.push_back({m.config.pipeline, label, {}});
      it = groups.end() - 1;
    }
    it->members.push_back(&m);
  }
  std::vector<ExponentFit> result;
  for (const Group& g : groups) {
    std::vector<double> distinct;
    for (const BenchMeasurement* m : g.members) distinct.push_back(x(m->config));
    std::sort(distinct.begin(), distinct.end());
    if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 2) continue;

    std::size_t rounds = g.members.front()->rounds.size();
    for (const BenchMeasurement* m : g.members) rounds = std::min(rounds, m->rounds.size());
    std::vector<double> exponents;
    for (std::size_t r = 0; r < rounds; ++r) {
      std::vector<double> xs, ys;
      for (const BenchMeasurement* m : g.members) {
        if (const std::optional<double> time = medianOf(m->rounds[r], series)) {
          xs.push_back(x(m->config));
          ys.push_back(*time);
        }
      }
      if (xs.size() == g.members.size()) exponents.push_back(powerLawExponent(xs, ys));
    }
    if (exponents.empty()) {  // no rounds: the overall medians
      std::vector<double> xs, ys;
      for (const BenchMeasurement* m : g.members) {
        xs.push_back(x(m->config));
        ys.push_back(*medianOf(*m, series));
      }
      exponents.push_back(powerLawExponent(xs, ys));
    }
    result.push_back({.pipeline = g.pipeline,
                      .heldFixed = g.label,
                      .points = g.members.size(),
                      .exponent = median(exponents)});
  }
  return result;
}

}  // namespace

std::optional<double> pairedRatio(const BenchMeasurement& a, const BenchMeasurement& b,
                                  std::string_view seriesA, std::string_view seriesB) {
  const std::vector<std::optional<double>> ra = roundMedians(a, seriesA);
  const std::vector<std::optional<double>> rb = roundMedians(b, seriesB);
  if (ra.size() == rb.size()) {
    std::vector<double> ratios;
    for (std::size_t i = 0; i < ra.size(); ++i)
      if (ra[i] && rb[i]) ratios.push_back(*ra[i] / *rb[i]);
    if (!ratios.empty()) return median(ratios);
  }
  const std::optional<double> ma = medianOf(a, seriesA), mb = medianOf(b, seriesB);
  if (ma && mb) return *ma / *mb;
  return std::nullopt;
}

std::vector<RatioSummary> ratiosOverFlat(const std::vector<BenchMeasurement>& measurements,
                                         std::string_view series) {
  return ratios(
      measurements, series, [](const BenchCase& c) { return c.pipeline != Shading::Flat; },
      [](const BenchCase& c, const BenchCase& base) {
        return base.pipeline == Shading::Flat && sameSize(c.size, base.size) &&
               c.mesh == base.mesh && sameExtraPasses(c, base);
      });
}

std::vector<RatioSummary> outlineRatios(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series, OutlineMode mode) {
  return ratios(
      measurements, series,
      [mode](const BenchCase& c) { return c.outline && c.outlineMode == mode; },
      [](const BenchCase& c, const BenchCase& base) {
        return !base.outline && base.pipeline == c.pipeline && sameSize(c.size, base.size) &&
               c.mesh == base.mesh && base.shadows == c.shadows;
      });
}

std::vector<RatioSummary> shadowRatios(const std::vector<BenchMeasurement>& measurements,
                                       std::string_view series) {
  return ratios(
      measurements, series, [](const BenchCase& c) { return c.shadows; },
      [](const BenchCase& c, const BenchCase& base) {
        return !base.shadows && base.pipeline == c.pipeline && sameSize(c.size, base.size) &&
               c.mesh == base.mesh && base.outline == c.outline &&
               (!c.outline || base.outlineMode == c.outlineMode);
      });
}

std::vector<RatioSummary> hullOverSobelRatios(const std::vector<BenchMeasurement>& measurements,
                                              std::string_view series) {
  return ratios(
      measurements, series,
      [](const BenchCase& c) { return c.outline && c.outlineMode == OutlineMode::Hull; },
      [](const BenchCase& c, const BenchCase& base) {
        return base.outline && base.outlineMode == OutlineMode::Sobel &&
               base.pipeline == c.pipeline && sameSize(c.size, base.size) && c.mesh == base.mesh &&
               base.shadows == c.shadows;
      });
}

std::vector<RatioSummary> seriesRatios(const std::vector<BenchMeasurement>& measurements,
                                       std::string_view part, std::string_view whole) {
  std::vector<RatioSummary> summaries;
  for (const BenchMeasurement& m : measurements) {
    if (const std::optional<double> ratio = pairedRatio(m, m, part, whole))
      accumulate(summaries, m.config, *ratio);
  }
  return finish(std::move(summaries));
}

std::vector<ExponentFit> pixelExponents(const std::vector<BenchMeasurement>& measurements,
                                        std::string_view series) {
  return fits(
      measurements, series, [](const BenchCase& c) { return c.mesh + extraPassesLabel(c); },
      [](const BenchCase& c) { return double(c.size.width) * double(c.size.height); });
}

std::vector<ExponentFit> triangleExponents(const std::vector<BenchMeasurement>& measurements,
                                           std::string_view series) {
  return fits(
      measurements, series,
      [](const BenchCase& c) {
        std::string key = sizeLabel(c.size);
        if (!c.family.empty()) {  // knots fit together; each model file is its own family
          key += ' ';
          key += c.family;
        }
        key += extraPassesLabel(c);
        return key;
      },
      [](const BenchCase& c) { return double(c.triangles); });
}

}  // namespace celvk
