// The frame as a list of passes into images the renderer owns (STYLE: headless first).
// The scene pass into colour and depth (and, with the outline on, normal-depth) targets,
// the optional outline pass over the colour, then a copy of the colour target to the host. An app
// that presents records the same passes and blits the colour target.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/handle.h"
#include "engine/core/memory.h"
#include "engine/render/gpu_profiler.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/outline_pass.h"
#include "engine/render/shading_pipelines.h"
#include "engine/render/shadow_pass.h"
#include "engine/scene/rgba_image.h"
#include "engine/scene/shading.h"
#include "engine/scene/shadows.h"
#include "engine/scene/toon.h"

namespace celvk {

class Context;
class GpuScene;
class ShadingPipelines;
struct Scene;

struct FrameSettings {
  Shading shading = Shading::Cel;
  uint32_t levels = 4;  // M, >= 1
  bool cullBackFaces = true;
  bool clockwiseFrontFaces = false;  // the paper's counter-clockwise / clockwise toggle
  OutlineSettings outline;           // the optional outline pass, Sobel or hull
  ToonSettings toon;       // options of the cel pipelines beyond the paper (off: the paper)
  ShadowSettings shadows;  // cast shadows of the lights that cast (off by default)
  bool wireframe = false;  // line-mode pipelines; ShadingPipelines must have been built with them
  // The objects drawn (the demo shows one model of the paper's array at a time); the
  // default draws every object.
  ObjectRange objects;
};

class Renderer {
 public:
  // Throws celvk::Error when `extent` is zero or beyond the device's image limit.
  Renderer(const Context& context, const ShadingPipelines& pipelines, VkExtent2D extent);

  // Records the frame's passes for `slot` of `scene`; the colour target ends as a transfer
  // source, ready for readback or a blit. updateFrame() on `scene` must precede it, given
  // settings.shadows for shadows to be drawn. Throws celvk::Error when the shadows cannot
  // be drawn (validateShadowSettings) or their pipelines were not built.
  // `clock` times each pass (render/gpu_profiler.h); the default one writes nothing.
  void recordFrame(VkCommandBuffer commands, const GpuScene& scene, uint32_t slot,
                   const glm::vec3& background, const FrameSettings& settings,
                   const PassClock& clock = {}) const;

  // The pipelines recordFrame draws `settings` with, for `slot` of `scene` (updateFrame()
  // done): the scene pass's, and the shadow pass's when it runs. An app building
  // pipelines in the background (PipelineBuild::Background) asks ShadingPipelines::ready()
  // with them before it records.
  std::vector<PipelineKey> pipelineKeys(const GpuScene& scene, uint32_t slot,
                                        const FrameSettings& settings) const;

  // Copies the colour target (a transfer source after recordFrame) into the host-visible
  // readback buffer; readbackImage() returns it once the submission's fence signalled.
  // The buffer is shared by every frame in flight; each copy is ordered after the last.
  void recordReadback(VkCommandBuffer commands, const PassClock& clock = {}) const;
  RgbaImage readbackImage() const;

  // Headless: updates slot 0, records, submits, waits and reads the colour target back.
  RgbaImage renderToImage(GpuScene& gpuScene, const Scene& scene, const FrameSettings& settings);

  VkExtent2D extent() const { return extent_; }
  const Image& colorTarget() const { return color_; }
  // The shadow maps as last drawn (their layers and resolution; 0 before any shadow).
  const ShadowPass& shadowPass() const { return shadowPass_; }

 private:
  // `pipeline`: pipelineKeys()' first, which says whether the pass reads shadows.
  void recordScenePass(VkCommandBuffer commands, const GpuScene& scene, uint32_t slot,
                       const glm::vec3& background, const FrameSettings& settings,
                       const PipelineKey& pipeline) const;

  const Context& context_;
  const ShadingPipelines& pipelines_;
  VkExtent2D extent_;
  Image color_;
  Image depth_;
  Image normalDepth_;  // eye normal and linear depth, written only with the outline on
  Buffer readback_;
  OutlineInput outlineInput_;
  // Re-sized by recordFrame when a frame's plan needs other maps (a cache of the frame's
  // inputs, as ShadingPipelines' first-use pipelines are): mutable.
  mutable ShadowPass shadowPass_;
};

// Throws celvk::Error unless 1 <= levels and the extent fits the device.
void validateExtent(const Context& context, VkExtent2D extent);

}  // namespace celvk
