// Every shading pipeline of celvk, from the build's SPIR-V through one pipeline cache, with
// the descriptor-set layouts and pipeline layout they share: all built up front, which lets
// an app swap pipelines from one frame to the next with no creation and no stall in the
// loop, or each on its first use, for an app that draws a few of them.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/handle.h"
#include "render/hull_outline_pass.h"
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
  // The shadow maps (render/shadow_pass.h): rendered as depth and sampled; the Renderer
  // checks the device can do both before it draws shadows.
  VkFormat shadowDepth = VK_FORMAT_D32_SFLOAT;
};

// When the shading pipelines are created. On lavapipe each one is an LLVM compile (about
// 12 ms; 190 ms under ASan), and the toon and debug variants make hundreds.
enum class PipelineBuild {
  UpFront,     // all in the constructor: no frame ever waits (celvk-demo's keys)
  OnFirstUse,  // each when pipeline() is first asked for it (celvk-render, the GPU tests)
};

class ShadingPipelines {
 public:
  // `wireframe`: also build line-mode variants (the demo's wireframe key); throws
  // celvk::Error when the device cannot draw lines (fillModeNonSolid).
  // `toonVariants`: the TOON_* feature masks (scene/toon.h) to build the cel pipelines
  // with, besides 0 (the paper's, always built); each mask adds 16 pipelines at most.
  // `when`: OnFirstUse still loads every SPIR-V file here (a missing or corrupt one is
  // the same error as up front) and keeps the modules for the pipelines made later; any
  // toon mask is then accepted, toonVariants or not.
  // `onlyFiles` (shader hot reload): build only the shading pipelines that use one of
  // these SPIR-V files; the others stay empty (see rebuild()).
  ShadingPipelines(const Context& context, const std::filesystem::path& shaderDirectory,
                   TargetFormats formats, bool wireframe = false,
                   std::vector<uint32_t> toonVariants = {},
                   PipelineBuild when = PipelineBuild::UpFront,
                   const std::set<std::string>* onlyFiles = nullptr);

  // Shader hot reload (celvk-demo): builds from `shaderDirectory` every pipeline (shading,
  // outline, hull) that uses one of `changedFiles` (SPIR-V file names such as
  // "cel.frag.spv") and swaps it in, layouts unchanged (the new pipelines come from
  // identically defined ones, so they are compatible). Returns the replaced pipelines for
  // the caller to destroy once no frame in flight uses them (STYLE rule 3). Throws
  // celvk::Error, with nothing swapped, when a file is missing or a pipeline fails.
  std::vector<PipelineHandle> rebuild(const Context& context,
                                      const std::filesystem::path& shaderDirectory,
                                      const std::set<std::string>& changedFiles);

  // `normalDepth`: the variant that also writes the outline pass's normal-depth target.
  // `wireframe`: the line-mode variant, which exists only when built with it.
  // `lightCount`: the lights in the frame's UBO (GpuScene::lightCount); with at most one,
  // lit shadings get their one-light variant (LIGHT_SLOTS = 1 in lighting.glsl), which
  // renders the same pixels without evaluating the MAX_LIGHTS - 1 unused slots. The
  // default, any count, gets the variant that loops over every slot.
  // `toonFeatures`: TOON_* bits for the cel pipelines (ignored by the others); throws
  // celvk::Error when that variant was not built (UpFront only).
  // OnFirstUse creates the pipeline on the first call for it: const as a cache is, and
  // like the recording that calls it, for one thread at a time.
  // `shadows`: the variant that reads the shadow maps (set SET_SHADOW, the frame's
  // ShadowUniforms); flat has none and ignores it. Throws celvk::Error when UpFront and
  // addShadowVariants() was not called.
  VkPipeline pipeline(Shading shading, bool normalDepth = false, bool wireframe = false,
                      uint32_t lightCount = UINT32_MAX, uint32_t toonFeatures = 0,
                      bool shadows = false) const;
  bool hasWireframe() const { return hasWireframe_; }
  // The shadow variants of the shading pipelines and the shadow pass's pipeline: always
  // made on first use, whatever `when` (all of them up front would double the pipelines,
  // 232 more in celvk-demo, 8 s on 2 cores, for a set most runs never draw); this loads
  // and checks their SPIR-V, which OnFirstUse does in the constructor. Throws
  // celvk::Error, with nothing added, when a file is missing or corrupt.
  bool hasShadowVariants() const;
  void addShadowVariants(const std::filesystem::path& shaderDirectory);
  // The shadow pass's depth-only pipeline (shadow.vert) and its layout: push constants only.
  VkPipeline shadowCasterPipeline() const;
  VkPipelineLayout shadowCasterLayout() const { return shadowCasterLayout_.get(); }
  VkDescriptorSetLayout shadowSetLayout() const { return shadowSetLayout_.get(); }
  // Whether the cel pipelines with `toonFeatures` were built; addToonVariant builds them
  // (16 pipelines at most; celvk-demo, for options outside its up-front set, between two
  // frames: the new pipelines are appended, the ones in use stay). Throws celvk::Error,
  // with nothing added, when a file is missing or a pipeline fails.
  bool hasToonVariant(uint32_t toonFeatures) const;
  void addToonVariant(const std::filesystem::path& shaderDirectory, uint32_t toonFeatures);
  const std::vector<uint32_t>& toonVariants() const { return toonMasks_; }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout frameSetLayout() const { return frameSetLayout_.get(); }
  VkDescriptorSetLayout materialSetLayout() const { return materialSetLayout_.get(); }
  const TargetFormats& formats() const { return formats_; }
  const OutlinePipelines& outline() const { return outline_; }
  const HullOutlinePipelines& hullOutline() const { return hullOutline_; }

 private:
  TargetFormats formats_;
  DescriptorSetLayoutHandle frameSetLayout_;
  DescriptorSetLayoutHandle materialSetLayout_;
  DescriptorSetLayoutHandle shadowSetLayout_;
  PipelineLayoutHandle layout_;
  PipelineLayoutHandle shadowCasterLayout_;
  mutable PipelineHandle shadowCaster_;  // made in shadowCasterPipeline()
  bool hasShadows_ = false;              // UpFront: addShadowVariants() done
  PipelineCacheHandle cache_;
  VkDevice device_ = VK_NULL_HANDLE;
  PipelineBuild build_ = PipelineBuild::UpFront;
  // OnFirstUse: every SPIR-V file the shading pipelines use, by file name; UpFront: those
  // of the shadow variants, after addShadowVariants().
  std::map<std::string, ShaderModuleHandle> modules_;
  // Creates the shading pipelines without shadows of toon slots [firstToonSlot, end)
  // (only those using `onlyFiles`, when given) into pipelines_.
  void build(const std::filesystem::path& shaderDirectory, std::size_t firstToonSlot,
             const std::set<std::string>* onlyFiles);
  // Loads into modules_ the SPIR-V of the pipelines without and/or with shadows, as
  // `shadowModes` lists, for pipelines made on first use.
  void loadModules(const std::filesystem::path& shaderDirectory,
                   std::initializer_list<bool> shadowModes);
  PipelineHandle createShadowCasterPipeline(VkShaderModule vertex) const;
  PipelineHandle createShadingPipeline(VkShaderModule vertex, VkShaderModule fragment,
                                       bool normalDepth, bool lines, bool oneLight,
                                       uint32_t toonFeatures) const;
  // The slot of `toonFeatures` in toonMasks_; OnFirstUse adds one when it is new.
  std::size_t toonSlot(uint32_t toonFeatures) const;
  static constexpr std::size_t kPipelinesPerToonSlot = 16 * kShadings.size();
  static std::size_t index(Shading shading, bool normalDepth, bool wireframe, bool oneLight,
                           bool shadows, std::size_t toonSlot) {
    return static_cast<std::size_t>(shading) + (normalDepth ? kShadings.size() : 0) +
           (wireframe ? 2 * kShadings.size() : 0) + (oneLight ? 4 * kShadings.size() : 0) +
           (shadows ? 8 * kShadings.size() : 0) + toonSlot * kPipelinesPerToonSlot;
  }
  bool hasWireframe_ = false;
  // Both grow in pipeline() under OnFirstUse.
  mutable std::vector<uint32_t> toonMasks_;  // slot -> TOON_* mask; slot 0 is mask 0
  // kPipelinesPerToonSlot per toon slot. The one-light and shadow halves are empty for
  // flat, which reads no light; slots other than 0 are empty except for the cel pipelines;
  // the shadow half is empty until addShadowVariants(); OnFirstUse leaves every pipeline
  // empty until it is asked for.
  mutable std::vector<PipelineHandle> pipelines_;
  OutlinePipelines outline_;
  HullOutlinePipelines hullOutline_;  // needs the set layouts above: built in the body
};

}  // namespace celvk
