// Every shading pipeline of celvk, built once up front from the build's SPIR-V through one
// pipeline cache, with the descriptor-set layouts and pipeline layout they share. Building
// them all before any frame is what lets an app swap pipelines from one frame to the next
// with no creation and no stall in the loop.
#pragma once

#include <array>
#include <filesystem>

#include "core/handle.h"
#include "scene/shading.h"

namespace celvk {

class Context;

struct TargetFormats {
  VkFormat color = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth = VK_FORMAT_D32_SFLOAT;
};

class ShadingPipelines {
 public:
  ShadingPipelines(const Context& context, const std::filesystem::path& shaderDirectory,
                   TargetFormats formats);

  VkPipeline pipeline(Shading shading) const {
    return pipelines_[static_cast<std::size_t>(shading)].get();
  }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout frameSetLayout() const { return frameSetLayout_.get(); }
  VkDescriptorSetLayout materialSetLayout() const { return materialSetLayout_.get(); }
  const TargetFormats& formats() const { return formats_; }

 private:
  TargetFormats formats_;
  DescriptorSetLayoutHandle frameSetLayout_;
  DescriptorSetLayoutHandle materialSetLayout_;
  PipelineLayoutHandle layout_;
  PipelineCacheHandle cache_;
  std::array<PipelineHandle, kShadings.size()> pipelines_;
};

}  // namespace celvk
