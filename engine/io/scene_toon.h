// The "toon" object of a scene file (format in scene_file.h and docs/scene-files.md): the
// cel pipelines' options beyond the paper, and the ramp and X-Toon images or colour stops,
// which go into the Scene (Scene::toonRamp, ::xtoonMap) for GpuScene to upload.
#pragma once

#include <filesystem>
#include <string>

#include "io/json_reader.h"
#include "scene/scene.h"
#include "scene/toon.h"

namespace celvk {

// Reads `value` at key path `path`; image paths are relative to `baseFolder`. Throws
// celvk::Error with one line through `reader`.
ToonSettings readToonSettings(const JsonReader& reader, const Json& value, const std::string& path,
                              const std::filesystem::path& baseFolder, Scene& scene);

}  // namespace celvk
