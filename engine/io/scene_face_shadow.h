// A model's "face_shadow" in a scene file (format in scene_file.h and docs/scene-files.md),
// read into Scene::faceShadows with its map, and what a saved file writes back; and the map
// file a flag or the demo's overlay gives (scene/face_shadow.h has the rule).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/json_reader.h"
#include "engine/io/scene_file.h"
#include "engine/scene/face_shadow.h"
#include "engine/scene/scene.h"

namespace celvk {

// Reads `value` at key path `path` for model `model` of `scene` (already added); the map is
// relative to `baseFolder`. Adds the face shadow and its map to the scene and returns what a
// saved file writes back. Throws celvk::Error with one line through `reader`.
SavedFaceShadow readFaceShadow(const JsonReader& reader, const Json& value, const std::string& path,
                               const std::filesystem::path& baseFolder, Scene& scene,
                               std::uint32_t model);

// Reads the map `file` (PNG or any image OpenImageIO reads; its red channel is used) into
// the scene and sets `shadow` with it (setFaceShadow). Throws celvk::Error with one line
// naming the file.
void addFaceShadowMap(Scene& scene, FaceShadow shadow, const std::filesystem::path& file);

// addFaceShadowMap on every model of the scene with the defaults (defaultFaceShadow), the
// map read once. Throws celvk::Error when the scene has more than MAX_FACE_SHADOWS models.
void addFaceShadowMaps(Scene& scene, const std::filesystem::path& file);

// What a scene file says of `shadow` as it stands (the demo saves what its overlay changed).
SavedFaceShadow savedFaceShadow(const Scene& scene, const FaceShadow& shadow);

}  // namespace celvk
