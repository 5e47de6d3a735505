// The apps' last word on the validation layer: any message it reported fails the run.
#pragma once

#include <iostream>
#include <string>

#include "engine/core/context.h"

namespace celvk {

// 0 when the messenger saw nothing; otherwise prints "APP: N Vulkan validation message(s)"
// and returns 1, the apps' exit code for a failed run.
inline int validationStatus(const Context& context, const std::string& app) {
  const unsigned messages = context.validationCounters().total();
  if (messages == 0) return 0;
  std::cerr << app << ": " << messages << " Vulkan validation message(s)\n";
  return 1;
}

}  // namespace celvk
