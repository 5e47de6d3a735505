// How much memory this process has held: the figure the benchmarks print beside their times
// (celvk-bench's report; celvk-demo's --benchmark). Linux only, like the rest of the apps.
#pragma once

namespace celvk {

// The most resident memory (RSS) this process has had so far, in MiB: VmHWM from
// /proc/self/status, or getrusage's ru_maxrss where /proc is not mounted. Lavapipe's
// device memory is host memory, so on it this includes every buffer and image.
double peakResidentMiB();

}  // namespace celvk
