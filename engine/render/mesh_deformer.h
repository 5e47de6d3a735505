// The skin and morph pre-pass (shaders/deform.comp): before any pass draws, a compute
// dispatch per deformed object writes its posed vertices and welded normals into buffers
// of the frame slot, which GpuScene then binds in place of the mesh's own. So the shadow,
// scene, normal-depth and hull passes, and all six shadings, draw a posed character
// without a skinning variant of any pipeline (docs/animation.md says why this and not
// skinning in every vertex shader).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/handle.h"
#include "engine/core/memory.h"
#include "engine/scene/scene.h"

namespace celvk {

class Context;

class MeshDeformer {
 public:
  // Nothing is created until the first add(): a scene that does not move costs nothing.
  MeshDeformer(const Context& context, std::filesystem::path shaderDirectory, uint32_t frameSlots);

  // Registers `object` (drawing `mesh`, uploaded as `vertices` and `welded` with storage
  // usage) and returns its index for vertices()/welded(). Its joint and target counts are
  // fixed from here on (posing keeps them).
  uint32_t add(const Mesh& mesh, const SceneObject& object, const Buffer& vertices,
               const Buffer& welded);
  // Creates the pipeline and the descriptor sets once every object is added.
  void finish();

  // Writes `object`'s joint matrices and morph weights for `slot`.
  void updatePose(uint32_t slot, uint32_t deformed, const SceneObject& object);
  // The dispatches of `slot` for the objects whose pose changed since their last one,
  // between barriers that order them after the previous frame's vertex reads and before
  // this frame's; nothing at all when no pose changed.
  void record(VkCommandBuffer commands, uint32_t slot) const;

  bool empty() const { return objects_.empty(); }
  VkBuffer vertices(uint32_t slot, uint32_t deformed) const {
    return objects_[deformed].slots[slot].vertices.get();
  }
  VkBuffer welded(uint32_t slot, uint32_t deformed) const {
    return objects_[deformed].slots[slot].welded.get();
  }

 private:
  struct SlotBuffers {
    Buffer pose;  // host written: joint matrix pairs, then the morph weights
    Buffer vertices;
    Buffer welded;
    VkDescriptorSet set = VK_NULL_HANDLE;  // owned by pool_
    // Whether a recorded dispatch wrote the outputs from the pose buffer as it is now.
    mutable bool posed = false;
  };
  struct Deformed {
    uint32_t vertexCount = 0;
    uint32_t jointCount = 0;
    uint32_t targetCount = 0;
    VkBuffer baseVertices = VK_NULL_HANDLE;  // the GpuScene's mesh buffers
    VkBuffer baseWelded = VK_NULL_HANDLE;
    Buffer influences;
    Buffer targets;
    VkDeviceSize weightsOffset = 0;  // in each pose buffer
    std::vector<SlotBuffers> slots;
  };

  const Context& context_;
  std::filesystem::path shaderDirectory_;
  uint32_t frameSlots_;
  std::vector<Deformed> objects_;
  DescriptorSetLayoutHandle setLayout_;
  PipelineLayoutHandle layout_;
  PipelineHandle pipeline_;
  DescriptorPoolHandle pool_;
  std::vector<char> poseBytes_;  // updatePose()'s scratch
};

}  // namespace celvk
