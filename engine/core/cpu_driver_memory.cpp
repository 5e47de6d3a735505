#include "engine/core/cpu_driver_memory.h"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace celvk {

bool keepFreedMemoryInProcess() {
#if defined(__GLIBC__)
  // Large enough for llvmpipe's per-frame allocations at 4K with several attachments;
  // figures in docs/performance.md "What limits lavapipe" (the same values through GLIBC_TUNABLES
  // gave the same).
  constexpr int kTrimThreshold = 1 << 30;   // never return the heap top to the kernel by itself
  constexpr int kTopPad = 64 << 20;         // grow the heap in 64 MiB steps, not 128 KiB
  constexpr int kMmapThreshold = 32 << 20;  // blocks below 32 MiB come from the heap, reused
  static const bool applied = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1 &&
                              mallopt(M_TOP_PAD, kTopPad) == 1 &&
                              mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  return applied;
#else
  return false;
#endif
}

}  // namespace celvk
