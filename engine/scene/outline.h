// The outline as scene data: its mode (Sobel or inverted hull), colour, width and
// thresholds, as scene files, flags and the demo set it. The passes that draw it are
// render/outline_pass.h and render/hull_outline_pass.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/glm.hpp>

namespace celvk {

// Sobel: edges found in the scene pass's normal and depth (render/outline_pass.h). Hull: the
// inverted hull of Raskar and Cohen, 1999 (render/hull_outline_pass.h).
enum class OutlineMode { Sobel, Hull };
enum class OutlineWidthUnits { Pixels, World };  // the hull's width; Sobel is always in pixels
// Where the Sobel pass runs: on the tiles near the objects (the default), or over the
// whole target, which gives the same picture (tests compare them) at more cost.
enum class OutlineCoverage { Tiles, Target };

struct OutlineSettings {
  bool enabled = false;
  OutlineMode mode = OutlineMode::Sobel;
  glm::vec3 color{0.0f, 0.0f, 0.0f};
  float widthPixels = 2.0f;        // line width in output pixels, 1..kMaxOutlineWidth
  float depthThreshold = 0.05f;    // a silhouette where depth jumps by this fraction
  float normalThreshold = 1.2f;    // Sobel magnitude of the normals that marks a crease
  float grazingCorrection = 1.0f;  // raises the depth threshold on surfaces seen edge-on
  bool maskOnly = false;           // debug view: the edge mask alone, white on black
  OutlineWidthUnits widthUnits = OutlineWidthUnits::Pixels;  // hull only
  float widthWorld = 0.02f;  // hull width in world units, with widthUnits World
  OutlineCoverage coverage = OutlineCoverage::Tiles;  // Sobel only
};

inline constexpr float kMaxOutlineWidth = 8.0f;
// The tiles of the Sobel pass's coverage (scene/tile_cover.h): a multiple of llvmpipe's
// 4 x 4 shading blocks; smaller tiles follow the silhouette closer, with more draws.
inline constexpr std::uint32_t kOutlineTileSize = 16;

inline bool sobelOutline(const OutlineSettings& s) {
  return s.enabled && s.mode == OutlineMode::Sobel;
}
inline bool hullOutline(const OutlineSettings& s) {
  return s.enabled && s.mode == OutlineMode::Hull;
}

// The names flags and scene files use: "sobel" / "hull", "pixels" / "world".
constexpr std::string_view outlineModeName(OutlineMode mode) {
  return mode == OutlineMode::Hull ? "hull" : "sobel";
}
constexpr std::string_view outlineWidthUnitsName(OutlineWidthUnits units) {
  return units == OutlineWidthUnits::World ? "world" : "pixels";
}
constexpr std::optional<OutlineMode> outlineModeFromName(std::string_view name) {
  if (name == "sobel") return OutlineMode::Sobel;
  if (name == "hull") return OutlineMode::Hull;
  return std::nullopt;
}
constexpr std::optional<OutlineWidthUnits> outlineWidthUnitsFromName(std::string_view name) {
  if (name == "pixels") return OutlineWidthUnits::Pixels;
  if (name == "world") return OutlineWidthUnits::World;
  return std::nullopt;
}

}  // namespace celvk
