// The tuning overlay's pass: Dear ImGui's draw lists drawn over a view's colour target with a
// pipeline of the engine's own (dynamic rendering, the engine's buffers and barriers), not
// ImGui's Vulkan backend, which needs a render pass (third_party_notes.md, "Dear ImGui").
// One font atlas; per frame slot, host-visible vertex and index buffers that grow as the lists
// do. It draws after the views' passes and before the copy to the window, so both present
// paths show it, and a screenshot read back before it does not.
//
// The panel is opaque and changes a few times a second (tuning_overlay.h), so it is drawn
// once per change into an image and copied over the views in the frames between: on
// lavapipe, blending its 250 000 pixels each frame cost 2 ms of a 8 ms frame, a copy a tenth
// of that. Popups (a combo's list, a colour picker) are blended each frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "engine/core/handle.h"
#include "engine/core/memory.h"
#include "engine/render/gpu_texture.h"
#include "engine/scene/rgba_image.h"

struct ImDrawData;
struct ImDrawList;

namespace celvk {

class Context;

class OverlayPass {
 public:
  // `font`: ImGui's font atlas as RGBA8; `slots`: the frames in flight.
  OverlayPass(const Context& context, const std::filesystem::path& shaderDirectory,
              VkFormat colorFormat, std::uint32_t slots, const RgbaImage& font);

  // What one frame draws: ImGui's lists, which of them is the panel, where the panel is (its
  // rectangle in window pixels, which it covers opaquely), and the version of the lists, which
  // changes whenever ImGui built them again.
  struct Frame {
    const ImDrawData* lists = nullptr;
    const ImDrawList* panel = nullptr;
    VkRect2D panelRect{};
    std::uint64_t version = 0;
  };

  // Brings `slot`'s buffers up to `frame`'s version (copies the lists), and the panel image:
  // draws the panel when it has an older one. The slot's last frame must be complete (its
  // fence waited for): buffers that grow are replaced. A panel image replaced (the panel's
  // size changed) is returned, for the caller to keep until the frames in flight are done.
  [[nodiscard]] std::shared_ptr<void> prepare(VkCommandBuffer commands, std::uint32_t slot,
                                              const Frame& frame);

  // Copies the panel over `target`, a colour target in TRANSFER_SRC_OPTIMAL, which it is left
  // in, and draws the other lists over it. The target shows the window's columns
  // [x, x + extent.width): in the split view each view shows its part of the overlay.
  void record(VkCommandBuffer commands, std::uint32_t slot, const Image& target, std::int32_t x,
              const Frame& frame) const;

 private:
  struct SlotBuffers {
    Buffer vertices;
    Buffer indices;
    std::optional<std::uint64_t> version;  // of the lists in the buffers
  };
  // Draws the lists of `frame` that are (`panel`) or are not the panel into `view` of
  // `extent`, whose pixel (0, 0) is the window's `origin`. Inside a rendering scope.
  void drawLists(VkCommandBuffer commands, const SlotBuffers& buffers, const Frame& frame,
                 bool panel, VkExtent2D extent, VkOffset2D origin) const;

  const Context& context_;
  VkFormat colorFormat_;
  DescriptorSetLayoutHandle setLayout_;
  PipelineLayoutHandle layout_;
  PipelineHandle pipeline_;
  GpuTexture font_;
  DescriptorPoolHandle pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // owned by pool_
  std::vector<SlotBuffers> slots_;
  Image panel_;  // the panel as last drawn, in TRANSFER_SRC_OPTIMAL
  std::optional<std::uint64_t> panelVersion_;
};

}  // namespace celvk
