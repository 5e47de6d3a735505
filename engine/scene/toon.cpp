// The toon options' feature bits and their names.
#include "engine/scene/toon.h"

#include <array>
#include <string_view>

#include "shaders/shared/interface.h"

namespace celvk {
namespace {

struct FeatureName {
  std::uint32_t bit;
  std::string_view name;
};
constexpr std::array<FeatureName, 7> kFeatureNames{{
    {TOON_BAND_AA, "band-aa"},
    {TOON_SPECULAR, "specular"},
    {TOON_RIM, "rim"},
    {TOON_SHADE, "shade"},
    {TOON_RAMP, "ramp"},
    {TOON_XTOON, "xtoon"},
    {TOON_MTOON, "mtoon"},
}};

}  // namespace

std::optional<DebugView> findDebugView(std::string_view name) {
  for (std::size_t i = 0; i < kDebugViewNames.size(); ++i)
    if (kDebugViewNames[i] == name) return static_cast<DebugView>(i);
  return std::nullopt;
}

std::string debugViewList() {
  std::string list;
  for (std::string_view name : kDebugViewNames)
    list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

std::optional<XToonAxis> findXToonAxis(std::string_view name) {
  if (name == "depth") return XToonAxis::Depth;
  if (name == "n-dot-v") return XToonAxis::NDotV;
  return std::nullopt;
}

std::string_view xtoonAxisName(XToonAxis axis) {
  return axis == XToonAxis::NDotV ? "n-dot-v" : "depth";
}

std::uint32_t toonFeatures(const ToonSettings& settings) {
  if (settings.debugView != DebugView::None)
    return static_cast<std::uint32_t>(settings.debugView) << TOON_DEBUG_SHIFT;
  std::uint32_t features = 0;
  if (settings.bandAntialiasing) features |= TOON_BAND_AA;
  if (settings.specular.enabled) features |= TOON_SPECULAR;
  if (settings.rim.enabled) features |= TOON_RIM;
  if (settings.shade.enabled) features |= TOON_SHADE;
  // With both, the shader draws X-Toon (toon.glsl's toonBandColor): it generalizes the ramp.
  if (settings.ramp) features |= TOON_RAMP;
  if (settings.xtoon.enabled) features |= TOON_XTOON;
  if (settings.mtoon) features |= TOON_MTOON;
  return features;
}

std::vector<std::uint32_t> featureSubsets(std::uint32_t mask) {
  // Counting down through the submasks of `mask` visits each exactly once.
  std::vector<std::uint32_t> subsets;
  for (std::uint32_t subset = mask;; subset = (subset - 1) & mask) {
    subsets.insert(subsets.begin(), subset);
    if (subset == 0) break;
  }
  return subsets;
}

std::optional<std::uint32_t> findToonFeature(std::string_view name) {
  for (const FeatureName& feature : kFeatureNames)
    if (feature.name == name) return feature.bit;
  return std::nullopt;
}

std::string toonFeatureList() {
  std::string list;
  for (const FeatureName& feature : kFeatureNames)
    list += (list.empty() ? "" : ", ") + std::string(feature.name);
  return list;
}

ToonSettings toonSettingsFor(std::uint32_t features) {
  ToonSettings settings;
  settings.bandAntialiasing = (features & TOON_BAND_AA) != 0;
  settings.specular.enabled = (features & TOON_SPECULAR) != 0;
  settings.rim.enabled = (features & TOON_RIM) != 0;
  settings.shade.enabled = (features & TOON_SHADE) != 0;
  settings.ramp = (features & TOON_RAMP) != 0;
  settings.xtoon.enabled = (features & TOON_XTOON) != 0;
  settings.mtoon = (features & TOON_MTOON) != 0;
  return settings;
}

std::string toonFeatureNames(std::uint32_t features) {
  std::string names;
  // Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string.
  const auto add = [&names](std::string_view prefix, std::string_view name) {
    if (!names.empty()) names += '+';
    names += prefix;
    names += name;
  };
  for (const FeatureName& feature : kFeatureNames)
    if (features & feature.bit) add("", feature.name);
  const std::uint32_t view = (features & TOON_DEBUG_MASK) >> TOON_DEBUG_SHIFT;
  if (view != 0 && view < kDebugViewNames.size()) add("debug-", kDebugViewNames[view]);
  return names.empty() ? "none" : names;
}

}  // namespace celvk
