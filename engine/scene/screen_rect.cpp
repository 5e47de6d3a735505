#include "engine/scene/screen_rect.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace celvk {

std::optional<PixelRect> projectedRect(const glm::mat4& clipFromObject, const Bounds& box,
                                       std::uint32_t width, std::uint32_t height) {
  std::array<glm::vec4, 8> clip;
  for (int corner = 0; corner < 8; ++corner) {
    clip[corner] = clipFromObject * glm::vec4(box.corner(corner), 1.0f);
    if (!std::isfinite(clip[corner].x) || !std::isfinite(clip[corner].y) ||
        !std::isfinite(clip[corner].z) || !std::isfinite(clip[corner].w))
      return std::nullopt;
  }
  // The view volume is -w <= x, y <= w, 0 <= z <= w: six planes, each linear in the point.
  // With all corners outside one of them, so is the whole (convex) box: nothing is drawn.
  // Each plane is moved out by a little of w (>= 0 wherever anything is drawn), so that the
  // device, rounding a vertex near a plane to its other side, never draws what is culled.
  constexpr float kSlack = 1e-5f;
  const auto distance = [](const glm::vec4& plane, const glm::vec4& p) {
    return glm::dot(plane, p) + kSlack * p.w;
  };
  const std::array<glm::vec4, 6> planes{
      {{1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {0, -1, 0, 1}, {0, 0, 1, 0}, {0, 0, -1, 1}}};
  for (const glm::vec4& plane : planes)
    if (std::all_of(clip.begin(), clip.end(),
                    [&](const glm::vec4& p) { return distance(plane, p) < 0.0f; }))
      return PixelRect{};

  // What the rasterizer can draw of the box lies in its part in front of the near plane
  // (z >= 0, with the slack), a convex polytope whose vertices are the corners there and the points
  // where edges cross the plane; a perspective projection maps it into the convex hull of those
  // vertices' projections, so their extremes bound every covered pixel. The near plane
  // keeps w >= near > 0 for a perspective and w = 1 for an orthographic projection.
  glm::vec2 low(INFINITY), high(-INFINITY);
  bool bounded = true;
  const auto add = [&](const glm::vec4& p) {
    if (!(p.w > 1e-6f)) {
      bounded = false;
      return;
    }
    const glm::vec2 ndc = glm::vec2(p) / p.w;
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  };
  std::array<float, 8> nearSide;
  for (int corner = 0; corner < 8; ++corner) nearSide[corner] = distance(planes[4], clip[corner]);
  for (int corner = 0; corner < 8; ++corner) {
    if (nearSide[corner] >= 0.0f) add(clip[corner]);
    for (int axis = 1; axis < 8; axis <<= 1) {  // the edges from this corner towards max
      if (corner & axis) continue;
      const float a = nearSide[corner], b = nearSide[corner | axis];
      if ((a < 0.0f) != (b < 0.0f)) add(glm::mix(clip[corner], clip[corner | axis], a / (a - b)));
    }
  }
  // No perspective bounds what reaches a non-positive w in front of the near plane.
  if (!bounded) return std::nullopt;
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
