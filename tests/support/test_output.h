// Where a test writes its files. The gpu-av entries run whole suites again while CTest runs
// the same tests one by one beside them: each gets its own tree, so that one test's set-up
// (which empties its folder) never deletes the other's files mid-run.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace celvk::test {

inline std::filesystem::path testOutputDir() {
  const std::filesystem::path root(CELVK_TEST_OUTPUT_DIR);
  // Read as the Context reads it (environmentFlag in engine/core/context.cpp).
  const char* value = std::getenv("CELVK_GPU_AV");
  if (!value || !*value) return root;
  std::string text(value);
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool off = text == "0" || text == "off" || text == "false" || text == "no";
  return off ? root : root / "gpu-av";
}

}  // namespace celvk::test
