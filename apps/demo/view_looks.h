// What each view of celvk-demo draws while the pipelines of a look it was asked for are still
// being built on the pipeline worker (PipelineBuild::Background): the pipeline-related
// settings it last drew, with the rest (M, colours, the camera, the lights) as asked. A key
// never stalls a frame; only a view's first frame ever waits for its own pipelines.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "engine/render/renderer.h"
#include "engine/render/shading_pipelines.h"

namespace celvk {

class ViewLooks {
 public:
  static constexpr std::size_t kMaxViews = 2;  // the split view's two

  // Starts a frame: no view is behind yet.
  void beginFrame() { behind_ = false; }
  // The settings view `index` (drawn by `renderer`, for `slot` of `scene`) draws this frame:
  // `wanted` once `pipelines` has what it draws (asking the worker for it first when not),
  // else the look it last drew. Prints one line on stdout when a look waited for is drawn.
  FrameSettings drawable(std::size_t index, const FrameSettings& wanted, const Renderer& renderer,
                         const GpuScene& scene, std::uint32_t slot,
                         const ShadingPipelines& pipelines);
  // Whether a view draws its previous look this frame (the title says so; screenshots wait).
  bool behind() const { return behind_; }
  // Whether a view started or ended waiting since the last call: the title shows it at once.
  bool takeChanged() { return std::exchange(changed_, false); }

 private:
  using Clock = std::chrono::steady_clock;
  // Per view position: the settings last drawn as asked, and since when (and for how many
  // frames) the view shows them while the pipelines of a newer look are built.
  struct Look {
    std::optional<FrameSettings> drawn;
    std::optional<Clock::time_point> waitingSince;
    std::optional<PipelineKey> awaited;  // the look whose pipelines are building
    std::uint64_t framesBehind = 0;
  };
  std::array<Look, kMaxViews> views_;
  bool behind_ = false;
  bool changed_ = false;
};

}  // namespace celvk
