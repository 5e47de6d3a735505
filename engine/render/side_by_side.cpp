// Two renders, one per half, joined on the CPU.
#include "engine/render/side_by_side.h"

#include <algorithm>
#include <cstring>

#include "engine/core/check.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/shading_pipelines.h"
#include "engine/scene/scene.h"

namespace celvk {

std::array<std::uint32_t, 2> halfWidths(std::uint32_t width) {
  return {width / 2, width - width / 2};
}

RgbaImage joinSideBySide(const RgbaImage& left, const RgbaImage& right) {
  if (left.height != right.height) throw Error("side-by-side halves differ in height");
  RgbaImage joined;
  joined.width = left.width + right.width;
  joined.height = left.height;
  joined.pixels.resize(std::size_t(joined.width) * joined.height * 4);
  for (std::uint32_t y = 0; y < joined.height; ++y) {
    std::uint8_t* row = joined.pixels.data() + std::size_t(y) * joined.width * 4;
    std::memcpy(row, left.pixels.data() + std::size_t(y) * left.width * 4, left.width * 4);
    std::memcpy(row + left.width * 4, right.pixels.data() + std::size_t(y) * right.width * 4,
                right.width * 4);
  }
  return joined;
}

RgbaImage renderSideBySide(const Context& context, const ShadingPipelines& pipelines,
                           GpuScene& gpuScene, const Scene& scene, const FrameSettings& settings,
                           const std::array<Shading, 2>& shadings, VkExtent2D size) {
  if (size.width < 2)
    throw Error("a side-by-side image needs a width of at least 2 pixels, not " +
                std::to_string(size.width));
  const std::array<std::uint32_t, 2> widths = halfWidths(size.width);
  std::array<RgbaImage, 2> halves;
  for (std::size_t side = 0; side < 2; ++side) {
    Renderer renderer(context, pipelines, {widths[side], size.height});
    FrameSettings half = settings;
    half.shading = shadings[side];
    halves[side] = renderer.renderToImage(gpuScene, scene, half);
  }
  return joinSideBySide(halves[0], halves[1]);
}

}  // namespace celvk
