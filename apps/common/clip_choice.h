// Which clip poses each model of a scene, from the animation flags (--animation, --time,
// --sequence), and posing them at a time: what building a scene from the flags
// (render_scene.h) needs. The --sequence writer is celvk-render's own (apps/render/sequence.h).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "apps/common/render_options.h"
#include "engine/scene/scene.h"

namespace celvk {

// Per model of the scene, the animation the flags choose (none: the rest pose).
using ClipChoice = std::vector<std::optional<std::uint32_t>>;

// What --animation, --time and --sequence ask of `scene`; every model at rest when none is
// given. Throws UsageError naming the flag when no model has the animation asked for (a
// scene whose only motion is MToon's UV animation takes --time and --sequence with
// --duration: its clock moves it; so does a `turntable`'s camera, which needs no --duration).
ClipChoice chooseClips(const Scene& scene, const RenderOptions& options, bool turntable);

// Poses every model of `scene` by `clips` at `time` seconds, and sets its clock to `time`.
void poseClips(Scene& scene, const ClipChoice& clips, float time);

// The longest of the chosen clips, in seconds (0 when none is chosen).
float chosenDuration(const Scene& scene, const ClipChoice& clips);

}  // namespace celvk
