// VmHWM is the kernel's own high-water mark of the resident set; ru_maxrss is the same
// figure through another door (both in KiB), kept for a /proc-less sandbox.
#include "apps/common/process_memory.h"

#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <string>

namespace celvk {

double peakResidentMiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    double kibibytes = 0.0;
    if (fields >> kibibytes) return kibibytes / 1024.0;
  }
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return double(usage.ru_maxrss) / 1024.0;
}

}  // namespace celvk
