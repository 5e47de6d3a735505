// How long this process has run: the start-up figures (time to the first frame) count the
// dynamic loader's work before main() too, which a clock started in main() would miss.
#pragma once

namespace celvk {

// Seconds from the process's creation (the kernel's start time in /proc/self/stat, in
// clock ticks: 10 ms steps) to now; 0 when /proc is not there.
double secondsSinceProcessStart();

}  // namespace celvk
