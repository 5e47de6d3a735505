// Progress of a long run, on stderr: on a terminal one line rewritten in place
// ("frame 37/240, 12.4 s, about 68 s left"), otherwise a line every tenth of the way, and
// nothing with --quiet. celvk-render's --sequence and celvk-bench's sweep report through
// it. Owns the wording and when a line is due; what counts as a step is the caller's.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace celvk {

// "frame 37/240, 12.4 s, about 68 s left": `done` of `total` `unit`s after `elapsed`
// seconds, and the time left at the rate so far (none before the first is done, nor after
// the last); then ": `detail`" when there is one (what the last step was).
std::string progressLine(const std::string& unit, std::uint32_t done, std::uint32_t total,
                         double elapsed, const std::string& detail = "");

enum class ProgressStyle {
  Quiet,    // nothing
  InPlace,  // a terminal: one line, rewritten ("\r", cleared to its end) at every step
  Lines,    // a pipe or file: a line at each tenth of the way (every step when fewer than 10)
};

// InPlace when `fd` is a terminal, Lines otherwise; Quiet when `quiet`.
ProgressStyle progressStyleFor(bool quiet, int fd);

class Progress {
 public:
  // `clock` gives seconds since any fixed point (default: std::chrono::steady_clock).
  Progress(std::ostream& out, ProgressStyle style, std::string unit,
           std::function<double()> clock = {});
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();  // ends an in-place line

  // `done` of `total` steps are finished (0 at the start prints nothing); `detail` says
  // what the last one was.
  void update(std::uint32_t done, std::uint32_t total, const std::string& detail = "");

 private:
  std::ostream& out_;
  ProgressStyle style_;
  std::string unit_;
  std::function<double()> clock_;
  double start_ = 0.0;
  std::uint32_t tenthsShown_ = 0;  // Lines: the last tenth of the way printed
  bool lineOpen_ = false;          // InPlace: a line without its newline yet
};

}  // namespace celvk
