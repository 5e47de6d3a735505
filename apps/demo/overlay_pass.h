// The tuning overlay's pass: Dear ImGui's draw lists drawn over a view's colour target with a
// pipeline of the engine's own (dynamic rendering, the engine's buffers and barriers), not
// ImGui's Vulkan backend, which needs a render pass (third_party_notes.md, "Dear ImGui").
// One font atlas; per frame slot, host-visible vertex and index buffers that grow as the lists
// do. It draws after the views' passes and before the copy to the window, so both present
// paths show it, and a screenshot read back before it does not.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/handle.h"
#include "core/memory.h"
#include "scene/rgba_image.h"

struct ImDrawData;

namespace celvk {

class Context;

class OverlayPass {
 public:
  // `font`: ImGui's font atlas as RGBA8; `slots`: the frames in flight.
  OverlayPass(const Context& context, const std::filesystem::path& shaderDirectory,
              VkFormat colorFormat, std::uint32_t slots, const RgbaImage& font);

  // Copies this frame's lists into `slot`'s buffers. The slot's last frame must be complete
  // (its fence waited for): a buffer that grows is replaced.
  void upload(std::uint32_t slot, const ImDrawData& lists);

  // Draws `lists` (as uploaded for `slot`) over `target`, a colour target in
  // TRANSFER_SRC_OPTIMAL, which it is left in. The target shows the window's columns
  // [x, x + extent.width): in the split view each view draws its part of the overlay.
  void record(VkCommandBuffer commands, std::uint32_t slot, const Image& target, std::int32_t x,
              const ImDrawData& lists) const;

 private:
  struct SlotBuffers {
    Buffer vertices;
    Buffer indices;
  };

  const Context& context_;
  DescriptorSetLayoutHandle setLayout_;
  PipelineLayoutHandle layout_;
  PipelineHandle pipeline_;
  Image font_;
  SamplerHandle sampler_;
  DescriptorPoolHandle pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // owned by pool_
  std::vector<SlotBuffers> slots_;
};

}  // namespace celvk
