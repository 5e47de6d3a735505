// What the celvk-demo tests share: the fixture that runs the demo on an X server of its own
// with validation on, and the picture statistics they assert on.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "engine/io/image_file.h"
#include "tests/support/run_program.h"
#include "tests/support/test_output.h"

namespace celvk::test {

// The demo's default background, (0.05, 0.05, 0.08) in 8-bit UNORM.
constexpr std::array<std::uint8_t, 3> kBackground{13, 13, 20};

struct PictureStats {
  std::size_t objectPixels = 0;  // not the background
  // Distinct colours, counting two that differ by at most 1 per channel as one: the
  // paper's c is interpolated per vertex, so one band can round to 229 or 230.
  std::size_t objectColours = 0;
  std::size_t blackPixels = 0;  // outline colour
  glm::dvec3 meanObjectColour{0.0};
};

inline PictureStats statsOf(const RgbaImage& image, std::uint32_t x0 = 0,
                            std::uint32_t x1 = UINT32_MAX) {
  PictureStats stats;
  std::set<std::uint32_t> colours;
  x1 = std::min(x1, image.width);
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = x0; x < x1; ++x) {
      const std::uint8_t* p = &image.pixels[(std::size_t(y) * image.width + x) * 4];
      if (p[0] == kBackground[0] && p[1] == kBackground[1] && p[2] == kBackground[2]) continue;
      ++stats.objectPixels;
      if (p[0] == 0 && p[1] == 0 && p[2] == 0) ++stats.blackPixels;
      colours.insert(p[0] | p[1] << 8 | p[2] << 16);
      stats.meanObjectColour += glm::dvec3(p[0], p[1], p[2]);
    }
  std::vector<glm::ivec3> clusters;
  for (const std::uint32_t colour : colours) {
    const glm::ivec3 c(colour & 255, (colour >> 8) & 255, colour >> 16);
    const bool near = std::any_of(clusters.begin(), clusters.end(), [&](const glm::ivec3& k) {
      return glm::all(glm::lessThanEqual(glm::abs(k - c), glm::ivec3(1)));
    });
    if (!near) clusters.push_back(c);
  }
  stats.objectColours = clusters.size();
  if (stats.objectPixels) stats.meanObjectColour /= double(stats.objectPixels);
  return stats;
}

inline std::size_t differingPixels(const RgbaImage& a, const RgbaImage& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  std::size_t count = 0;
  for (std::size_t i = 0; i + 3 < std::min(a.pixels.size(), b.pixels.size()); i += 4)
    count += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] ||
             a.pixels[i + 2] != b.pixels[i + 2];
  return count;
}

class DemoWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = testOutputDir() / ("demo-" + name);
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }

  std::filesystem::path file(const std::string& name) const { return folder_ / name; }

  void writeText(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
  }

  // celvk-demo with `arguments` on a fresh Xvfb server, validation on.
  // xvfb-run with the X authority file in the test's folder: by default it makes a
  // temporary folder for it, and removing that failed now and then on a loaded machine
  // (exit 5, "problem while cleaning up temporary directory", the demo's own code lost).
  // The display number is this process's own (its pid, times 16, plus a count), not
  // xvfb-run -a's first free one: two test processes starting servers at the same moment
  // would both pick that one, so the tests could not run side by side.
  std::string xvfbRunFlags(const std::string& screen = "1280x1024x24") const {
    static unsigned serversStarted = 0;
    const unsigned display = unsigned(getpid()) * 16 + (serversStarted++ % 16);
    return "-n " + std::to_string(display) + " -f '" + (folder_ / "Xauthority").string() +
           "' -s '-screen 0 " + screen + "' ";
  }

  ProcessResult runDemo(const std::string& arguments) const {
    return runProgram(CELVK_XVFB_RUN,
                      xvfbRunFlags() + "'" + std::string(CELVK_DEMO_EXE) + "' " + arguments,
                      "CELVK_VALIDATION=1", folder_ / "run");
  }

  // The demo at 320x240 pressing each step's key (none for "") and then taking a screenshot
  // NAME.png, two frames apart (events at a frame run before it is drawn), then quitting.
  ProcessResult runSteps(const std::vector<std::pair<std::string, std::string>>& steps,
                         const std::string& arguments = "") const {
    std::string script;
    std::uint32_t frame = 2;
    for (const auto& [key, name] : steps) {
      if (!key.empty()) script += std::to_string(frame) + " key " + key + "\n";
      script += std::to_string(frame) + " screenshot " + file(name + ".png").string() + "\n";
      frame += 2;
    }
    script += std::to_string(frame) + " quit\n";
    writeText("script.txt", script);
    return runDemo("--size 320x240 " + arguments + " --script '" + file("script.txt").string() +
                   "'");
  }

  RgbaImage screenshot(const std::string& name) const {
    const std::filesystem::path path = file(name);
    EXPECT_TRUE(std::filesystem::exists(path)) << path;
    if (!std::filesystem::exists(path)) return {};
    return readImage(path);
  }

  std::filesystem::path folder_;
};

}  // namespace celvk::test
