// celvk-render's --sequence: the chosen clips (apps/common/clip_choice.h) rendered as
// numbered PNGs into a new folder, or as one animated GIF or WebP (io/animation_file.h);
// either is written whole or not at all.
#pragma once

#include <cstdint>
#include <functional>

#include "apps/common/clip_choice.h"
#include "apps/common/render_options.h"
#include "apps/common/render_scene.h"
#include "engine/scene/scene.h"

namespace celvk {

class Context;
class GpuScene;
class ShadingPipelines;
struct FrameSettings;

// Throws UsageError unless --sequence names a .gif or .webp file that can be written, or a
// folder that can be made (absent or empty) in a writable folder. Any other extension is
// refused (a typo for an image or video format); a trailing / makes any name a folder.
void checkSequenceTarget(const RenderOptions& options);

// Renders --fps frames a second from --time over --duration (else one `turntable` turn, its
// end left out so that it loops, else to the end of the longest clip) into options.sequence
// as frame_0000.png ... or into the animated file; returns the frame count. With a
// turntable each frame's camera is its camera at that frame's time. `between(done, total)`
// is called before each frame and after the last, with the frames written so far and the
// count, and may throw; the folder or file appears only when every frame is written.
std::uint32_t renderSequence(const Context& context, const ShadingPipelines& pipelines,
                             GpuScene& gpuScene, Scene& scene,
                             const std::optional<Turntable>& turntable, const ClipChoice& clips,
                             const FrameSettings& settings, const RenderOptions& options,
                             const std::function<void(std::uint32_t, std::uint32_t)>& between);

}  // namespace celvk
