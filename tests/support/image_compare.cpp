// Pixel statistics, diff images and the golden-file workflow.
#include "tests/support/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/core/check.h"
#include "engine/io/animated_image.h"
#include "tests/support/test_output.h"

namespace celvk::test {
namespace {

unsigned pixelDifference(const uint8_t* a, const uint8_t* b) {
  unsigned difference = 0;
  for (int c = 0; c < 4; ++c) difference = std::max(difference, unsigned(std::abs(a[c] - b[c])));
  return difference;
}

}  // namespace

ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected,
                              unsigned channelTolerance) {
  ImageDifference result;
  if (actual.width != expected.width || actual.height != expected.height) {
    result.sizesMatch = false;
    result.differingFraction = 1.0;
    return result;
  }
  const std::size_t pixels = std::size_t(actual.width) * actual.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    const unsigned difference = pixelDifference(&actual.pixels[i * 4], &expected.pixels[i * 4]);
    result.maxChannelDifference = std::max(result.maxChannelDifference, difference);
    if (difference > channelTolerance) result.differingPixels++;
  }
  result.differingFraction = pixels ? double(result.differingPixels) / double(pixels) : 0.0;
  return result;
}

int distanceToOtherColor(const RgbaImage& image, std::size_t index, int limit) {
  const int width = int(image.width), height = int(image.height);
  const int x = int(index % image.width), y = int(index / image.width);
  const uint8_t* pixel = image.pixels.data() + index * 4;
  for (int r = 1; r <= limit; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;  // the ring at distance r
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const uint8_t* other = image.pixels.data() + (std::size_t(ny) * image.width + nx) * 4;
        if (!std::equal(pixel, pixel + 4, other)) return r;
      }
  return limit + 1;
}

RgbaImage differenceImage(const RgbaImage& actual, const RgbaImage& expected,
                          unsigned channelTolerance) {
  RgbaImage diff = expected;
  if (actual.width != expected.width || actual.height != expected.height) return actual;
  for (std::size_t i = 0; i < diff.pixels.size() / 4; ++i) {
    uint8_t* out = &diff.pixels[i * 4];
    if (pixelDifference(&actual.pixels[i * 4], &expected.pixels[i * 4]) > channelTolerance) {
      out[0] = 255, out[1] = 0, out[2] = 0;
    } else {
      out[0] = uint8_t(out[0] / 4), out[1] = uint8_t(out[1] / 4), out[2] = uint8_t(out[2] / 4);
    }
    out[3] = 255;
  }
  return diff;
}

::testing::AssertionResult matchesGolden(const std::string& name, const RgbaImage& actual) {
  const std::filesystem::path golden = std::filesystem::path(CELVK_GOLDEN_DIR) / (name + ".png");
  const char* update = std::getenv("CELVK_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    writePng(golden, actual);
    return ::testing::AssertionSuccess() << "updated " << golden.string();
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure()
           << "no golden " << golden.string()
           << " (create it with scripts/update-goldens.sh and commit it with a reason)";
  const RgbaImage expected = readImage(golden);
  const ImageDifference difference = compareImages(actual, expected);
  std::ostringstream stats;
  stats << name << ": max channel difference " << difference.maxChannelDifference << "/255, "
        << difference.differingPixels << " pixels (" << 100.0 * difference.differingFraction
        << "%) differ by more than " << kChannelTolerance << "/255; allowed "
        << 100.0 * kMaxDifferingFraction << "%";
  if (difference.sizesMatch && difference.differingFraction <= kMaxDifferingFraction)
    return ::testing::AssertionSuccess() << stats.str();

  const std::filesystem::path output = testOutputDir();
  std::filesystem::create_directories(output);
  writePng(output / (name + "-actual.png"), actual);
  writePng(output / (name + "-diff.png"), differenceImage(actual, expected));
  if (!difference.sizesMatch)
    return ::testing::AssertionFailure()
           << name << ": size " << actual.width << "x" << actual.height << " but the golden is "
           << expected.width << "x" << expected.height << "; wrote " << (output / name).string()
           << "-actual.png";
  return ::testing::AssertionFailure()
         << stats.str() << "; wrote " << (output / name).string() << "-actual.png and -diff.png";
}

namespace {

void writeAnimation(const std::filesystem::path& path, const std::vector<RgbaImage>& frames,
                    std::uint32_t fps) {
  AnimatedImageWriter writer(path, AnimatedImageFormat::WebP, frames.front().width,
                             frames.front().height, {.fps = fps});
  for (const RgbaImage& frame : frames) writer.add(frame);
  writer.finish();
}

}  // namespace

::testing::AssertionResult matchesGoldenAnimation(const std::string& name,
                                                  const std::vector<RgbaImage>& frames,
                                                  std::uint32_t fps) {
  if (frames.empty()) return ::testing::AssertionFailure() << name << ": no frames";
  const std::filesystem::path golden = std::filesystem::path(CELVK_GOLDEN_DIR) / (name + ".webp");
  const char* update = std::getenv("CELVK_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    writeAnimation(golden, frames, fps);
    return ::testing::AssertionSuccess() << "updated " << golden.string();
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure()
           << "no golden " << golden.string()
           << " (create it with scripts/update-goldens.sh and commit it with a reason)";
  const AnimatedImage expected = readAnimatedImage(golden);
  const std::filesystem::path output = testOutputDir();
  const std::filesystem::path actualFile = output / (name + "-actual.webp");
  if (expected.frames.size() != frames.size() || std::abs(expected.fps - double(fps)) > 1e-6) {
    writeAnimation(actualFile, frames, fps);
    return ::testing::AssertionFailure()
           << name << ": " << frames.size() << " frames at " << fps << " fps, but the golden has "
           << expected.frames.size() << " at " << expected.fps << "; wrote " << actualFile.string();
  }
  unsigned worstChannel = 0;
  double worstFraction = 0.0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const ImageDifference difference = compareImages(frames[k], expected.frames[k]);
    worstChannel = std::max(worstChannel, difference.maxChannelDifference);
    worstFraction = std::max(worstFraction, difference.differingFraction);
    if (!difference.sizesMatch || difference.differingFraction > kMaxDifferingFraction) {
      writeAnimation(actualFile, frames, fps);
      writePng(output / (name + "-diff.png"), differenceImage(frames[k], expected.frames[k]));
      return ::testing::AssertionFailure()
             << name << ": frame " << k << ": " << difference.differingPixels << " pixels ("
             << 100.0 * difference.differingFraction << "%) differ by more than "
             << kChannelTolerance << "/255; allowed " << 100.0 * kMaxDifferingFraction
             << "%; wrote " << actualFile.string() << " and " << name << "-diff.png";
    }
  }
  return ::testing::AssertionSuccess()
         << name << ": " << frames.size() << " frames, max channel difference " << worstChannel
         << "/255, at most " << 100.0 * worstFraction
         << "% of a frame's pixels differ by more than " << kChannelTolerance << "/255; allowed "
         << 100.0 * kMaxDifferingFraction << "%";
}

}  // namespace celvk::test
