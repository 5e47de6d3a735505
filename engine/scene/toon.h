// Toon-shading options beyond the paper for the cel pipelines (cel, cel-pixel): band-edge
// anti-aliasing, a hard-stepped specular highlight and a rim light. Each option that changes the
// shader's code is a bit of the TOON_FEATURES specialization constant (shared/interface.h), so a
// pipeline pays only for the options it was built with; off, the cel pipelines are exactly the
// paper's.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/shading.h"

namespace celvk {

// A quantized Blinn-Phong highlight: on where the half vector H lies within `sizeDegrees`
// of the normal (pow(N.H, shininess) is monotone in N.H, so thresholding it is thresholding
// the angle; no exponent needed), off beyond `sizeDegrees + softnessDegrees`, a smooth
// ramp between. Added per light, times the light's specular colour.
struct ToonSpecular {
  bool enabled = false;
  float sizeDegrees = 15.0f;     // 0..90
  float softnessDegrees = 0.0f;  // 0..90: 0 is a hard step
  glm::vec3 color{1.0f, 1.0f, 1.0f};
  bool operator==(const ToonSpecular&) const = default;
};

// A rim light: `color` added where 1 - N.V (V towards the eye) exceeds 1 - `width`, the
// band along the silhouette.
struct ToonRim {
  bool enabled = false;
  float width = 0.3f;  // 0..1 of the 1 - N.V range
  glm::vec3 color{1.0f, 1.0f, 1.0f};
  bool operator==(const ToonRim&) const = default;
};

// What the cel pipelines draw instead of their colour, for looking inside the shading
// (the outline's edge mask is the outline's own view, OutlineSettings::maskOnly).
enum class DebugView : std::uint32_t { None = 0, Normals, NDotL, Band, Depth };
inline constexpr std::array<std::string_view, 5> kDebugViewNames{"none", "normals", "n-dot-l",
                                                                 "band", "depth"};
std::optional<DebugView> findDebugView(std::string_view name);
std::string debugViewList();  // "none, normals, ..."

struct ToonSettings {
  // Each of the M band steps smoothed over about one pixel (fwidth of the intensity), so
  // band edges are anti-aliased instead of stair-stepped (also the highlight's and rim's).
  bool bandAntialiasing = false;
  ToonSpecular specular;
  ToonRim rim;
  // A debug view replaces the colour, so with one on the other options are not built in;
  // with a pipeline other than cel or cel-pixel, the renderer draws it with cel.
  DebugView debugView = DebugView::None;
  bool operator==(const ToonSettings&) const = default;
};

// The pipelines the toon options apply to; the others ignore them.
constexpr bool takesToonOptions(Shading shading) {
  return shading == Shading::Cel || shading == Shading::CelPixel;
}

// The TOON_* feature bits (shared/interface.h) a pipeline needs for `settings`.
std::uint32_t toonFeatures(const ToonSettings& settings);

// Every subset of the bits of `mask` (0 and `mask` included), each once: the variants an
// app that toggles those options at run time builds up front.
std::vector<std::uint32_t> featureSubsets(std::uint32_t mask);

// "band-aa+specular", or "none": for messages and benchmark rows.
std::string toonFeatureNames(std::uint32_t features);

// The bit of one feature name ("band-aa"), or std::nullopt; the list of every name.
std::optional<std::uint32_t> findToonFeature(std::string_view name);
std::string toonFeatureList();

// Settings with exactly `features` on, each at its default parameters (the benchmark's).
ToonSettings toonSettingsFor(std::uint32_t features);

}  // namespace celvk
