// 8-bit RGBA images on the host and their PNG files, through OpenImageIO.
// Writes go to a temporary file beside the target and are renamed over it, so a failed
// or interrupted write never leaves a partial file behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace celvk {

struct RgbaImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // row-major, top row first, 4 bytes per pixel

  const uint8_t* pixel(uint32_t x, uint32_t y) const {
    return &pixels[(size_t(y) * width + x) * 4];
  }
};

// Throws celvk::Error naming the file when it cannot be written.
void writePng(const std::filesystem::path& path, const RgbaImage& image);

// Reads any image OpenImageIO understands as 8-bit RGBA (alpha 255 when absent).
// Throws celvk::Error naming the file when it cannot be read.
RgbaImage readImage(const std::filesystem::path& path);

}  // namespace celvk
