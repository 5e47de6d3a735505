// The toon lookups on the CPU: colour stops checked and turned into ramp texels, image
// files read (first row for a ramp, every row for X-Toon) with one-line errors, the texel an
// intensity picks, and the built-in defaults.
#include "engine/scene/toon_lookup.h"

#include <gtest/gtest.h>

#include "engine/io/image_file.h"
#include "engine/io/toon_lookup_file.h"
#include "tests/unit/loader_test_support.h"

namespace celvk {
namespace {

using test_support::errorOf;
using test_support::ScratchDir;

// The paper's M = 4 bands as stops: black for intensity 0, then k / 4 up to each k / 4.
std::vector<ColorStop> paperStops() {
  return {{0.0f, glm::vec3(0.0f)},
          {1.0f / 256.0f, glm::vec3(0.25f)},
          {0.25f, glm::vec3(0.5f)},
          {0.5f, glm::vec3(0.75f)},
          {0.75f, glm::vec3(1.0f)}};
}

TEST(ToonLookup, StopsGiveEachTexelTheLastStopAtOrBeforeIt) {
  const ToonLookup ramp = rampFromStops(paperStops());
  ASSERT_EQ(ramp.width, kRampTexels);
  ASSERT_EQ(ramp.height, 1u);
  EXPECT_EQ(rampTexel(ramp, 0.0f), glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(rampTexel(ramp, -3.0f), glm::vec4(0, 0, 0, 1));  // clamped, as the shader
  EXPECT_EQ(rampTexel(ramp, 0.1f), glm::vec4(0.25f, 0.25f, 0.25f, 1));
  EXPECT_EQ(rampTexel(ramp, 0.3f), glm::vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(rampTexel(ramp, 0.74f), glm::vec4(0.75f, 0.75f, 0.75f, 1));
  EXPECT_EQ(rampTexel(ramp, 1.0f), glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(rampTexel(ramp, 2.0f), glm::vec4(1, 1, 1, 1));
  // The paper's toonify() is ceil(i * 4) / 4: the ramp gives the same away from the band
  // edges and below 1/256 (where the paper's first band starts at 0+).
  for (float i = 0.01f; i < 1.0f; i += 0.0137f) {
    const float band = std::ceil(i * 4.0f) / 4.0f;
    if (std::abs(i * 4.0f - std::round(i * 4.0f)) > 0.01f) {
      EXPECT_EQ(rampTexel(ramp, i).r, band) << "intensity " << i;
    }
  }
  // One stop: one colour everywhere; a stop after 0: the first colour below it too.
  EXPECT_EQ(rampTexel(rampFromStops({{0.5f, glm::vec3(0.2f)}}), 0.0f).g, 0.2f);
}

TEST(ToonLookup, BadStopsAreRefusedWithTheirProblem) {
  EXPECT_EQ(colorStopsProblem({}), "at least one colour stop is needed");
  EXPECT_EQ(colorStopsProblem({{1.5f, glm::vec3(1)}}), "stop 0: at 1.5 is not in 0..1");
  EXPECT_EQ(colorStopsProblem({{0.5f, glm::vec3(1)}, {0.5f, glm::vec3(0)}}),
            "stop 1: at 0.5 is not after the previous stop's 0.5 (stops are sorted by at)");
  EXPECT_EQ(colorStopsProblem({{0.0f, glm::vec3(-1, 0, 0)}}),
            "stop 0: colour components must be finite and >= 0");
  EXPECT_EQ(colorStopsProblem(paperStops()), "");
  EXPECT_EQ(errorOf([] { rampFromStops({}); }), "at least one colour stop is needed");
}

RgbaImage twoRowImage() {
  RgbaImage image{.width = 3, .height = 2};
  image.pixels = {0, 0, 0, 255, 128, 128, 128, 255, 255, 0, 0, 255,  // top row
                  9, 9, 9, 255, 9,   9,   9,   255, 9,   9, 9, 255};
  return image;
}

TEST(ToonLookup, ImagesAreFactorsOfTheirBytes) {
  const ToonLookup ramp = rampFromImage(twoRowImage());
  ASSERT_EQ(ramp.width, 3u);
  ASSERT_EQ(ramp.height, 1u);  // the first row only
  EXPECT_EQ(ramp.texels[1], glm::vec4(128 / 255.0f, 128 / 255.0f, 128 / 255.0f, 1));
  EXPECT_EQ(rampTexel(ramp, 0.99f), glm::vec4(1, 0, 0, 1));
  const ToonLookup map = lookupFromImage(twoRowImage());
  ASSERT_EQ(map.height, 2u);
  EXPECT_EQ(map.texels[3], glm::vec4(9 / 255.0f, 9 / 255.0f, 9 / 255.0f, 1));
}

TEST(ToonLookup, FilesReadTheirRowsAndFailInOneLine) {
  ScratchDir scratch;
  const std::filesystem::path png = scratch.path() / "ramp.png";
  writePng(png, twoRowImage());
  EXPECT_EQ(readRampFile(png), rampFromImage(twoRowImage()));
  EXPECT_EQ(readXToonFile(png), lookupFromImage(twoRowImage()));
  const std::filesystem::path missing = scratch.path() / "missing.png";
  EXPECT_EQ(errorOf([&] { readRampFile(missing); }), missing.string() + ": no such file");
  const std::filesystem::path empty = scratch.write("empty.png", "");
  EXPECT_EQ(errorOf([&] { readRampFile(empty); }), empty.string() + ": empty file, not an image");
  const std::filesystem::path text = scratch.write("text.png", "not a picture\n");
  EXPECT_EQ(errorOf([&] { readXToonFile(text); }),
            text.string() + ": not an image stb_image or OpenImageIO can read");
  EXPECT_EQ(errorOf([&] { readRampFile(scratch.path()); }),
            scratch.path().string() + ": is a folder, not an image");
}

TEST(ToonLookup, DefaultsAreAThreeToneRampAndAMapThatFlattensWithDetail) {
  const ToonLookup ramp = defaultRamp();
  EXPECT_EQ(rampTexel(ramp, 0.1f).r, 0.3f);
  EXPECT_EQ(rampTexel(ramp, 0.5f).r, 0.65f);
  EXPECT_EQ(rampTexel(ramp, 0.9f).r, 1.0f);
  const ToonLookup map = defaultXToon();
  ASSERT_GT(map.height, 2u);
  EXPECT_EQ(map.width, ramp.width);
  for (std::uint32_t x = 0; x < map.width; ++x) {
    EXPECT_EQ(map.texels[x], ramp.texels[x]) << "the top row is the ramp";
    EXPECT_NEAR(map.texels[std::size_t(map.height - 1) * map.width + x].r, 0.8f, 1e-6f)
        << "the bottom row is flat";
  }
}

}  // namespace
}  // namespace celvk
