// The shadow pass: before the scene pass, one depth-only render of the drawn objects into
// each layer GpuScene planned (scene/shadow_projection.h), then the maps are made readable
// for the lit pipelines' shadow variants through set SET_SHADOW. The maps are one 2D array
// image of D32 depth, re-created (after the device is idle) only when the number of layers
// or the resolution changes: a key that adds a light or changes the size, never a frame.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/core/handle.h"
#include "engine/core/memory.h"
#include "engine/scene/shadows.h"

namespace celvk {

class Context;
class GpuScene;
class ShadingPipelines;

class ShadowPass {
 public:
  ShadowPass(const Context& context, const ShadingPipelines& pipelines);

  // Makes the maps `layers` layers of settings.resolution squared texels, checking
  // `settings` against the device (validateShadowSettings) when they change, not every
  // frame. Throws celvk::Error, keeping the maps it had, when they cannot be drawn.
  void prepare(uint32_t layers, const ShadowSettings& settings);

  // Draws every layer of `slot`'s plan (prepare() with its layer count first) and leaves the
  // maps readable by the vertex and fragment stages.
  void record(VkCommandBuffer commands, const GpuScene& scene, uint32_t slot,
              const ShadowSettings& settings) const;

  // Set SET_SHADOW with the maps; valid after prepare().
  VkDescriptorSet set() const { return set_; }
  uint32_t layers() const { return layers_; }
  uint32_t resolution() const { return resolution_; }

 private:
  const Context& context_;
  const ShadingPipelines& pipelines_;
  Image maps_;  // all layers; its view is the 2D array the shaders read
  std::vector<ImageViewHandle> layerViews_;  // one 2D view per layer, the attachments
  SamplerHandle sampler_;                    // unused by texelFetch, required by the descriptor
  DescriptorPoolHandle pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // owned by pool_
  uint32_t layers_ = 0;
  uint32_t resolution_ = 0;
  std::optional<ShadowSettings> validated_;  // the settings last checked against the device
};

// Throws celvk::Error unless `settings` can be drawn on the device: the resolution in
// kMin..kMaxShadowResolution and the device's image limit, PCF 1, 3 or 5, biases >= 0 and
// a depth format the device can both draw into and sample.
void validateShadowSettings(const Context& context, VkFormat depthFormat,
                            const ShadowSettings& settings);

}  // namespace celvk
