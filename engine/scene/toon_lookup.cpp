// Ramp and X-Toon texels from colour stops and decoded images (files: io/toon_lookup_file.h).
#include "engine/scene/toon_lookup.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/check.h"

namespace celvk {
namespace {

std::string formatted(float number) {
  std::ostringstream stream;
  stream << number;
  return stream.str();
}

ToonLookup fromRows(const RgbaImage& image, std::uint32_t rows) {
  ToonLookup lookup{.width = image.width, .height = rows};
  lookup.texels.reserve(std::size_t(image.width) * rows);
  for (std::uint32_t y = 0; y < rows; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      lookup.texels.push_back(glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f);
    }
  return lookup;
}

}  // namespace

std::string colorStopsProblem(const std::vector<ColorStop>& stops) {
  if (stops.empty()) return "at least one colour stop is needed";
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const ColorStop& stop = stops[i];
    const std::string which = "stop " + std::to_string(i);
    if (!(stop.at >= 0.0f && stop.at <= 1.0f))
      return which + ": at " + formatted(stop.at) + " is not in 0..1";
    if (i > 0 && !(stop.at > stops[i - 1].at))
      return which + ": at " + formatted(stop.at) + " is not after the previous stop's " +
             formatted(stops[i - 1].at) + " (stops are sorted by at)";
    for (int c = 0; c < 3; ++c)
      if (!(stop.color[c] >= 0.0f && std::isfinite(stop.color[c])))
        return which + ": colour components must be finite and >= 0";
  }
  return {};
}

ToonLookup rampFromStops(const std::vector<ColorStop>& stops) {
  if (const std::string problem = colorStopsProblem(stops); !problem.empty()) throw Error(problem);
  ToonLookup lookup{.width = kRampTexels, .height = 1};
  lookup.texels.resize(kRampTexels);
  std::size_t stop = 0;
  for (std::uint32_t x = 0; x < kRampTexels; ++x) {
    const float centre = (float(x) + 0.5f) / float(kRampTexels);
    while (stop + 1 < stops.size() && stops[stop + 1].at <= centre) ++stop;
    lookup.texels[x] = glm::vec4(stops[stop].color, 1.0f);
  }
  return lookup;
}

ToonLookup rampFromImage(const RgbaImage& image) {
  return fromRows(image, 1);
}

ToonLookup lookupFromImage(const RgbaImage& image) {
  return fromRows(image, image.height);
}

ToonLookup defaultRamp() {
  return rampFromStops(
      {{0.0f, glm::vec3(0.3f)}, {0.35f, glm::vec3(0.65f)}, {0.75f, glm::vec3(1.0f)}});
}

ToonLookup defaultXToon() {
  constexpr std::uint32_t kDetailRows = 64;
  const ToonLookup ramp = defaultRamp();
  ToonLookup lookup{.width = ramp.width, .height = kDetailRows};
  lookup.texels.reserve(std::size_t(ramp.width) * kDetailRows);
  for (std::uint32_t y = 0; y < kDetailRows; ++y) {
    const float detail = 1.0f - float(y) / float(kDetailRows - 1);  // top row: full detail
    for (const glm::vec4& texel : ramp.texels)
      lookup.texels.push_back(glm::vec4(glm::mix(glm::vec3(0.8f), glm::vec3(texel), detail), 1.0f));
  }
  return lookup;
}

glm::vec4 rampTexel(const ToonLookup& lookup, float intensity) {
  const float clamped = std::clamp(intensity, 0.0f, 1.0f);
  const auto x =
      std::min<std::uint32_t>(std::uint32_t(clamped * float(lookup.width)), lookup.width - 1);
  return lookup.texels.at(x);
}

}  // namespace celvk
