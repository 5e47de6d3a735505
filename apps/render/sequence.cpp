// The --sequence target's checks and its frames: PNGs written into a hidden folder that is
// renamed, or an animated file that the engine writes whole.
#include "apps/render/sequence.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "apps/common/output_path.h"
#include "apps/common/usage_error.h"
#include "engine/io/animated_image.h"
#include "engine/io/image_file.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"

namespace celvk {

namespace {

// An extension that names a file type ("mp4", "png", "apng"): letters and digits, starting
// with a letter. A folder such as "take-1.2" is not taken for one.
bool looksLikeFileType(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension.size() < 2 || !std::isalpha(static_cast<unsigned char>(extension[1]))) return false;
  return std::all_of(extension.begin() + 1, extension.end(),
                     [](unsigned char c) { return std::isalnum(c) != 0; });
}

}  // namespace

void checkSequenceTarget(const RenderOptions& options) {
  if (animatedImageFormatFor(options.sequence)) {
    checkWritableOutput("--sequence", options.sequence);
    return;
  }
  const bool endsInSlash = options.sequence.back() == '/';
  const std::filesystem::path folder = endsInSlash
                                           ? std::filesystem::path(options.sequence).parent_path()
                                           : std::filesystem::path(options.sequence);
  std::error_code error;
  if (!endsInSlash && looksLikeFileType(folder) && !std::filesystem::is_directory(folder, error))
    throw UsageError("--sequence: cannot write " + folder.extension().string() + " files; name a " +
                     animatedImageExtensions() +
                     " file, or a folder for PNG frames (a trailing / makes any name a folder)");
  const std::filesystem::path parent =
      folder.has_parent_path() ? folder.parent_path() : std::filesystem::path(".");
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

  // Frame i at its time: the camera as a still at that time has it (buildRenderScene), to
  // the bit.
  Renderer renderer(context, pipelines, options.size);
  const auto renderFrame = [&](std::uint32_t i) {
    between(i, count);
    const float time = start + float(i) / float(options.fps);
    poseClips(scene, clips, time);
    if (turntable) scene.camera = turntable->at(time);
    return renderer.renderToImage(gpuScene, scene, settings);
  };

  if (const std::optional<AnimatedImageFormat> format = animatedImageFormatFor(options.sequence)) {
    AnimatedImageWriter writer(options.sequence, *format, options.size.width, options.size.height,
                               {.fps = options.fps, .webpQuality = options.quality});
    for (std::uint32_t i = 0; i < count; ++i) writer.add(renderFrame(i));
    between(count, count);
    writer.finish();
    return count;
  }

  std::filesystem::path folder = options.sequence;
  if (options.sequence.back() == '/') folder = folder.parent_path();
  // Written beside the folder under a hidden name, renamed when complete.
  const std::filesystem::path partial =
      (folder.has_parent_path() ? folder.parent_path() : std::filesystem::path(".")) /
      ("." + folder.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::filesystem::remove_all(partial);
  std::filesystem::create_directory(partial);
  try {
    for (std::uint32_t i = 0; i < count; ++i) {
      const RgbaImage image = renderFrame(i);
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
