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

#include "engine/scene/shading.h"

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

// Shadows tinted instead of darkened: the unlit bands tend to a shade colour,
// mix(shade, base, band), where the shade stands in for the material's diffuse (so the
// lights' colour, vertex colours and the base colour texture multiply it as they do the
// base). Black is the paper exactly. Materials with their own (Material::shadeColor, or
// MToon's shadeColorFactor) keep it unless `override` is set.
struct ToonShade {
  bool enabled = false;
  glm::vec3 color{0.0f, 0.0f, 0.0f};  // for materials without their own
  bool override = false;              // `color` for every material
  bool operator==(const ToonShade&) const = default;
};

// The detail axis of the X-Toon map (Barla et al., NPAR 2006).
enum class XToonAxis : std::uint32_t { Depth = 0, NDotV = 1 };

// The band factor from an image indexed by (intensity, detail): detail from the eye
// distance z, 1 - log(z / near) / log(far / near) (Barla's depth-based level of
// abstraction; near = far = 0: the camera's planes), or from the orientation, |N.V|^power.
struct XToon {
  bool enabled = false;
  XToonAxis axis = XToonAxis::Depth;
  float nearDistance = 0.0f;  // 0 with far 0: the camera's near and far planes
  float farDistance = 0.0f;
  float power = 1.0f;  // N.V axis: >= 0
  bool operator==(const XToon&) const = default;
};

// What the cel pipelines draw instead of their colour, for looking inside the shading
// (the outline's edge mask is the outline's own view, OutlineSettings::maskOnly).
// Shadow: the lights' shadow visibility, white where every light reaches the point, black
// where none does (weighted like the intensity; white everywhere with shadows off).
// FaceShadow: on face-shadow materials, for the first light, red the threshold map's value,
// green the threshold t, blue 1 where lit (scene/face_shadow.h); dark grey elsewhere.
enum class DebugView : std::uint32_t { None = 0, Normals, NDotL, Band, Depth, Shadow, FaceShadow };
inline constexpr std::array<std::string_view, 7> kDebugViewNames{
    "none", "normals", "n-dot-l", "band", "depth", "shadow", "face-shadow"};
std::optional<DebugView> findDebugView(std::string_view name);
std::string debugViewList();  // "none, normals, ..."

struct ToonSettings {
  // Each of the M band steps smoothed over about one pixel (fwidth of the intensity), so
  // band edges are anti-aliased instead of stair-stepped (also the highlight's and rim's).
  bool bandAntialiasing = false;
  ToonSpecular specular;
  ToonRim rim;
  ToonShade shade;
  // The band factor from the scene's 1D ramp (Scene::toonRamp, Lake et al., NPAR 2000)
  // instead of toonify(); with X-Toon on as well, X-Toon wins.
  bool ramp = false;
  XToon xtoon;
  // Materials that carry MToon (Material::mtoon) shade as VRMC_materials_mtoon does
  // (docs/rendering.md "MToon"); the others keep the paper's bands.
  bool mtoon = false;
  // A debug view replaces the colour, so with one on the other options are not built in;
  // with a pipeline other than cel or cel-pixel, the renderer draws it with cel.
  DebugView debugView = DebugView::None;
  bool operator==(const ToonSettings&) const = default;
};

std::optional<XToonAxis> findXToonAxis(std::string_view name);  // "depth", "n-dot-v"
std::string_view xtoonAxisName(XToonAxis axis);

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
