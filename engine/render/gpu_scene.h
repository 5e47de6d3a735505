// The GPU copy of a Scene: vertex and index buffers per mesh, the materials' UBO and
// descriptor sets (set 1), and per-frame-slot camera/light UBOs and sets (set 0).
// Built once from a Scene; per-frame data is rewritten with updateFrame() before drawing.
#pragma once

#include <cstdint>
#include <vector>

#include "core/handle.h"
#include "core/memory.h"
#include "scene/scene.h"

namespace celvk {

class Context;
class ShadingPipelines;

class GpuScene {
 public:
  // `frameSlots` is the number of frames that may be in flight at once; each gets its own
  // UBOs so the CPU never writes what the GPU may still be reading.
  GpuScene(const Context& context, const ShadingPipelines& pipelines, const Scene& scene,
           uint32_t frameSlots = 1);

  // Writes the camera, M and the lights (transformed to eye space) for `slot`.
  // `aspect` is the target's width / height; `levels` is M (>= 1).
  void updateFrame(uint32_t slot, const Scene& scene, float aspect, uint32_t levels);

  // Binds set 0 of `slot` and draws every object with its material set and push constants.
  // The pipeline, viewport and dynamic state are the caller's.
  void draw(VkCommandBuffer commands, uint32_t slot, VkPipelineLayout layout) const;

  std::size_t triangleCount() const { return triangleCount_; }

 private:
  struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    uint32_t indexCount = 0;
  };
  struct FrameSlot {
    Buffer uniforms;  // FrameUniforms, then LightsUniforms at an aligned offset
    VkDescriptorSet set = VK_NULL_HANDLE;  // owned by pool_
    glm::mat4 view{1.0f};
  };

  const Context& context_;
  DescriptorPoolHandle pool_;
  std::vector<GpuMesh> meshes_;
  Buffer materials_;  // one MaterialUniforms per material, each at an aligned offset
  std::vector<VkDescriptorSet> materialSets_;
  std::vector<FrameSlot> frames_;
  std::vector<SceneObject> objects_;
  VkDeviceSize lightsOffset_ = 0;
  std::size_t triangleCount_ = 0;
};

}  // namespace celvk
