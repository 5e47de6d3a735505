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

// The folder, made if it is not there yet: the gpu-av tree exists only once some test has
// asked for it, and which entry CTest starts first depends on the entries' costs.
inline std::filesystem::path testOutputDir() {
  const std::filesystem::path root(CELVK_TEST_OUTPUT_DIR);
  // Read as the Context reads it (environmentFlag in engine/core/context.cpp).
  const char* value = std::getenv("CELVK_GPU_AV");
  std::string text(value ? value : "");
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool off = text.empty() || text == "0" || text == "off" || text == "false" || text == "no";
  const std::filesystem::path folder = off ? root : root / "gpu-av";
  std::error_code ignored;  // a folder that cannot be made fails the test that writes into it
  std::filesystem::create_directories(folder, ignored);
  return folder;
}

}  // namespace celvk::test
