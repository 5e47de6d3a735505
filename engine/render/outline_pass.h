// The optional Sobel outline pass: its settings, its pipelines (built with the shading
// pipelines, before any frame), and the per-renderer descriptor set that points it at the
// scene pass's normal-depth target. With the outline off none of this runs, and the scene
// pass uses pipelines that write no normal-depth target.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>

#include <glm/glm.hpp>

#include "core/handle.h"
#include "scene/screen_rect.h"

namespace celvk {

class Context;

// Sobel: edges found in the scene pass's normal and depth (this file). Hull: the inverted
// hull of Raskar and Cohen, 1999 (render/hull_outline_pass.h).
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

// How far from a covered pixel the Sobel pass can mark one: a background pixel is marked
// when a surface lies `spacing` (width / 2) pixels away along an axis or diagonal; one
// pixel more covers the rounding of the objects' screen rectangles.
std::int32_t outlineMargin(const OutlineSettings& settings);

inline bool sobelOutline(const OutlineSettings& s) {
  return s.enabled && s.mode == OutlineMode::Sobel;
}
inline bool hullOutline(const OutlineSettings& s) {
  return s.enabled && s.mode == OutlineMode::Hull;
}

class OutlinePipelines {
 public:
  OutlinePipelines(const Context& context, const std::filesystem::path& shaderDirectory,
                   VkFormat colorFormat);

  VkPipeline overlay() const { return overlay_.get(); }
  VkPipeline mask() const { return mask_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout setLayout() const { return setLayout_.get(); }
  // Shader hot reload: takes `rebuilt`'s pipelines (its layouts are identically defined)
  // and returns the replaced ones, for the caller to retire.
  std::array<PipelineHandle, 2> replacePipelines(OutlinePipelines&& rebuilt);

 private:
  DescriptorSetLayoutHandle setLayout_;
  PipelineLayoutHandle layout_;
  PipelineHandle overlay_;  // blends the line colour over the shaded image
  PipelineHandle mask_;     // writes the mask, no blending
};

// The outline pass's input binding for one normal-depth image.
class OutlineInput {
 public:
  OutlineInput(const Context& context, const OutlinePipelines& pipelines, VkImageView normalDepth);

  // Draws the outline into the colour attachment `target` (in COLOR_ATTACHMENT_OPTIMAL,
  // its contents kept); the normal-depth image must be in SHADER_READ_ONLY_OPTIMAL.
  // `regions` are disjoint rectangles of the target that hold every pixel within
  // outlineMargin() of the objects (TileCover::rects(), from GpuScene::markCoverage): the
  // pass shades them, one draw each, and skips the rest of the target, where no line can
  // be (the mask view clears it to black).
  void record(VkCommandBuffer commands, const OutlinePipelines& pipelines, VkImageView target,
              VkExtent2D extent, std::span<const PixelRect> regions,
              const OutlineSettings& settings) const;

 private:
  SamplerHandle sampler_;
  DescriptorPoolHandle pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // owned by pool_
};

}  // namespace celvk
