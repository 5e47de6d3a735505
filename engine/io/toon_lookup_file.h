// Toon lookups read from image files: a ramp (its first row) or an X-Toon map (the whole
// image), decoded by io/image_file.h and turned into texels by scene/toon_lookup.h. Owns
// the file checks and their one-line errors, not the texel rules.
#pragma once

#include <filesystem>

#include "engine/scene/toon_lookup.h"

namespace celvk {

// Reads a ramp (first row) / an X-Toon map from an image file; throws celvk::Error with one
// line naming the file: missing, a folder, empty, or not an image that can be read.
ToonLookup readRampFile(const std::filesystem::path& path);
ToonLookup readXToonFile(const std::filesystem::path& path);

}  // namespace celvk
