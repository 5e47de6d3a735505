// Progress lines: the wording, the rate's estimate and when each style prints.
#include "apps/common/progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace celvk {
namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string progressLine(const std::string& unit, std::uint32_t done, std::uint32_t total,
                         double elapsed, const std::string& detail) {
  char text[160];
  std::snprintf(text, sizeof(text), "%s %u/%u, %.1f s", unit.c_str(), done, total, elapsed);
  std::string line = text;
  if (done > 0 && done < total) {
    const double left = elapsed / double(done) * double(total - done);
    std::snprintf(text, sizeof(text), ", about %.0f s left", std::round(left));
    line += text;
  }
  if (!detail.empty()) line += ": " + detail;
  return line;
}

ProgressStyle progressStyleFor(bool quiet, int fd) {
  if (quiet) return ProgressStyle::Quiet;
  return ::isatty(fd) ? ProgressStyle::InPlace : ProgressStyle::Lines;
}

Progress::Progress(std::ostream& out, ProgressStyle style, std::string unit,
                   std::function<double()> clock)
    : out_(out),
      style_(style),
      unit_(std::move(unit)),
      clock_(clock ? std::move(clock) : std::function<double()>(steadySeconds)),
      start_(clock_()) {}

Progress::~Progress() {
  if (lineOpen_) out_ << "\n" << std::flush;
}

void Progress::update(std::uint32_t done, std::uint32_t total, const std::string& detail) {
  if (style_ == ProgressStyle::Quiet || total == 0 || done == 0) return;
  const std::string line = progressLine(unit_, done, total, clock_() - start_, detail);
  if (style_ == ProgressStyle::InPlace) {
    out_ << "\r" << line << "\x1b[K" << std::flush;  // carriage return, then clear the rest
    lineOpen_ = done < total;
    if (!lineOpen_) out_ << "\n" << std::flush;
    return;
  }
  // Lines: the first step past each tenth, and the last step.
  const std::uint32_t tenths = std::uint32_t(std::uint64_t(done) * 10 / total);
  if (tenths > tenthsShown_ || done == total || total < 10) {
    tenthsShown_ = tenths;
    out_ << line << "\n" << std::flush;
  }
}

}  // namespace celvk
