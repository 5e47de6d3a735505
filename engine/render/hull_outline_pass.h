// The inverted-hull outline (Raskar and Cohen, 1999), the second outline mode beside the
// Sobel pass (render/outline_pass.h): its pipeline, built with the shading pipelines before
// any frame, and the pass that draws every object's hull over the scene pass's colour and
// depth. It reads geometry, not pixels: no normal-depth target, and its cost grows with
// triangles instead of pixels.
#pragma once

#include <cstdint>
#include <filesystem>

#include "engine/core/handle.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/outline_pass.h"

namespace celvk {

class Context;

class HullOutlinePipelines {
 public:
  HullOutlinePipelines() = default;
  // The layout holds the shading pipelines' sets (GpuScene::draw binds both) and push
  // constants for DrawConstants plus HullOutlineConstants.
  HullOutlinePipelines(const Context& context, const std::filesystem::path& shaderDirectory,
                       VkFormat colorFormat, VkFormat depthFormat,
                       VkDescriptorSetLayout frameSetLayout,
                       VkDescriptorSetLayout materialSetLayout);

  VkPipeline pipeline() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  // Shader hot reload: swaps in `rebuilt`'s pipeline (built from identical set layouts, so
  // compatible with this layout) and returns the old one, to be retired by the caller.
  PipelineHandle replacePipeline(HullOutlinePipelines&& rebuilt);

 private:
  PipelineLayoutHandle layout_;
  PipelineHandle pipeline_;  // front faces culled, depth test and write on, cull mode dynamic
};

struct HullOutlineTargets {
  VkImageView color;  // COLOR_ATTACHMENT_OPTIMAL, the scene pass's colour
  VkImage colorImage;
  VkImageView depth;  // DEPTH_ATTACHMENT_OPTIMAL, the scene pass's depth (stored)
  VkImage depthImage;
  VkExtent2D extent;
};

// Draws the hulls of `options.objects` of `scene` (updateFrame() done for `slot`) into
// `targets`, after the scene pass. With settings.maskOnly the colour and depth are cleared
// first and the objects are drawn black under white hulls: the outline alone.
void recordHullOutline(VkCommandBuffer commands, const HullOutlinePipelines& pipelines,
                       const GpuScene& scene, uint32_t slot, const HullOutlineTargets& targets,
                       const OutlineSettings& settings, const DrawOptions& options);

}  // namespace celvk
