// Golden-image comparison under a stated tolerance (house rule 9). Cel shading turns tiny
// numeric changes into whole-pixel flips at band edges, so the gate is on both the size of
// a difference and the fraction of pixels that differ.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/io/image_file.h"

namespace celvk::test {

// A pixel differs when any channel is off by more than this many 8-bit steps. lavapipe is
// bit-exact for one Mesa, LLVM and CPU; another CPU feature set moves pixels by 1/255.
inline constexpr unsigned kChannelTolerance = 3;
// At most this fraction of pixels may differ (band-edge flips on another CPU).
inline constexpr double kMaxDifferingFraction = 0.005;

struct ImageDifference {
  unsigned maxChannelDifference = 0;
  std::size_t differingPixels = 0;
  double differingFraction = 0.0;
  bool sizesMatch = true;
};

ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected,
                              unsigned channelTolerance = kChannelTolerance);

// Differing pixels in red over a dimmed copy of `expected`.
RgbaImage differenceImage(const RgbaImage& actual, const RgbaImage& expected,
                          unsigned channelTolerance = kChannelTolerance);

// Distance in pixels (Chebyshev) from pixel `index` (row-major) to the nearest pixel of
// another colour in `image`: 1 for a pixel on an edge; `limit` + 1 when none is that close.
int distanceToOtherColor(const RgbaImage& image, std::size_t index, int limit);

// Compares with tests/golden/<name>.png. On failure writes <name>-actual.png and
// <name>-diff.png into the build's tests/output folder. With CELVK_UPDATE_GOLDENS=1 it
// writes the golden instead (docs/testing.md: goldens change only with a reason).
::testing::AssertionResult matchesGolden(const std::string& name, const RgbaImage& actual);

// The same for an animation: tests/golden/<name>.webp (lossless, `fps` frames a second)
// frame by frame, each within the tolerance above; on failure writes <name>-actual.webp and
// the first differing frame's <name>-diff.png. CELVK_UPDATE_GOLDENS=1 writes the golden.
::testing::AssertionResult matchesGoldenAnimation(const std::string& name,
                                                  const std::vector<RgbaImage>& frames,
                                                  std::uint32_t fps);

}  // namespace celvk::test
