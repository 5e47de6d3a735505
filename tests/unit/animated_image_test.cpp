// Animated GIF and WebP files (io/animated_image.h): written and read back through
// OpenImageIO with their frame count, size, frame rate and looping; lossless WebP keeps
// every pixel, GIF stays within its palette's error; mistakes are one error naming the
// file, and a failed write leaves nothing.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/check.h"
#include "engine/io/animated_image.h"
#include "engine/io/image_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk::test {
namespace {

using test_support::errorOf;

// Frame `k` of a small cel-like clip: three flat bands and a disc that moves right, plus a
// smooth gradient strip along the bottom (more colours than a GIF palette holds exactly).
RgbaImage bandedFrame(std::uint32_t k, std::uint32_t width = 48, std::uint32_t height = 32) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * height * 4);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      std::uint8_t* p = &image.pixels[(std::size_t(y) * width + x) * 4];
      const float dx = float(x) - float(8 + 6 * k), dy = float(y) - 12.0f;
      if (y >= height - 6) {
        p[0] = std::uint8_t(x * 255 / (width - 1));
        p[1] = std::uint8_t(y * 40 % 256);
        p[2] = std::uint8_t(255 - x * 200 / (width - 1));
      } else if (dx * dx + dy * dy < 36.0f) {
        p[0] = 230, p[1] = 80, p[2] = 60;
      } else {
        const std::uint8_t band = std::uint8_t(60 + 60 * (x * 3 / width));
        p[0] = band, p[1] = band, p[2] = std::uint8_t(band + 30);
      }
      p[3] = 255;
    }
  return image;
}

// The largest difference of any channel between two images of the same size, and the mean.
struct ImageDifference {
  int largest = 0;
  double mean = 0.0;
};

ImageDifference differenceOf(const RgbaImage& a, const RgbaImage& b) {
  ImageDifference difference;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int d = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    difference.largest = std::max(difference.largest, d);
    difference.mean += d;
  }
  difference.mean /= double(a.pixels.size());
  return difference;
}

AnimatedImage writeAndRead(const std::filesystem::path& file, AnimatedImageFormat format,
                           std::uint32_t frames, const AnimatedImageSettings& settings) {
  AnimatedImageWriter writer(file, format, 48, 32, settings);
  for (std::uint32_t k = 0; k < frames; ++k) writer.add(bandedFrame(k));
  EXPECT_FALSE(std::filesystem::exists(file)) << "written before finish()";
  writer.finish();
  EXPECT_EQ(writer.frameCount(), frames);
  return readAnimatedImage(file);
}

TEST(AnimatedImageFile, FormatsComeFromTheExtension) {
  EXPECT_EQ(animatedImageFormatFor("turn.gif"), AnimatedImageFormat::Gif);
  EXPECT_EQ(animatedImageFormatFor("a/b/Turn.GIF"), AnimatedImageFormat::Gif);
  EXPECT_EQ(animatedImageFormatFor("turn.webp"), AnimatedImageFormat::WebP);
  EXPECT_FALSE(animatedImageFormatFor("turn.png"));
  EXPECT_FALSE(animatedImageFormatFor("turn"));
  EXPECT_FALSE(animatedImageFormatFor("turn.gif/"));
}

// GIF counts time in hundredths of a second: the nearest delay, never under 2.
TEST(AnimatedImageFile, GifDelaysAreTheNearestHundredths) {
  EXPECT_EQ(gifFrameDelay(10), 10u);
  EXPECT_EQ(gifFrameDelay(24), 4u);
  EXPECT_EQ(gifFrameDelay(25), 4u);
  EXPECT_EQ(gifFrameDelay(30), 3u);
  EXPECT_EQ(gifFrameDelay(50), 2u);
  EXPECT_EQ(gifFrameDelay(60), 2u);
  EXPECT_EQ(gifFrameDelay(240), 2u);
  EXPECT_EQ(gifFrameDelay(1), 100u);
}

TEST(AnimatedImageFile, LosslessWebPKeepsEveryFrameExactly) {
  test_support::ScratchDir scratch;
  const AnimatedImage read =
      writeAndRead(scratch.path() / "clip.webp", AnimatedImageFormat::WebP, 5, {.fps = 20});
  EXPECT_EQ(read.width, 48u);
  EXPECT_EQ(read.height, 32u);
  EXPECT_EQ(read.loopCount, 0) << "loops forever";
  EXPECT_NEAR(read.fps, 20.0, 1e-6);
  ASSERT_EQ(read.frames.size(), 5u);
  for (std::uint32_t k = 0; k < 5; ++k)
    EXPECT_EQ(read.frames[k].pixels, bandedFrame(k).pixels) << "frame " << k;
  // OpenImageIO, which reads any image for the engine, sees the same first frame.
  EXPECT_EQ(readImage(scratch.path() / "clip.webp").pixels, bandedFrame(0).pixels);
}

// Frame rates that do not divide 1000 ms keep their mean rate: 33 and 34 ms alternate.
TEST(AnimatedImageFile, WebPKeepsAnUnevenRate) {
  test_support::ScratchDir scratch;
  const AnimatedImage read =
      writeAndRead(scratch.path() / "clip.webp", AnimatedImageFormat::WebP, 6, {.fps = 30});
  ASSERT_EQ(read.frames.size(), 6u);
  EXPECT_NEAR(read.fps, 30.0, 1e-6) << "6 frames in 200 ms";
}

// --quality: a lossy WebP of a detailed picture is much smaller than the lossless one, and
// close to it.
TEST(AnimatedImageFile, LossyWebPIsSmallerAndClose) {
  test_support::ScratchDir scratch;
  // Soft noise (a hash of the position, blurred by its neighbours), moving a pixel a frame.
  const auto detailed = [](std::uint32_t k) {
    const auto hash = [](std::uint32_t x, std::uint32_t y) {
      std::uint32_t h = x * 374761393u + y * 668265263u;
      h = (h ^ (h >> 13)) * 1274126177u;
      return std::uint8_t(h >> 24);
    };
    RgbaImage image{.width = 128, .height = 96, .pixels = {}};
    for (std::uint32_t y = 0; y < 96; ++y)
      for (std::uint32_t x = 0; x < 128; ++x) {
        const std::uint32_t u = x + k, v = y;
        const auto soft =
            std::uint8_t((hash(u, v) + hash(u + 1, v) + hash(u, v + 1) + hash(u + 1, v + 1)) / 4);
        image.pixels.insert(image.pixels.end(),
                            {soft, std::uint8_t(y * 2), std::uint8_t(255 - soft / 2), 255});
      }
    return image;
  };
  const std::filesystem::path lossless = scratch.path() / "lossless.webp",
                              lossy = scratch.path() / "lossy.webp";
  for (const auto& [file, quality] :
       {std::pair{lossless, std::optional<float>()}, std::pair{lossy, std::optional(75.0f)}}) {
    AnimatedImageWriter writer(file, AnimatedImageFormat::WebP, 128, 96,
                               {.fps = 10, .webpQuality = quality});
    for (std::uint32_t k = 0; k < 3; ++k) writer.add(detailed(k));
    writer.finish();
  }
  EXPECT_LT(std::filesystem::file_size(lossy) * 2, std::filesystem::file_size(lossless));
  const AnimatedImage read = readAnimatedImage(lossy);
  ASSERT_EQ(read.frames.size(), 3u);
  for (std::uint32_t k = 0; k < 3; ++k)
    EXPECT_LT(differenceOf(read.frames[k], detailed(k)).mean, 12.0)
        << "frame " << k;  // noise: lossy's worst
}

// libwebp stores a frame identical to the one before as a longer showing of that one: the
// file plays the same, with fewer frames in it.
TEST(AnimatedImageFile, WebPMergesRepeatedFramesKeepingTheirTime) {
  test_support::ScratchDir scratch;
  const std::filesystem::path file = scratch.path() / "still.webp";
  AnimatedImageWriter writer(file, AnimatedImageFormat::WebP, 48, 32, {.fps = 10});
  for (const std::uint32_t k : {0u, 0u, 0u, 1u}) writer.add(bandedFrame(k));
  writer.finish();
  const AnimatedImage read = readAnimatedImage(file);
  ASSERT_EQ(read.frames.size(), 2u);
  EXPECT_NEAR(read.fps, 2.0 / 0.4, 1e-6) << "two frames over the four frames' 0.4 s";
  EXPECT_EQ(read.frames[1].pixels, bandedFrame(1).pixels);
}

// A palette per frame, dithered: the flat bands come back as they were, the gradient
// within a palette step.
TEST(AnimatedImageFile, GifKeepsFramesWithinItsPalette) {
  test_support::ScratchDir scratch;
  const AnimatedImage read =
      writeAndRead(scratch.path() / "clip.gif", AnimatedImageFormat::Gif, 5, {.fps = 25});
  EXPECT_EQ(read.width, 48u);
  EXPECT_EQ(read.height, 32u);
  EXPECT_EQ(read.loopCount, 0) << "loops forever";
  EXPECT_NEAR(read.fps, 25.0, 1e-6) << "four hundredths of a second a frame";
  ASSERT_EQ(read.frames.size(), 5u);
  for (std::uint32_t k = 0; k < 5; ++k) {
    const RgbaImage expected = bandedFrame(k);
    const ImageDifference difference = differenceOf(read.frames[k], expected);
    EXPECT_LT(difference.mean, 2.0) << "frame " << k;
    EXPECT_LE(difference.largest, 48) << "frame " << k;
    // The bands and the disc (all but the gradient strip) have few colours: exact.
    const std::size_t flatBytes = std::size_t(48) * (32 - 6) * 4;
    EXPECT_TRUE(std::equal(expected.pixels.begin(), expected.pixels.begin() + flatBytes,
                           read.frames[k].pixels.begin()))
        << "frame " << k;
  }
}

TEST(AnimatedImageFile, GifRateIsWhatItsDelayPlays) {
  test_support::ScratchDir scratch;
  const AnimatedImage read =
      writeAndRead(scratch.path() / "clip.gif", AnimatedImageFormat::Gif, 2, {.fps = 30});
  EXPECT_NEAR(read.fps, 100.0 / 3.0, 1e-6);
}

TEST(AnimatedImageFile, MistakesNameTheFileAndLeaveNothing) {
  test_support::ScratchDir scratch;
  for (const AnimatedImageFormat format : {AnimatedImageFormat::Gif, AnimatedImageFormat::WebP}) {
    const std::filesystem::path file =
        scratch.path() / (format == AnimatedImageFormat::Gif ? "bad.gif" : "bad.webp");
    {
      AnimatedImageWriter writer(file, format, 48, 32, {.fps = 10});
      const std::string wrongSize = errorOf([&] { writer.add(bandedFrame(0, 32, 32)); });
      EXPECT_EQ(wrongSize,
                "cannot write " + file.string() + ": a 32x32 frame in a 48x32 animation");
      EXPECT_EQ(errorOf([&] { writer.finish(); }),
                "cannot write " + file.string() + ": no frames to write");
    }
    EXPECT_FALSE(std::filesystem::exists(file));
    // The folder vanishes while the frames are encoded: the write fails, nothing is left.
    const std::filesystem::path gone = scratch.path() / "gone";
    std::filesystem::create_directories(gone);
    AnimatedImageWriter writer(gone / file.filename(), format, 48, 32, {.fps = 10});
    writer.add(bandedFrame(0));
    std::filesystem::remove_all(gone);
    const std::string missing = errorOf([&] { writer.finish(); });
    EXPECT_EQ(missing.rfind("cannot write " + (gone / file.filename()).string() + ": ", 0), 0u)
        << missing;
    EXPECT_FALSE(std::filesystem::exists(gone));
  }
  EXPECT_EQ(errorOf([&] {
              AnimatedImageWriter(scratch.path() / "e.webp", AnimatedImageFormat::WebP, 0, 32,
                                  {.fps = 10});
            }),
            "cannot write " + (scratch.path() / "e.webp").string() + ": the frames are empty");
  const std::string unread = errorOf([&] { readAnimatedImage(scratch.path() / "none.gif"); });
  EXPECT_EQ(unread, "cannot read " + (scratch.path() / "none.gif").string() + ": no such file");
  const std::string garbage =
      errorOf([&] { readAnimatedImage(scratch.write("junk.gif", "GIF89a not really")); });
  EXPECT_EQ(garbage.rfind("cannot read " + (scratch.path() / "junk.gif").string() + ": ", 0), 0u)
      << garbage;
  EXPECT_EQ(garbage.find('\n'), std::string::npos) << garbage;
}

}  // namespace
}  // namespace celvk::test
