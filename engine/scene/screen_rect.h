// Where a bounding box lands on screen: the pixel rectangle that full-screen passes which
// only matter near the objects (the outline) can restrict themselves to.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "engine/scene/mesh.h"

namespace celvk {

// Pixels [x0, x1) x [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
  std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// The pixels of a width x height target that `box` (object space) can cover under
// `clipFromObject` (projection * view * model, Vulkan clip space, y down), clipped to the
// target; empty when the box lies outside the view volume. A box that the near plane cuts
// is cut there first, so a box reaching behind the eye still gets the rectangle of its
// visible part. nullopt only where no rectangle bounds it (a non-finite corner, or a
// projection that is not a perspective or orthographic one).
// Conservative: every pixel whose centre a triangle inside the box covers is inside.
std::optional<PixelRect> projectedRect(const glm::mat4& clipFromObject, const Bounds& box,
                                       std::uint32_t width, std::uint32_t height);

}  // namespace celvk
