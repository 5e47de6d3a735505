// The PNG files of RgbaImages (scene/rgba_image.h), through OpenImageIO.
// Writes go to a temporary file beside the target and are renamed over it, so a failed
// or interrupted write never leaves a partial file behind.
#pragma once

#include <filesystem>

#include "engine/scene/rgba_image.h"

namespace celvk {

// Throws celvk::Error naming the file when it cannot be written.
void writePng(const std::filesystem::path& path, const RgbaImage& image);

// Reads any image OpenImageIO understands as 8-bit RGBA (alpha 255 when absent).
// Throws celvk::Error naming the file when it cannot be read.
RgbaImage readImage(const std::filesystem::path& path);

}  // namespace celvk
