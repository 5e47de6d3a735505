// The shading pipelines celvk offers, their names, and the paper's quantization on the
// CPU: the reference the tests check the GPU against (shaders/lighting.glsl is the GPU twin).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

namespace celvk {

enum class Shading : std::uint32_t {
  Flat,       // unlit material diffuse: the baseline of every performance ratio
  Gouraud,    // the paper's Phong illumination per vertex, interpolated
  Phong,      // the same illumination per fragment
  Cel,        // the paper's cel shader: intensity per vertex, quantized per fragment
  CelVertex,  // the paper's rejected first attempt: quantized per vertex, interpolated
  CelPixel,   // beyond the paper: intensity per fragment from the interpolated normal
};

struct ShadingInfo {
  Shading shading;
  std::string_view name;
  std::string_view description;
};

inline constexpr std::array<ShadingInfo, 6> kShadings{{
    {Shading::Flat, "flat", "unlit material diffuse (performance baseline)"},
    {Shading::Gouraud, "gouraud", "Phong illumination per vertex, interpolated (the paper)"},
    {Shading::Phong, "phong", "Phong illumination per fragment"},
    {Shading::Cel, "cel", "the paper's cel shader: ceil(intensity * M) / M per fragment"},
    {Shading::CelVertex, "cel-vertex", "quantized per vertex, then interpolated (rejected)"},
    {Shading::CelPixel, "cel-pixel", "cel with intensity per fragment (beyond the paper)"},
}};

// Whether the pipeline reads the lights (every one but flat): only those draw shadows.
constexpr bool readsLights(Shading shading) {
  return shading != Shading::Flat;
}

constexpr std::string_view shadingName(Shading shading) {
  return kShadings[static_cast<std::size_t>(shading)].name;
}

constexpr std::optional<Shading> findShading(std::string_view name) {
  for (const ShadingInfo& info : kShadings)
    if (info.name == name) return info.shading;
  return std::nullopt;
}

// The paper's toonify(): ceil(intensity * M) / M. The paper claims intensity = L.N lies in
// [0, 1], but a dot product of unit vectors can be negative (surfaces facing away from the
// light), so it is clamped to [0, 1] first; faces turned away get band 0 (black).
inline float toonify(float intensity, std::uint32_t levels) {
  const float m = static_cast<float>(levels);
  return std::ceil(std::clamp(intensity, 0.0f, 1.0f) * m) / m;
}

}  // namespace celvk
