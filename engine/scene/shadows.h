// Cast shadows as scene data: whether they are drawn, the shadow maps' size, their biases
// and filtering. Each light says for itself whether it casts (Light::castShadows); the
// renderer draws one depth map per casting light (six for a point light) before the scene
// pass (render/shadow_pass.h), and the lit pipelines read them (shaders/shadows.glsl).
#pragma once

#include <cstdint>

namespace celvk {

inline constexpr std::uint32_t kMinShadowResolution = 16;
inline constexpr std::uint32_t kMaxShadowResolution = 8192;  // and the device's image limit

// The largest biases accepted (texels; the rasterizer's slope factor): beyond them a
// point moves off its map and every shadow disappears without a word.
inline constexpr float kMaxShadowBias = 64.0f;

struct ShadowSettings {
  bool enabled = false;
  std::uint32_t resolution = 2048;  // texels per side of each map, kMin..kMaxShadowResolution
  // Constant bias: the receiving point is moved this many shadow-map texels towards the
  // light before it is compared, so a lit surface never shadows itself (acne).
  // 0..kMaxShadowBias.
  float bias = 1.0f;
  // Slope-scaled bias, the rasterizer's depthBiasSlopeFactor in the shadow pass: the
  // depth written grows with the surface's slope as the light sees it. 0..kMaxShadowBias.
  float slopeBias = 1.5f;
  // Percentage-closer filtering: 1 (off: hard edges, like the bands), 3 or 5 texels square.
  std::uint32_t pcf = 1;
  bool operator==(const ShadowSettings&) const = default;
};

// Whether `pcf` is one of the kernel sizes the shaders support (1, 3, 5).
constexpr bool validShadowPcf(std::uint32_t pcf) {
  return pcf == 1 || pcf == 3 || pcf == 5;
}

}  // namespace celvk
