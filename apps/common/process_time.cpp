#include "apps/common/process_time.h"

#include <time.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace celvk {

double secondsSinceProcessStart() {
  std::ifstream stat("/proc/self/stat");
  std::string line;
  if (!std::getline(stat, line)) return 0.0;
  // Field 2 (the command name) is in parentheses and may hold spaces: count after its end.
  const std::size_t nameEnd = line.rfind(')');
  if (nameEnd == std::string::npos) return 0.0;
  std::istringstream fields(line.substr(nameEnd + 2));
  std::string field;
  // Fields 3 .. 21 come before the start time (field 22).
  for (int i = 3; i < 22 && fields >> field; ++i) {
  }
  unsigned long long startTicks = 0;
  if (!(fields >> startTicks)) return 0.0;
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);  // the start time counts from boot, suspend included
  const double started = double(startTicks) / double(sysconf(_SC_CLK_TCK));
  return double(now.tv_sec) + double(now.tv_nsec) * 1e-9 - started;
}

}  // namespace celvk
