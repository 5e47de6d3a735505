// Every shading pipeline of celvk, built once up front from the build's SPIR-V through one
// pipeline cache, with the descriptor-set layouts and pipeline layout they share. Building
// them all before any frame is what lets an app swap pipelines from one frame to the next
// with no creation and no stall in the loop.
#pragma once

#include <array>
#include <filesystem>

#include "core/handle.h"
#include "render/outline_pass.h"
#include "scene/shading.h"

namespace celvk {

class Context;

struct TargetFormats {
  VkFormat color = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth = VK_FORMAT_D32_SFLOAT;
  // Eye normal (xyz) and linear depth (w) for the outline pass: 16-bit float keeps depth
  // differences of a few pixels' size visible at the far plane.
  VkFormat normalDepth = VK_FORMAT_R16G16B16A16_SFLOAT;
};

class ShadingPipelines {
 public:
  ShadingPipelines(const Context& context, const std::filesystem::path& shaderDirectory,
                   TargetFormats formats);

  // `normalDepth`: the variant that also writes the outline pass's normal-depth target.
  VkPipeline pipeline(Shading shading, bool normalDepth = false) const {
    return pipelines_[index(shading, normalDepth)].get();
  }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout frameSetLayout() const { return frameSetLayout_.get(); }
  VkDescriptorSetLayout materialSetLayout() const { return materialSetLayout_.get(); }
  const TargetFormats& formats() const { return formats_; }
  const OutlinePipelines& outline() const { return outline_; }

 private:
  TargetFormats formats_;
  DescriptorSetLayoutHandle frameSetLayout_;
  DescriptorSetLayoutHandle materialSetLayout_;
  PipelineLayoutHandle layout_;
  PipelineCacheHandle cache_;
  static std::size_t index(Shading shading, bool normalDepth) {
    return static_cast<std::size_t>(shading) + (normalDepth ? kShadings.size() : 0);
  }
  std::array<PipelineHandle, 2 * kShadings.size()> pipelines_;
  OutlinePipelines outline_;
};

}  // namespace celvk
