// The --sequence folder's checks and its frames, written under a hidden name and renamed.
#include "apps/render/sequence.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "apps/common/usage_error.h"
#include "engine/io/image_file.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"

namespace celvk {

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
                             GpuScene& gpuScene, Scene& scene,
                             const std::optional<Turntable>& turntable, const ClipChoice& clips,
                             const FrameSettings& settings, const RenderOptions& options,
                             const std::function<void(std::uint32_t, std::uint32_t)>& between) {
  const float start = options.time.value_or(0.0f);
  // A turntable without --duration is one turn that loops: frames at start + i / fps up to,
  // not including, the turn's end, which would repeat the first. Otherwise frames up to and
  // including the end (a float's rounding allowed).
  const bool oneTurn = turntable && !options.duration;
  const float duration = options.duration.value_or(
      turntable ? turntable->seconds : std::max(chosenDuration(scene, clips) - start, 0.0f));
  const auto count =
      oneTurn ? std::max<std::uint32_t>(
                    1, static_cast<std::uint32_t>(std::lround(duration * float(options.fps))))
              : static_cast<std::uint32_t>(std::floor(duration * float(options.fps) + 1e-3f)) + 1;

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
      between(i, count);
      const float time = start + float(i) / float(options.fps);
      poseClips(scene, clips, time);
      // The camera as a still at this time has it (buildRenderScene), to the bit.
      if (turntable) scene.camera = turntable->at(time);
      const RgbaImage image = renderer.renderToImage(gpuScene, scene, settings);
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04u.png", i);
      writePng(partial / name, image);
    }
    between(count, count);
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
