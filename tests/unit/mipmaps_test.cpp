// The CPU mip chain: level sizes down to 1x1, texels the mean of the 2x2 above in linear
// light (so a black and white checker becomes sRGB 188, not the encoded mean 128), alpha
// averaged as it is.
#include "engine/scene/mipmaps.h"

#include <gtest/gtest.h>

namespace celvk {
namespace {

RgbaImage filled(std::uint32_t width, std::uint32_t height, auto texel) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * height * 4);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const std::array<std::uint8_t, 4> value = texel(x, y);
      std::copy(value.begin(), value.end(), &image.pixels[(std::size_t(y) * width + x) * 4]);
    }
  return image;
}

TEST(Mipmaps, LevelCountsGoDownToOneTexel) {
  EXPECT_EQ(mipLevelCount(1, 1), 1u);
  EXPECT_EQ(mipLevelCount(2, 1), 2u);
  EXPECT_EQ(mipLevelCount(5, 3), 3u);
  EXPECT_EQ(mipLevelCount(256, 256), 9u);
  EXPECT_EQ(mipLevelCount(300, 1), 9u);
  const std::vector<RgbaImage> chain = mipChain(filled(5, 3, [](auto, auto) {
    return std::array<std::uint8_t, 4>{1, 2, 3, 4};
  }));
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].width, 2u);
  EXPECT_EQ(chain[0].height, 1u);
  EXPECT_EQ(chain[1].width, 1u);
  EXPECT_EQ(chain[1].height, 1u);
  EXPECT_EQ(chain[1].pixels, (std::vector<std::uint8_t>{1, 2, 3, 4})) << "a flat colour stays";
  EXPECT_TRUE(mipChain(filled(1, 1, [](auto, auto) {
                return std::array<std::uint8_t, 4>{9, 9, 9, 9};
              })).empty());
}

TEST(Mipmaps, ACheckerAveragesInLinearLightAndAlphaAsItIs) {
  const RgbaImage checker = filled(4, 4, [](std::uint32_t x, std::uint32_t y) {
    const std::uint8_t v = (x + y) % 2 ? 255 : 0;
    return std::array<std::uint8_t, 4>{v, v, v, std::uint8_t(255 - v)};
  });
  const std::vector<RgbaImage> chain = mipChain(checker);
  ASSERT_EQ(chain.size(), 2u);
  for (const RgbaImage& level : chain)
    for (std::size_t i = 0; i < level.pixels.size(); i += 4) {
      // Linear 0.5 encodes as sRGB 0.7354: 188 of 255.
      EXPECT_EQ(level.pixels[i], 188);
      EXPECT_EQ(level.pixels[i + 1], 188);
      EXPECT_EQ(level.pixels[i + 2], 188);
      EXPECT_EQ(level.pixels[i + 3], 128) << "alpha 127.5, rounded";
    }
}

TEST(Mipmaps, AnOddSideAveragesWhatLiesAboveEachTexel) {
  // 1x3 column: white, black, white. Level 1 is 1x1 from the first two rows.
  const RgbaImage column = filled(1, 3, [](std::uint32_t, std::uint32_t y) {
    const std::uint8_t v = y == 1 ? 0 : 255;
    return std::array<std::uint8_t, 4>{v, v, v, 255};
  });
  const std::vector<RgbaImage> chain = mipChain(column);
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].pixels, (std::vector<std::uint8_t>{188, 188, 188, 255}));
}

}  // namespace
}  // namespace celvk
