// celvk-render's animation flags: which clip poses each model (--animation, --time) and
// the numbered PNGs of --sequence, written into a new folder whole or not at all.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "render/render_options.h"
#include "scene/scene.h"

namespace celvk {

class Context;
class GpuScene;
class ShadingPipelines;
struct FrameSettings;

// Per model of the scene, the animation the flags choose (none: the rest pose).
using ClipChoice = std::vector<std::optional<std::uint32_t>>;

// What --animation, --time and --sequence ask of `scene`; every model at rest when none is
// given. Throws UsageError naming the flag when no model has the animation asked for (a
// scene whose only motion is MToon's UV animation takes --time and --sequence with
// --duration: its clock moves it).
ClipChoice chooseClips(const Scene& scene, const RenderOptions& options);

// Poses every model of `scene` by `clips` at `time` seconds, and sets its clock to `time`.
void poseClips(Scene& scene, const ClipChoice& clips, float time);

// The longest of the chosen clips, in seconds (0 when none is chosen).
float chosenDuration(const Scene& scene, const ClipChoice& clips);

// Throws UsageError unless --sequence names a folder that can be made: absent or empty,
// in a writable folder.
void checkSequenceFolder(const RenderOptions& options);

// Renders --fps frames a second from --time over --duration (else to the end of the
// longest clip) into options.sequence as frame_0000.png ...; returns the frame count.
// `stop` is called between frames and may throw; the folder appears only when every frame
// is written.
std::uint32_t renderSequence(const Context& context, const ShadingPipelines& pipelines,
                             GpuScene& gpuScene, Scene& scene, const ClipChoice& clips,
                             const FrameSettings& settings, const RenderOptions& options,
                             const std::function<void(std::uint32_t)>& stop);

}  // namespace celvk
