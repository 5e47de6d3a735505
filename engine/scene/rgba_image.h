// An 8-bit RGBA image on the host: what the renderer returns, what a texture or a toon
// lookup is uploaded from, and what io/image_file.h reads and writes as PNG.
#pragma once

#include <cstddef>
#include <cstdint>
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

}  // namespace celvk
