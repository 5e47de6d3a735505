// The optional Sobel outline pass (its settings are scene data: scene/outline.h): its pipelines
// (built with the shading pipelines, before any frame), and the per-renderer descriptor set that
// points it at the scene pass's normal-depth target. With the outline off none of this runs, and
// the scene pass uses pipelines that write no normal-depth target.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>

#include "engine/core/handle.h"
#include "engine/scene/outline.h"
#include "engine/scene/screen_rect.h"

namespace celvk {

class Context;

// How far from a covered pixel the Sobel pass can mark one: a background pixel is marked
// when a surface lies `spacing` (width / 2) pixels away along an axis or diagonal; one
// pixel more covers the rounding of the objects' screen rectangles.
std::int32_t outlineMargin(const OutlineSettings& settings);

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
