// Progress lines: their wording and estimate, a line at each tenth of the way when stderr
// is not a terminal, one line rewritten in place when it is, and nothing when quiet.
#include "apps/common/progress.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace celvk {
namespace {

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Progress, TheLineSaysHowFarHowLongAndHowLongIsLeft) {
  EXPECT_EQ(progressLine("frame", 37, 240, 12.4), "frame 37/240, 12.4 s, about 68 s left");
  EXPECT_EQ(progressLine("frame", 120, 240, 10.0), "frame 120/240, 10.0 s, about 10 s left");
  EXPECT_EQ(progressLine("frame", 240, 240, 20.04), "frame 240/240, 20.0 s");
  EXPECT_EQ(progressLine("frame", 0, 240, 0.0), "frame 0/240, 0.0 s");  // no rate yet
  // What the last step was, after the times (celvk-bench's configurations).
  EXPECT_EQ(progressLine("configuration", 3, 4, 3.0, "cel 640x360 knot d=64"),
            "configuration 3/4, 3.0 s, about 1 s left: cel 640x360 knot d=64");
}

TEST(Progress, WithoutATerminalALineAtEachTenthOfTheWay) {
  std::ostringstream out;
  double now = 0.0;
  {
    Progress progress(out, ProgressStyle::Lines, "frame", [&] { return now; });
    for (std::uint32_t done = 0; done <= 240; ++done) {
      progress.update(done, 240);
      now += 0.5;
    }
  }
  const std::vector<std::string> lines = linesOf(out.str());
  ASSERT_EQ(lines.size(), 10u) << out.str();
  EXPECT_EQ(lines.front(), "frame 24/240, 12.0 s, about 108 s left");
  EXPECT_EQ(lines[4], "frame 120/240, 60.0 s, about 60 s left");
  EXPECT_EQ(lines.back(), "frame 240/240, 120.0 s");
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(Progress, AShortRunReportsEveryStep) {
  std::ostringstream out;
  Progress progress(out, ProgressStyle::Lines, "frame", [] { return 1.0; });
  for (std::uint32_t done = 0; done <= 3; ++done) progress.update(done, 3);
  EXPECT_EQ(linesOf(out.str()),
            (std::vector<std::string>{"frame 1/3, 0.0 s, about 0 s left",
                                      "frame 2/3, 0.0 s, about 0 s left", "frame 3/3, 0.0 s"}));
}

TEST(Progress, OnATerminalOneLineIsRewrittenAndEndedOnce) {
  std::ostringstream out;
  double now = 0.0;
  {
    Progress progress(out, ProgressStyle::InPlace, "frame", [&] { return now; });
    for (std::uint32_t done = 0; done <= 4; ++done, now += 1.0) progress.update(done, 4);
  }
  const std::string text = out.str();
  EXPECT_EQ(text,
            "\rframe 1/4, 1.0 s, about 3 s left\x1b[K\rframe 2/4, 2.0 s, about 2 s left\x1b[K"
            "\rframe 3/4, 3.0 s, about 1 s left\x1b[K\rframe 4/4, 4.0 s\x1b[K\n");
}

TEST(Progress, AnInterruptedLineOnATerminalStillEndsWithANewline) {
  std::ostringstream out;
  {
    Progress progress(out, ProgressStyle::InPlace, "frame", [] { return 0.0; });
    progress.update(1, 10);
  }
  ASSERT_FALSE(out.str().empty());
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(Progress, QuietWritesNothing) {
  std::ostringstream out;
  {
    Progress progress(out, ProgressStyle::Quiet, "frame");
    for (std::uint32_t done = 0; done <= 30; ++done) progress.update(done, 30);
  }
  EXPECT_TRUE(out.str().empty());
  EXPECT_EQ(progressStyleFor(true, 2), ProgressStyle::Quiet);
}

}  // namespace
}  // namespace celvk
