// Choosing clips by name or index over every model, and posing them.
#include "apps/common/clip_choice.h"

#include <algorithm>
#include <string>

#include "apps/common/usage_error.h"

namespace celvk {
namespace {

// The flag that asked for animation, for messages.
std::string animationFlag(const RenderOptions& options) {
  if (!options.animation.empty()) return "--animation";
  return options.time ? "--time" : "--sequence";
}

std::string animationList(const Scene& scene) {
  std::string list;
  for (const Model& model : scene.models)
    if (model.rig)
      for (const Animation& animation : model.rig->animations)
        list += (list.empty() ? "" : ", ") + animation.name;
  return list.empty() ? "it has none" : "it has " + list;
}

}  // namespace

ClipChoice chooseClips(const Scene& scene, const RenderOptions& options, bool turntable) {
  ClipChoice clips(scene.models.size());
  if (options.animation.empty() && !options.time && options.sequence.empty()) return clips;
  bool any = false;
  for (std::size_t m = 0; m < scene.models.size(); ++m) {
    const Model& model = scene.models[m];
    if (!model.rig || model.rig->animations.empty()) continue;
    clips[m] = options.animation.empty() ? std::optional<std::uint32_t>(0)
                                         : findAnimation(*model.rig, options.animation);
    any = any || clips[m].has_value();
  }
  // MToon's UV animation moves by the clock alone, a turntable's camera by the time: --time
  // and --sequence need no clip.
  if (!any && options.animation.empty() && (hasUvAnimation(scene) || turntable)) {
    if (!options.sequence.empty() && !options.duration && !turntable)
      throw UsageError(
          "--sequence: the scene has no clip to take the length of (only UV "
          "animation): give --duration");
    return clips;
  }
  if (!any)
    throw UsageError(animationFlag(options) + ": " +
                     (options.animation.empty()
                          ? std::string("the scene has no animation")
                          : "'" + options.animation + "' is not an animation of the scene (" +
                                animationList(scene) + ")"));
  return clips;
}

void poseClips(Scene& scene, const ClipChoice& clips, float time) {
  scene.seconds = time;
  for (std::size_t m = 0; m < scene.models.size() && m < clips.size(); ++m)
    if (scene.models[m].rig) poseModel(scene, std::uint32_t(m), clips[m], time);
}

float chosenDuration(const Scene& scene, const ClipChoice& clips) {
  float duration = 0.0f;
  for (std::size_t m = 0; m < scene.models.size() && m < clips.size(); ++m)
    if (clips[m])
      duration = std::max(duration, scene.models[m].rig->animations[*clips[m]].duration);
  return duration;
}

}  // namespace celvk
