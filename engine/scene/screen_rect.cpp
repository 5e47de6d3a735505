#include "scene/screen_rect.h"

#include <algorithm>
#include <cmath>

namespace celvk {

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

std::optional<PixelRect> projectedRect(const glm::mat4& clipFromObject, const Bounds& box,
                                       std::uint32_t width, std::uint32_t height) {
  // A perspective projection maps the box, a convex set in front of the eye, into the
  // convex hull of its projected corners, so their extremes bound every covered pixel.
  glm::vec2 low(INFINITY), high(-INFINITY);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 clip = clipFromObject * glm::vec4(box.corner(corner), 1.0f);
    if (!(clip.w > 1e-6f)) return std::nullopt;  // also NaN
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  }
  const glm::vec2 size{float(width), float(height)};
  // NDC -1..1 spans the target; a pixel is covered when its centre is inside, so
  // flooring the low edge and taking the next integer above the high edge keeps every
  // covered pixel (plus at most one more on each side).
  const glm::vec2 first = glm::floor((low * 0.5f + 0.5f) * size);
  const glm::vec2 last = glm::floor((high * 0.5f + 0.5f) * size) + 1.0f;
  const glm::vec2 clampedFirst = glm::clamp(first, glm::vec2(0.0f), size);
  const glm::vec2 clampedLast = glm::clamp(last, glm::vec2(0.0f), size);
  return PixelRect{std::int32_t(clampedFirst.x), std::int32_t(clampedFirst.y),
                   std::int32_t(clampedLast.x), std::int32_t(clampedLast.y)};
}

}  // namespace celvk
