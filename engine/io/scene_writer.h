// Writing scene files (the format is io/scene_file.h's): what a program shows, saved so that
// loadSceneFile reads the same values back and celvk-render --scene draws the same picture.
// Every value is written, defaults too, so a file says everything it sets; floats are
// written with as few digits as read back to the same float.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/scene_file.h"
#include "engine/scene/outline.h"
#include "engine/scene/scene.h"
#include "engine/scene/shading.h"
#include "engine/scene/shadows.h"
#include "engine/scene/toon.h"
#include "engine/scene/toon_lookup.h"

namespace celvk {

struct SceneFileContents {
  std::vector<SavedModel> models;  // at least one
  std::vector<Light> lights;       // 1..MAX_LIGHTS
  Camera camera;                   // written as given, never "frame": true
  glm::vec3 background{0.05f, 0.05f, 0.08f};
  Shading shading = Shading::Cel;
  std::uint32_t levels = 4;
  OutlineSettings outline;
  ToonSettings toon;
  ShadowSettings shadows;
  // Written only where they are used: the ramp with toon.ramp on (nothing: "ramp": true,
  // the built-in ramp), the X-Toon image whenever given (an X-Toon map has no colour stops).
  ToonLookupSource ramp;
  ToonLookupSource xtoon;
  std::string description;         // optional free text
  std::optional<float> turntable;  // the camera's "turntable" (seconds a turn), when on
};

// The JSON text, indented, colours and short objects on one line. Model files and images are
// written relative to `folder` (where the scene file will be) when under it, else
// absolute. Values are written as given: out of the reader's ranges, the file is refused
// when read. Throws celvk::Error with one line, "key.path: problem", for what the format
// cannot say: no models, no lights or more than MAX_LIGHTS, a number that is not finite,
// a detail for a model file, colour stops for the X-Toon map.
std::string sceneFileJson(const SceneFileContents& contents, const std::filesystem::path& folder);

// Writes sceneFileJson(contents, path's folder) to `path` whole or not at all
// (core/atomic_file.h). Throws celvk::Error with one line starting with the path, e.g.
// "out/x.json: cannot write: folder out does not exist"; nothing is left behind then.
void writeSceneFile(const std::filesystem::path& path, const SceneFileContents& contents);

}  // namespace celvk
