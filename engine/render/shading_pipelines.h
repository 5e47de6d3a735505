// Every shading pipeline of celvk, from the build's SPIR-V through the Context's pipeline
// cache, with the descriptor-set layouts and pipeline layout they share: all built up front
// (a timed run never creates one), each on its first use (an app that draws a few of them),
// or on a worker thread while the frames go on (celvk-demo: the first frame waits only for
// its own, and a key never stalls a frame).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "engine/core/handle.h"
#include "engine/render/hull_outline_pass.h"
#include "engine/render/outline_pass.h"
#include "engine/scene/shading.h"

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
  UpFront,     // all in the constructor: no frame ever waits (celvk-bench's timed runs)
  OnFirstUse,  // each when pipeline() is first asked for it (celvk-render, the GPU tests)
  // On a worker thread (celvk-demo): ready() says whether a pipeline exists, and asks for it
  // first when it does not; prefetch() queues the likely next ones behind. pipeline() still
  // builds on the calling thread what is not ready, which only the first frame should need.
  Background,
};

// One shading pipeline, or the shadow pass's depth-only one (shadowCaster; the other
// fields then default). ShadingPipelines::key() makes them in normal form.
struct PipelineKey {
  Shading shading = Shading::Cel;
  bool normalDepth = false;  // also writes the Sobel outline pass's normal-depth target
  bool wireframe = false;
  bool oneLight = false;  // LIGHT_SLOTS = 1: the same pixels as the any-count one, cheaper
  bool shadows = false;   // reads the shadow maps
  uint32_t toonFeatures = 0;
  // TEXTURE_SAMPLE_* bits (SPEC_TEXTURE_SAMPLES): the optional texture samples, for a
  // scene whose materials have such textures (GpuScene::textureSamples). Made when first
  // drawn in every mode.
  uint32_t textureSamples = 0;
  bool shadowCaster = false;
  // glTF alphaMode BLEND: "over" blending into the colour, no depth writes (drawn after the
  // opaque surfaces, back to front). Made when first drawn in every mode.
  bool blend = false;
  // With shadowCaster: the caster of objects with MASK materials, which reads their alpha.
  bool cutOut = false;
  auto operator<=>(const PipelineKey&) const = default;
};

class ShadingPipelines {
 public:
  // `wireframe`: line-mode variants can be asked for (the demo's wireframe key), and UpFront
  // builds them; throws celvk::Error when the device cannot draw lines (fillModeNonSolid).
  // `toonVariants`: UpFront only: the TOON_* feature masks (scene/toon.h) to build the cel
  // pipelines with, besides 0 (the paper's, always built); each mask adds 16 pipelines at
  // most. The other modes take any mask.
  // Every mode loads and checks here every SPIR-V file of the pipelines without shadows, and
  // OnFirstUse and Background those with shadows too (a missing or corrupt one is an error
  // before any frame), and keeps the modules.
  ShadingPipelines(const Context& context, const std::filesystem::path& shaderDirectory,
                   TargetFormats formats, bool wireframe = false,
                   std::vector<uint32_t> toonVariants = {},
                   PipelineBuild when = PipelineBuild::UpFront);
  ~ShadingPipelines();  // joins the worker (Background), which may be mid-compile
  ShadingPipelines(const ShadingPipelines&) = delete;
  ShadingPipelines& operator=(const ShadingPipelines&) = delete;

  // Shader hot reload (celvk-demo): replaces every built pipeline (shading, outline, hull)
  // that uses one of `changedFiles` (SPIR-V file names such as "cel.frag.spv") with one
  // built from `shaderDirectory`'s, layouts unchanged (the new pipelines come from
  // identically defined ones, so they are compatible). beginRebuild loads the new files on
  // the calling thread: a missing or corrupt one throws celvk::Error with nothing changed.
  // The pipelines are then built on the worker (Background) or at once (the other modes);
  // finishRebuild(), between two frames, swaps them in once built and returns the
  // replaced ones for the caller to destroy once no frame in flight uses them (STYLE rule
  // 3), or nothing while they are still building. A pipeline that fails keeps the old set
  // and files (pipelines built from the new files meanwhile stay), and finishRebuild throws
  // celvk::Error. Pipelines made from then on use the new files. One rebuild at a time:
  // beginRebuild throws while one is building (rebuilding()).
  void beginRebuild(const Context& context, const std::filesystem::path& shaderDirectory,
                    const std::set<std::string>& changedFiles);
  std::optional<std::vector<PipelineHandle>> finishRebuild();
  bool rebuilding() const { return rebuild_ != nullptr; }
  // Both at once, waiting for the pipelines: for tests and apps without a frame loop.
  std::vector<PipelineHandle> rebuild(const Context& context,
                                      const std::filesystem::path& shaderDirectory,
                                      const std::set<std::string>& changedFiles);

  // The key of the pipeline that draws `shading` so: `lightCount` is the lights in the
  // frame's UBO (GpuScene::lightCount): with at most one, lit shadings get their one-light
  // variant (LIGHT_SLOTS = 1 in lighting.glsl). The default, any count, gets the variant
  // that loops over every slot. `toonFeatures` matter to the cel pipelines only, and
  // `shadows` to the lit ones (flat reads no light); `textureSamples` to all.
  static PipelineKey key(Shading shading, bool normalDepth = false, bool wireframe = false,
                         uint32_t lightCount = UINT32_MAX, uint32_t toonFeatures = 0,
                         bool shadows = false, uint32_t textureSamples = 0);
  // The pipeline for `key`, created now when it does not exist yet (OnFirstUse,
  // Background); for a one-light key the any-count pipeline when that one exists and the
  // one-light one not yet. Throws celvk::Error when the wireframe was not asked for, when
  // UpFront did not build the toon variant, or when the shadow variants were not added.
  // For the recording thread; Background's worker builds beside it.
  VkPipeline pipeline(const PipelineKey& key) const;
  VkPipeline pipeline(Shading shading, bool normalDepth = false, bool wireframe = false,
                      uint32_t lightCount = UINT32_MAX, uint32_t toonFeatures = 0,
                      bool shadows = false) const {
    return pipeline(key(shading, normalDepth, wireframe, lightCount, toonFeatures, shadows));
  }
  // Whether pipeline(key) would return at once for every key; Background puts those that
  // are not ready at the front of the worker's queue. Always true in the other modes.
  bool ready(std::span<const PipelineKey> keys) const;
  // Background: queues `keys` behind what is asked for, most likely first; the others ignore it.
  void prefetch(std::span<const PipelineKey> keys) const;
  // Background: pipelines the worker has yet to build (queued or in progress).
  std::size_t queuedCount() const;
  // Background: stops the worker after the pipeline it is building and drops its queue; from
  // then on pipeline() builds what is missing, as OnFirstUse does. An app calls it before it
  // saves the pipeline cache and checks the validation messages at exit, so that no build
  // runs beside either.
  void stopBackgroundBuilds();
  std::size_t builtCount() const;
  PipelineBuild buildMode() const { return build_; }

  bool hasWireframe() const { return hasWireframe_; }
  // The shadow variants of the shading pipelines and the shadow pass's pipeline: always
  // made on first use (UpFront: pipeline() makes them; all of them up front would double
  // the pipelines for a set most runs never draw); this loads and checks their SPIR-V.
  // Throws celvk::Error, with nothing added, when a file is missing or corrupt.
  bool hasShadowVariants() const;
  void addShadowVariants(const std::filesystem::path& shaderDirectory);
  // The shadow pass's depth-only pipeline (shadow.vert) and its layout: push constants only.
  VkPipeline shadowCasterPipeline() const { return pipeline(PipelineKey{.shadowCaster = true}); }
  VkPipelineLayout shadowCasterLayout() const { return shadowCasterLayout_.get(); }
  // The caster of objects with MASK materials: set SET_MATERIAL bound per draw range.
  VkPipeline shadowCutOutPipeline() const {
    return pipeline(PipelineKey{.shadowCaster = true, .cutOut = true});
  }
  VkPipelineLayout shadowCutOutLayout() const { return shadowCutOutLayout_.get(); }
  VkDescriptorSetLayout shadowSetLayout() const { return shadowSetLayout_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout frameSetLayout() const { return frameSetLayout_.get(); }
  VkDescriptorSetLayout materialSetLayout() const { return materialSetLayout_.get(); }
  const TargetFormats& formats() const { return formats_; }
  const OutlinePipelines& outline() const { return outline_; }
  const HullOutlinePipelines& hullOutline() const { return hullOutline_; }

  // Where the pipelines' SPIR-V came from (the skin pre-pass loads its shader there too).
  const std::filesystem::path& shaderDirectory() const { return shaderDirectory_; }

 private:
  struct Modules;
  struct PendingRebuild;
  class Worker;

  TargetFormats formats_;
  DescriptorSetLayoutHandle frameSetLayout_;
  DescriptorSetLayoutHandle materialSetLayout_;
  DescriptorSetLayoutHandle shadowSetLayout_;
  PipelineLayoutHandle layout_;
  PipelineLayoutHandle shadowCasterLayout_;
  PipelineLayoutHandle shadowCutOutLayout_;
  VkPipelineCache cache_ = VK_NULL_HANDLE;  // the Context's, shared by every pipeline
  VkDevice device_ = VK_NULL_HANDLE;
  std::filesystem::path shaderDirectory_;
  PipelineBuild build_ = PipelineBuild::UpFront;
  bool hasWireframe_ = false;
  std::vector<uint32_t> upFrontToonMasks_;  // UpFront: the masks built (0 first)

  // Guards modules_, pipelines_ and hasShadows_: the recording thread and the worker both
  // read and add to them.
  mutable std::mutex mutex_;
  // Every SPIR-V file the pipelines use, by file name; the shadow builds' after
  // addShadowVariants(). Shared, so a build that took a module can finish with it while a
  // reload replaces it.
  std::map<std::string, std::shared_ptr<const ShaderModuleHandle>> modules_;
  mutable std::map<PipelineKey, PipelineHandle> pipelines_;
  // Background: keys the worker could not build; ready() says yes to them, so that
  // pipeline() builds them on the recording thread and throws the error there.
  mutable std::set<PipelineKey> failed_;
  bool hasShadows_ = false;
  std::unique_ptr<PendingRebuild> rebuild_;

  OutlinePipelines outline_;
  HullOutlinePipelines hullOutline_;  // needs the set layouts above: built in the body
  std::unique_ptr<Worker> worker_;    // Background only; last, so it stops first

  void loadModules(const std::filesystem::path& shaderDirectory, bool shadows);
  bool usesAny(const PipelineKey& key, const std::set<std::string>& files) const;
  // Builds `key`'s pipeline from the modules it names (taken under the lock, built outside it).
  PipelineHandle create(const PipelineKey& key) const;
  // Keeps `pipeline` for `key` unless one is there already; returns the one kept.
  VkPipeline store(const PipelineKey& key, PipelineHandle pipeline) const;
  void checkBuildable(const PipelineKey& key) const;
  // `cutOutFragment`: the MASK caster's fragment stage; none: depth only.
  PipelineHandle createShadowCasterPipeline(VkShaderModule vertex,
                                            VkShaderModule cutOutFragment) const;
  PipelineHandle createShadingPipeline(VkShaderModule vertex, VkShaderModule fragment,
                                       const PipelineKey& key) const;
  void buildRebuild(PendingRebuild& rebuild) const;      // the worker's (or the caller's) part
  void buildInBackground(const PipelineKey& key) const;  // the worker's, for one key
};

}  // namespace celvk
