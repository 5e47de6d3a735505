// Unit tests for the paper's toonify() on the CPU (ceil(intensity * M) / M, intensity clamped to
// 0..1 first) and for the shading pipeline names the apps look up. The GPU twin in
// shaders/lighting.glsl is checked against this reference by the GPU tests, not here.
#include "engine/scene/shading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace celvk {
namespace {

// Float rounding of intensity * M and of the final division can move a result by an ulp or two
// (for M = 1000 a few intensities land one ulp below their band, exhaustively checked). 1e-6 is
// far below any band width tested here (1/1000), so floor() or round() would still fail.
constexpr float kUlpSlack = 1e-6f;

float band(std::uint32_t k, std::uint32_t levels) {
  return static_cast<float>(k) / static_cast<float>(levels);
}

TEST(Toonify, NegativeIntensityIsBandZero) {
  // L.N < 0: the surface faces away from the light.
  EXPECT_EQ(toonify(-0.5f, 4), 0.0f);
  EXPECT_EQ(toonify(-1e-6f, 4), 0.0f);
  EXPECT_EQ(toonify(-1.0f, 4), 0.0f);
  EXPECT_EQ(toonify(-100.0f, 1), 0.0f);
}

TEST(Toonify, ZeroIntensityIsBandZero) {
  EXPECT_EQ(toonify(0.0f, 4), 0.0f);
  EXPECT_EQ(toonify(0.0f, 1), 0.0f);
  EXPECT_EQ(toonify(0.0f, 255), 0.0f);
}

TEST(Toonify, FullIntensityIsOne) {
  EXPECT_EQ(toonify(1.0f, 4), 1.0f);
  EXPECT_EQ(toonify(1.0f, 1), 1.0f);
  EXPECT_EQ(toonify(1.0f, 3), 1.0f);
  EXPECT_EQ(toonify(1.0f, 255), 1.0f);
}

TEST(Toonify, IntensityAboveOneIsClamped) {
  EXPECT_EQ(toonify(1.5f, 4), 1.0f);
  EXPECT_EQ(toonify(1.0001f, 4), 1.0f);
  EXPECT_EQ(toonify(100.0f, 7), 1.0f);
}

TEST(Toonify, OneLevelIsLitOrBlack) {
  // M = 1: ceil() sends every intensity in (0, 1] to 1 and only 0 to 0.
  for (const float intensity : {1e-6f, 0.01f, 0.25f, 0.5f, 0.75f, 0.999f, 1.0f})
    EXPECT_EQ(toonify(intensity, 1), 1.0f) << "intensity " << intensity;
  EXPECT_EQ(toonify(0.0f, 1), 0.0f);
  EXPECT_EQ(toonify(-0.5f, 1), 0.0f);
}

TEST(Toonify, BandBoundariesBelongToTheLowerBand) {
  // ceil(k/M * M) = k: an intensity exactly on a boundary keeps its value (exact in binary for
  // M = 4); anything just above it goes up a band.
  EXPECT_EQ(toonify(0.25f, 4), 0.25f);
  EXPECT_EQ(toonify(0.5f, 4), 0.5f);
  EXPECT_EQ(toonify(0.75f, 4), 0.75f);
  EXPECT_EQ(toonify(std::nextafter(0.25f, 1.0f), 4), 0.5f);
  EXPECT_EQ(toonify(0.26f, 4), 0.5f);
  EXPECT_EQ(toonify(std::nextafter(0.25f, 0.0f), 4), 0.25f);
  EXPECT_EQ(toonify(0.01f, 4), 0.25f);
  EXPECT_EQ(toonify(0.51f, 4), 0.75f);
  EXPECT_EQ(toonify(0.76f, 4), 1.0f);
}

TEST(Toonify, PaperRoundsUpNotToNearest) {
  // The paper chose ceil() over round() and floor() to keep the model bright: with M = 4,
  // round(0.3 * 4) / 4 = 0.25 and floor(0.3 * 4) / 4 = 0.25, ceil gives 0.5.
  EXPECT_EQ(toonify(0.3f, 4), 0.5f);
  // 0.9 * 2 = 1.8 -> ceil 2 -> 1; floor would give 0.5.
  EXPECT_EQ(toonify(0.9f, 2), 1.0f);
}

void expectWithinOneBandAbove(std::uint32_t levels, float intensity) {
  const float result = toonify(intensity, levels);
  const float bandWidth = 1.0f / static_cast<float>(levels);
  EXPECT_GE(result, intensity - kUlpSlack) << "M " << levels << " intensity " << intensity;
  EXPECT_LE(result - intensity, bandWidth + kUlpSlack)
      << "M " << levels << " intensity " << intensity;
}

TEST(Toonify, LargeLevelCountsStayWithinOneBandAbove) {
  for (const std::uint32_t levels : {255u, 1000u}) {
    for (int i = 0; i <= 100000; ++i)
      expectWithinOneBandAbove(levels, static_cast<float>(i) / 1e5f);
    // The boundaries and their float neighbours, where rounding of intensity * M matters.
    for (std::uint32_t k = 0; k <= levels; ++k) {
      const float boundary = band(k, levels);
      expectWithinOneBandAbove(levels, boundary);
      expectWithinOneBandAbove(levels, std::nextafter(boundary, 0.0f));
      if (k < levels) expectWithinOneBandAbove(levels, std::nextafter(boundary, 1.0f));
    }
  }
}

TEST(Toonify, ResultIsAlwaysOneOfTheBands) {
  for (const std::uint32_t levels : {1u, 2u, 3u, 4u, 7u, 255u}) {
    std::set<float> bands;
    for (std::uint32_t k = 0; k <= levels; ++k) bands.insert(band(k, levels));
    std::set<float> seen;
    for (int i = -1000; i <= 21000; ++i) {
      const float intensity = static_cast<float>(i) / 20000.0f;  // -0.05 .. 1.05
      const float result = toonify(intensity, levels);
      EXPECT_TRUE(bands.contains(result))
          << "M " << levels << " intensity " << intensity << " gave " << result << ", not k/M";
      seen.insert(result);
    }
    // A fine sweep from below 0 to above 1 reaches every band, 0 and 1 included.
    EXPECT_EQ(seen, bands) << "M " << levels;
  }
}

TEST(Toonify, MonotonicNonDecreasing) {
  for (const std::uint32_t levels : {1u, 2u, 4u, 5u, 255u, 1000u}) {
    float previous = toonify(-0.1f, levels);
    for (int i = -1000; i <= 11000; ++i) {
      const float intensity = static_cast<float>(i) / 10000.0f;
      const float result = toonify(intensity, levels);
      EXPECT_GE(result, previous) << "M " << levels << " intensity " << intensity;
      previous = result;
    }
  }
}

TEST(ShadingNames, FindShadingRoundTripsEveryEntry) {
  for (const ShadingInfo& info : kShadings) {
    const std::optional<Shading> found = findShading(info.name);
    ASSERT_TRUE(found.has_value()) << info.name;
    EXPECT_EQ(*found, info.shading) << info.name;
    EXPECT_EQ(shadingName(info.shading), info.name);
    EXPECT_FALSE(info.description.empty()) << info.name;
  }
}

TEST(ShadingNames, TableIsIndexedByEnumValue) {
  // shadingName() indexes kShadings by the enum value, so the table must be in enum order.
  for (std::size_t i = 0; i < kShadings.size(); ++i)
    EXPECT_EQ(static_cast<std::size_t>(kShadings[i].shading), i) << kShadings[i].name;
}

TEST(ShadingNames, NamesAreUnique) {
  std::set<std::string_view> names;
  for (const ShadingInfo& info : kShadings)
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
}

TEST(ShadingNames, UnknownNamesAreRejected) {
  EXPECT_FALSE(findShading("CEL").has_value());  // case-sensitive
  EXPECT_FALSE(findShading("").has_value());
  EXPECT_FALSE(findShading("toon").has_value());
  EXPECT_FALSE(findShading("cel ").has_value());
  EXPECT_FALSE(findShading("cel-").has_value());
}

TEST(ShadingNames, PaperPipelinesExist) {
  EXPECT_EQ(kShadings.size(), 6u);
  EXPECT_EQ(findShading("flat"), Shading::Flat);
  EXPECT_EQ(findShading("gouraud"), Shading::Gouraud);
  EXPECT_EQ(findShading("phong"), Shading::Phong);
  EXPECT_EQ(findShading("cel"), Shading::Cel);
  EXPECT_EQ(findShading("cel-vertex"), Shading::CelVertex);
  EXPECT_EQ(findShading("cel-pixel"), Shading::CelPixel);
  EXPECT_EQ(shadingName(Shading::Flat), "flat");
  EXPECT_EQ(shadingName(Shading::Gouraud), "gouraud");
  EXPECT_EQ(shadingName(Shading::Phong), "phong");
  EXPECT_EQ(shadingName(Shading::Cel), "cel");
  EXPECT_EQ(shadingName(Shading::CelVertex), "cel-vertex");
  EXPECT_EQ(shadingName(Shading::CelPixel), "cel-pixel");
}

}  // namespace
}  // namespace celvk
