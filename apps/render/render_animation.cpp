// Choosing clips by name or index over every model, and the --sequence folder.
#include "render/render_animation.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/usage_error.h"
#include "io/image_file.h"
#include "render/gpu_scene.h"
#include "render/renderer.h"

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

ClipChoice chooseClips(const Scene& scene, const RenderOptions& options) {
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
  // MToon's UV animation moves by the clock alone: --time and --sequence need no clip.
  if (!any && options.animation.empty() && hasUvAnimation(scene)) {
    if (!options.sequence.empty() && !options.duration)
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

void checkSequenceFolder(const RenderOptions& options) {
  const std::filesystem::path folder = options.sequence;
  const std::filesystem::path parent =
      folder.has_parent_path() ? folder.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(parent, error))
    throw UsageError("--sequence: folder " + parent.string() + " does not exist");
  if (::access(parent.c_str(), W_OK) != 0)
    throw UsageError("--sequence: folder " + parent.string() + " is not writable");
  if (std::filesystem::exists(folder, error) &&
      !(std::filesystem::is_directory(folder, error) && std::filesystem::is_empty(folder, error)))
    throw UsageError("--sequence: " + folder.string() +
                     " already exists and is not an empty folder (nothing is overwritten)");
}

std::uint32_t renderSequence(const Context& context, const ShadingPipelines& pipelines,
                             GpuScene& gpuScene, Scene& scene, const ClipChoice& clips,
                             const FrameSettings& settings, const RenderOptions& options,
                             const std::function<void(std::uint32_t)>& stop) {
  const float start = options.time.value_or(0.0f);
  const float duration =
      options.duration.value_or(std::max(chosenDuration(scene, clips) - start, 0.0f));
  // Frames at start + i / fps up to and including the end (a float's rounding allowed).
  const auto count =
      static_cast<std::uint32_t>(std::floor(duration * float(options.fps) + 1e-3f)) + 1;
  const std::filesystem::path folder = options.sequence;
  // Written beside the folder under a hidden name, renamed when complete.
  const std::filesystem::path partial =
      (folder.has_parent_path() ? folder.parent_path() : std::filesystem::path(".")) /
      ("." + folder.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::filesystem::remove_all(partial);
  std::filesystem::create_directory(partial);
  try {
    Renderer renderer(context, pipelines, options.size);
    for (std::uint32_t i = 0; i < count; ++i) {
      stop(i);
      poseClips(scene, clips, start + float(i) / float(options.fps));
      const RgbaImage image = renderer.renderToImage(gpuScene, scene, settings);
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04u.png", i);
      writePng(partial / name, image);
    }
    std::error_code ignored;
    if (std::filesystem::is_directory(folder, ignored)) std::filesystem::remove(folder);
    std::filesystem::rename(partial, folder);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(partial, ignored);
    throw;
  }
  return count;
}

}  // namespace celvk
