// The paper's Results figure as one headless image: the same scene in two pipelines side by
// side (left, right), each half framed for its own aspect. celvk-render --compare and
// celvk-demo without a display both draw it.
#pragma once

#include <array>

#include "engine/render/renderer.h"
#include "engine/scene/rgba_image.h"

namespace celvk {

class Context;
class GpuScene;
class ShadingPipelines;
struct Scene;

// The widths of the two halves of a `width`-pixel image: the left gets the floor.
std::array<std::uint32_t, 2> halfWidths(std::uint32_t width);

// Renders `scene` at `size` with `settings`, the left half in shadings[0] and the right in
// shadings[1]. Throws celvk::Error when `size` is narrower than 2 pixels or beyond the device.
RgbaImage renderSideBySide(const Context& context, const ShadingPipelines& pipelines,
                           GpuScene& gpuScene, const Scene& scene, const FrameSettings& settings,
                           const std::array<Shading, 2>& shadings, VkExtent2D size);

// Places `right` to the right of `left` (same height) in one image.
RgbaImage joinSideBySide(const RgbaImage& left, const RgbaImage& right);

}  // namespace celvk
