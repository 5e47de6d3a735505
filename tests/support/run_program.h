// Runs an app as a user would, for the command-line tests: exit code, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>

namespace celvk::test {

struct ProcessResult {
  int exitCode = -1;  // -1 when the program did not exit normally (a signal)
  std::string out;
  std::string err;
};

// The whole contents of a text file; empty when it cannot be read.
std::string slurp(const std::filesystem::path& path);

// Runs `executable` with `arguments` (already shell-quoted) after `environment`
// ("NAME=value ..."); stdout and stderr pass through `capturePrefix`.stdout / .stderr,
// which are removed afterwards.
ProcessResult runProgram(const std::string& executable, const std::string& arguments,
                         const std::string& environment,
                         const std::filesystem::path& capturePrefix);

}  // namespace celvk::test
