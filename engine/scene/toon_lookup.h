// The toon lookups of the cel pipelines as CPU texels: the 1D ramp indexed by the intensity
// (Lake et al., NPAR 2000) and the 2D X-Toon map indexed by (intensity, detail) (Barla et al.,
// NPAR 2006). Texels are factors that multiply the lit colour, as toonify()'s band does; an
// image file's bytes map to v / 255 unchanged (no sRGB decoding: celvk writes colours
// unencoded into a UNORM target, so a ramp byte of 128 gives what a band of 128/255 gives).
// Image files are read by io/toon_lookup_file.h; the GPU copies are made by GpuScene
// (render/toon_textures.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/rgba_image.h"

namespace celvk {

struct ToonLookup {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<glm::vec4> texels;  // row-major, top row first; rgb used, alpha ignored
  bool empty() const { return texels.empty(); }
  bool operator==(const ToonLookup&) const = default;
};

// A colour stop of a ramp: `color` from intensity `at` up to the next stop's.
struct ColorStop {
  float at = 0.0f;        // 0..1
  glm::vec3 color{0.0f};  // linear factors, >= 0
  bool operator==(const ColorStop&) const = default;
};

// Where a toon lookup came from, as a scene file says it (io/scene_file.h, scene_writer.h):
// an image file, colour stops (a ramp only), or neither: the built-in default.
struct ToonLookupSource {
  std::filesystem::path image;
  std::vector<ColorStop> stops;
  bool builtin() const { return image.empty() && stops.empty(); }
  bool operator==(const ToonLookupSource&) const = default;
};

// Texels of a ramp made from colour stops: enough that stops 1/256 apart stay apart.
inline constexpr std::uint32_t kRampTexels = 256;

// The problem with `stops` as a ramp ("at least one stop is needed", "stop 2: at 0.3 is
// not after the previous stop's 0.5", ...), or empty when they are valid: at least one,
// each `at` in 0..1 and greater than the previous, colours finite and >= 0.
std::string colorStopsProblem(const std::vector<ColorStop>& stops);

// kRampTexels texels, each the colour of the last stop at or before its centre (the first
// stop's before it). Throws celvk::Error with colorStopsProblem().
ToonLookup rampFromStops(const std::vector<ColorStop>& stops);

// The first row of `image` (a 1-pixel-high ramp, or any 2D image) / the whole image.
ToonLookup rampFromImage(const RgbaImage& image);
ToonLookup lookupFromImage(const RgbaImage& image);

// What the options use when the scene gives none: a three-tone grey ramp (0.3 below 0.35,
// 0.65 below 0.75, then 1), and an X-Toon map whose top row (detail 1) is that ramp and
// whose bands fade to a flat 0.8 towards the bottom row (detail 0: far, or seen edge-on).
ToonLookup defaultRamp();
ToonLookup defaultXToon();

// The texel of `lookup`'s first row that intensity `i` picks (floor(i * width), clamped),
// as the shader's texelFetch does: the CPU twin for tests.
glm::vec4 rampTexel(const ToonLookup& lookup, float intensity);

}  // namespace celvk
