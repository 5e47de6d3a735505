// The "toon" object of a scene file (format in scene_file.h and docs/scene-files.md): the
// cel pipelines' options beyond the paper, and the ramp and X-Toon images or colour stops,
// which go into the Scene (Scene::toonRamp, ::xtoonMap) for GpuScene to upload.
#pragma once

#include <filesystem>
#include <string>

#include "engine/io/json_reader.h"
#include "engine/scene/scene.h"
#include "engine/scene/toon.h"
#include "engine/scene/toon_lookup.h"

namespace celvk {

// Reads `value` at key path `path`; image paths are relative to `baseFolder`. Where the
// ramp and the X-Toon map came from goes to `rampSource` and `xtoonSource` (image paths
// made absolute), so that the scene can be written again (io/scene_writer.h). Throws
// celvk::Error with one line through `reader`.
ToonSettings readToonSettings(const JsonReader& reader, const Json& value, const std::string& path,
                              const std::filesystem::path& baseFolder, Scene& scene,
                              ToonLookupSource& rampSource, ToonLookupSource& xtoonSource);

}  // namespace celvk
