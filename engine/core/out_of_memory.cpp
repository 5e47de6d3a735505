// Byte sizes and counts as the out-of-memory messages print them.
#include "engine/core/out_of_memory.h"

#include <cstdio>

namespace celvk {

std::string formatBytes(std::uint64_t bytes) {
  constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double value = double(bytes) / 1024.0;
  std::size_t unit = 0;
  while (value >= 1024.0 && unit + 1 < std::size(kUnits)) {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  // 3.1 GiB, 34.5 MiB, 320 MiB: a tenth where it is significant, none beyond 100.
  std::snprintf(text, sizeof(text), value < 100.0 ? "%.1f %s" : "%.0f %s", value, kUnits[unit]);
  return text;
}

std::string formatCount(std::uint64_t count) {
  std::string digits = std::to_string(count);
  for (std::ptrdiff_t at = std::ptrdiff_t(digits.size()) - 3; at > 0; at -= 3)
    digits.insert(std::size_t(at), ",");
  return digits;
}

}  // namespace celvk
