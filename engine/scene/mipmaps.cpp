#include "engine/scene/mipmaps.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace celvk {
namespace {

// sRGB's transfer function (IEC 61966-2-1), both ways.
float decodeSrgb(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

std::uint8_t encodeSrgb(float linear) {
  const float encoded =
      linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(std::clamp(encoded, 0.0f, 1.0f) * 255.0f));
}

const std::array<float, 256>& linearOfByte() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> values{};
    for (int i = 0; i < 256; ++i) values[std::size_t(i)] = decodeSrgb(float(i) / 255.0f);
    return values;
  }();
  return table;
}

// `srgb`: the colour is averaged in linear light; else every channel as it is (data).
RgbaImage halve(const RgbaImage& above, bool srgb) {
  const std::array<float, 256>& linear = linearOfByte();
  RgbaImage level;
  level.width = std::max(above.width / 2, 1u);
  level.height = std::max(above.height / 2, 1u);
  level.pixels.resize(std::size_t(level.width) * level.height * 4);
  // The texels above each one: two per axis where the level above has two.
  const std::uint32_t columns = above.width > 1 ? 2 : 1;
  const std::uint32_t rows = above.height > 1 ? 2 : 1;
  const auto taken = float(columns * rows);
  for (std::uint32_t y = 0; y < level.height; ++y)
    for (std::uint32_t x = 0; x < level.width; ++x) {
      std::array<float, 4> sum{};
      for (std::uint32_t dy = 0; dy < rows; ++dy)
        for (std::uint32_t dx = 0; dx < columns; ++dx) {
          const std::uint8_t* texel =
              &above.pixels[(std::size_t(2 * y + dy) * above.width + 2 * x + dx) * 4];
          for (std::size_t c = 0; c < 3; ++c) sum[c] += srgb ? linear[texel[c]] : float(texel[c]);
          sum[3] += float(texel[3]);
        }
      std::uint8_t* out = &level.pixels[(std::size_t(y) * level.width + x) * 4];
      for (std::size_t c = 0; c < 3; ++c)
        out[c] = srgb ? encodeSrgb(sum[c] / taken)
                      : static_cast<std::uint8_t>(std::lround(sum[c] / taken));
      out[3] = static_cast<std::uint8_t>(std::lround(sum[3] / taken));
    }
  return level;
}

}  // namespace

std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height) {
  std::uint32_t levels = 1;
  for (std::uint32_t side = std::max(width, height); side > 1; side /= 2) ++levels;
  return levels;
}

std::vector<RgbaImage> mipChain(const RgbaImage& image, bool srgb) {
  std::vector<RgbaImage> levels;
  const std::uint32_t count = mipLevelCount(image.width, image.height);
  if (count > 1) levels.reserve(count - 1);
  const RgbaImage* above = &image;
  for (std::uint32_t level = 1; level < count; ++level) {
    levels.push_back(halve(*above, srgb));
    above = &levels.back();
  }
  return levels;
}

}  // namespace celvk
